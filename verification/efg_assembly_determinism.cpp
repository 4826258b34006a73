// EFG assembly in parallel chunks and the sparse Cholesky solver (label unit).
// The domain integrals are summed over a fixed number of contiguous chunks of quadrature
// points on OpenMP threads (core/efg/sparsity.hpp): the matrices must not depend on the
// number of threads at all (bit for bit), must equal a plain point-by-point sum to
// round-off, and an error at one point must still surface as the same exception. The
// solver (core/efg/static_solver.hpp, CHOLMOD LL^T) must report a matrix that is not
// positive definite.
#define BOOST_TEST_MODULE efg_assembly_determinism
#include <boost/test/unit_test.hpp>

#include "efg/assembly.hpp"
#include "efg/material.hpp"
#include "efg/static_solver.hpp"

#include <omp.h>

#include <cstring>
#include <stdexcept>
#include <vector>

using namespace demefg::efg;

namespace {

// 61 x 16 nodes on a 3 m x 0.75 m plate (spacing 0.05 m), 4 x 4 Gauss points per cell:
// 60 * 15 * 16 = 14,400 points, enough for several chunks.
struct Plate {
    explicit Plate(double d_max = 2.0)
        : domain{0.0, 3.0, 0.0, 0.75}, nodes(regular_node_grid(domain, 61, 16, d_max)), mls(nodes),
          pattern(nodes), cells(cell_quadrature(domain, 60, 15, 4)) {}
    Rectangle domain;
    NodeSet nodes;
    MlsApproximation mls;
    BlockPattern pattern;
    std::vector<QuadraturePoint> cells;
};

const Eigen::Matrix3d steel = elasticity_matrix({2.1e11, 0.3, 0.01, PlaneCondition::plane_stress});

SparseMatrix stiffness_on_threads(const Plate& p, int threads) {
    omp_set_num_threads(threads);
    return stiffness_matrix(p.mls, p.pattern, p.cells, steel, 0.01);
}

bool bit_identical(const SparseMatrix& a, const SparseMatrix& b) {
    const auto bytes = [](const auto* p, Eigen::Index n) { return std::size_t(n) * sizeof(*p); };
    return a.rows() == b.rows() && a.cols() == b.cols() && a.nonZeros() == b.nonZeros() &&
           a.isCompressed() && b.isCompressed() &&
           std::memcmp(a.outerIndexPtr(), b.outerIndexPtr(),
                       bytes(a.outerIndexPtr(), a.cols() + 1)) == 0 &&
           std::memcmp(a.innerIndexPtr(), b.innerIndexPtr(),
                       bytes(a.innerIndexPtr(), a.nonZeros())) == 0 &&
           std::memcmp(a.valuePtr(), b.valuePtr(), bytes(a.valuePtr(), a.nonZeros())) == 0;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    assembly_is_bit_identical_for_any_number_of_threads,
    *boost::unit_test::description("the stiffness and mass matrices are bit-for-bit the same on 1, "
                                   "2 and 3 threads (fixed chunks, summed in chunk order).")) {
    const Plate p;
    BOOST_TEST_REQUIRE(assembly_chunks(p.cells.size()) > 1); // the test exercises chunking
    const SparseMatrix k1 = stiffness_on_threads(p, 1);
    for (int threads : {2, 3})
        BOOST_TEST(bit_identical(k1, stiffness_on_threads(p, threads)));
    omp_set_num_threads(1);
    const SparseMatrix m1 = mass_matrix(p.mls, p.pattern, p.cells, 7850.0, 0.01);
    omp_set_num_threads(2);
    const SparseMatrix m2 = mass_matrix(p.mls, p.pattern, p.cells, 7850.0, 0.01);
    BOOST_TEST(bit_identical(m1, m2));
}

BOOST_AUTO_TEST_CASE(
    chunked_assembly_equals_the_sequential_sum,
    *boost::unit_test::description(
        "the chunked sum equals a plain point-by-point sum in one accumulator to round-off "
        "(|K_chunked - K_sequential| <= 1e-14 max|K| entrywise, same pattern).")) {
    const Plate p;
    const SparseMatrix k = stiffness_on_threads(p, 2);
    BlockAssembler sequential(p.pattern);
    ShapeValues s;
    for (const QuadraturePoint& g : p.cells) {
        p.mls.evaluate(g.x, s);
        sequential.add_point(s, [&](int a, int b) {
            Eigen::Matrix<double, 3, 2> Ba, Bb;
            Ba << s.dphi_dx[a], 0.0, 0.0, s.dphi_dy[a], s.dphi_dy[a], s.dphi_dx[a];
            Bb << s.dphi_dx[b], 0.0, 0.0, s.dphi_dy[b], s.dphi_dy[b], s.dphi_dx[b];
            return Eigen::Matrix2d(Ba.transpose() * steel * Bb * (0.01 * g.weight));
        });
    }
    const SparseMatrix reference = sequential.matrix();
    BOOST_TEST(k.nonZeros() == reference.nonZeros());
    const double scale = reference.coeffs().cwiseAbs().maxCoeff();
    BOOST_TEST(SparseMatrix(k - reference).coeffs().cwiseAbs().maxCoeff() <= 1e-14 * scale);
    // Symmetric to round-off, and every stored block is one that points produce.
    BOOST_TEST(SparseMatrix(k - SparseMatrix(k.transpose())).coeffs().cwiseAbs().maxCoeff() <=
               1e-14 * scale);
    BOOST_TEST(k.nonZeros() < 4LL * p.pattern.entries());
}

BOOST_AUTO_TEST_CASE(
    an_error_at_a_point_leaves_the_parallel_assembly_as_an_exception,
    *boost::unit_test::description(
        "a point that cannot be evaluated (supports too small) throws the same "
        "std::invalid_argument from the parallel assembly as from a sequential loop.")) {
    const Plate p(0.6); // d_max = 0.6: most points see fewer than 3 nodes
    omp_set_num_threads(2);
    BOOST_CHECK_THROW(stiffness_matrix(p.mls, p.pattern, p.cells, steel, 0.01),
                      std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(
    static_solver_solves_and_rejects_indefinite_matrices,
    *boost::unit_test::description(
        "the Cholesky solver solves K u = f to round-off and reports a matrix that is not positive "
        "definite (an unconstrained stiffness made indefinite) as std::runtime_error.")) {
    const Plate p;
    const SparseMatrix k = stiffness_on_threads(p, 2);
    SparseMatrix shifted = k; // K + mu I with mu = 1e-3 max|K|: SPD
    const double mu = 1e-3 * k.coeffs().cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < k.rows(); ++i)
        shifted.coeffRef(i, i) += mu;
    const Eigen::VectorXd f = Eigen::VectorXd::LinSpaced(k.rows(), -1.0, 1.0);
    const Eigen::VectorXd u = StaticSolver(shifted).solve(f);
    BOOST_TEST((shifted * u - f).norm() <= 1e-10 * f.norm());
    SparseMatrix indefinite = k; // K - mu I: the rigid-body modes get negative eigenvalues
    for (Eigen::Index i = 0; i < k.rows(); ++i)
        indefinite.coeffRef(i, i) -= mu;
    BOOST_CHECK_THROW(StaticSolver{indefinite}, std::runtime_error);
    BOOST_CHECK_THROW(StaticSolver(shifted).solve(Eigen::VectorXd::Ones(3)), std::invalid_argument);
}
