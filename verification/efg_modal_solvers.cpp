// The two modal solvers of core/efg/modal.hpp (label unit): the sparse shift-invert Lanczos
// solver against the dense generalized eigensolver on the same clamped beam — two
// independent algorithms for the same eigenproblem must agree to round-off.
#define BOOST_TEST_MODULE efg_modal_solvers
#include <boost/test/unit_test.hpp>

#include "efg/assembly.hpp"
#include "efg/material.hpp"
#include "efg/modal.hpp"
#include "efg/penalty.hpp"

#include <cmath>
#include <stdexcept>

using namespace demefg::efg;

namespace {

// The thesis beam (1 x 0.2 m, t = 0.025 m, E = 2.1e8 Pa, nu = 0.3, rho = 2000 kg/m^3) on
// 31 x 7 nodes (434 dofs), u = 0 by penalty 1e5 E at x = 0 unless `free`.
struct Beam {
    explicit Beam(bool free = false) {
        const Rectangle domain{0.0, 1.0, -0.1, 0.1};
        const NodeSet nodes = regular_node_grid(domain, 31, 7, 2.0);
        const MlsApproximation mls(nodes);
        const BlockPattern pattern(nodes);
        const auto cells = cell_quadrature(domain, 30, 6, 4);
        const Eigen::Matrix3d D =
            elasticity_matrix({2.1e8, 0.3, 0.025, PlaneCondition::plane_stress});
        stiffness = stiffness_matrix(mls, pattern, cells, D, 0.025);
        if (!free)
            stiffness += penalty_matrix(mls, pattern, segment_quadrature({0, 0.1}, {0, -0.1}, 6, 4),
                                        1e5 * 2.1e8, {}, 0.025);
        mass = mass_matrix(mls, pattern, cells, 2000.0, 0.025);
    }
    SparseMatrix stiffness, mass;
};

} // namespace

BOOST_AUTO_TEST_CASE(
    sparse_and_dense_modal_solvers_agree,
    *boost::unit_test::description(
        "the sparse solver's frequencies and M-orthonormal modes equal the dense solver's "
        "(relative 1e-9: Lanczos converged to 1e-12 on K^-1 M, the dense QZ-free Cholesky-reduced "
        "solver to ~1e-13 on these well-scaled matrices; modes to 1e-7, as an eigenvector's error "
        "is the eigenvalue's divided by the gap to its neighbours, >= 1e-2 relative here).")) {
    const Beam b;
    const int count = 8;
    const ModalResult d = modal_analysis(b.stiffness, b.mass, count, ModalSolver::dense);
    const ModalResult s = modal_analysis(b.stiffness, b.mass, count, ModalSolver::sparse);
    BOOST_TEST_REQUIRE(s.angular_frequencies.size() == count);
    for (int i = 0; i < count; ++i) {
        BOOST_TEST(std::abs(s.angular_frequencies(i) / d.angular_frequencies(i) - 1.0) <= 1e-9);
        // Modes agree up to sign: |phi_d^T M phi_s| = 1.
        const double overlap = d.mode_shapes.col(i).dot(b.mass * s.mode_shapes.col(i));
        BOOST_TEST(std::abs(std::abs(overlap) - 1.0) <= 1e-7);
    }
    const Eigen::MatrixXd gram = s.mode_shapes.transpose() * (b.mass * s.mode_shapes);
    BOOST_TEST((gram - Eigen::MatrixXd::Identity(count, count)).cwiseAbs().maxCoeff() <= 1e-10);
    BOOST_TEST(s.angular_frequencies(0) > 10.0); // a bending mode, not a rigid-body zero
}

BOOST_AUTO_TEST_CASE(
    sparse_modal_solver_is_deterministic,
    *boost::unit_test::description(
        "the same call gives the same modes, bit for bit (fixed-seed start vector).")) {
    const Beam b;
    const ModalResult a = modal_analysis(b.stiffness, b.mass, 4, ModalSolver::sparse);
    const ModalResult c = modal_analysis(b.stiffness, b.mass, 4, ModalSolver::sparse);
    BOOST_TEST((a.angular_frequencies.array() == c.angular_frequencies.array()).all());
    BOOST_TEST((a.mode_shapes.array() == c.mode_shapes.array()).all());
}

BOOST_AUTO_TEST_CASE(
    sparse_modal_solver_refuses_an_unconstrained_body,
    *boost::unit_test::description(
        "an unconstrained body (K singular: rigid-body modes) is refused by the sparse solver, "
        "whose shift-invert needs K^-1; a count outside the range is refused.")) {
    const Beam free(true);
    BOOST_CHECK_THROW(modal_analysis(free.stiffness, free.mass, 3, ModalSolver::sparse),
                      std::runtime_error);
    const Beam b;
    BOOST_CHECK_THROW(modal_analysis(b.stiffness, b.mass, 0), std::invalid_argument);
    BOOST_CHECK_THROW(
        modal_analysis(b.stiffness, b.mass, int(b.stiffness.rows()), ModalSolver::sparse),
        std::invalid_argument);
}
