// Nitsche's essential boundary conditions (core/efg/nitsche.hpp), label unit: properties
// of the boundary terms themselves, independent of any beam solution.
#define BOOST_TEST_MODULE efg_nitsche
#include <boost/test/unit_test.hpp>

#include "efg/assembly.hpp"
#include "efg/material.hpp"
#include "efg/nitsche.hpp"
#include "efg/static_solver.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using namespace demefg::efg;

namespace {

constexpr double spacing = 0.25; // node spacing [m] of the 9 x 5 grid on [0, 2] x [0, 1]
constexpr double E = 1e7;        // Young's modulus [Pa]

// 9 x 5 nodes, interior ones moved by up to 0.2 spacing (fixed seed), supports 2 spacings.
NodeSet patch_nodes() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> shift(-0.2 * spacing, 0.2 * spacing);
    std::vector<Eigen::Vector2d> p;
    for (int j = 0; j <= 4; ++j)
        for (int i = 0; i <= 8; ++i) {
            Eigen::Vector2d x(spacing * i, spacing * j);
            if (i > 0 && i < 8 && j > 0 && j < 4) x += Eigen::Vector2d(shift(rng), shift(rng));
            p.push_back(x);
        }
    const std::size_t n = p.size();
    return NodeSet(std::move(p), std::vector<double>(n, 2 * spacing),
                   std::vector<double>(n, 2 * spacing));
}

// A linear field u = a + G x [m] and its constant plane-stress stress D eps [Pa].
Eigen::Vector2d linear_field(const Eigen::Vector2d& x) {
    return {1e-3 * (1.0 + 2.0 * x.x() + x.y()), 1e-3 * (-1.0 + 0.5 * x.x() - 0.6 * x.y())};
}
const Eigen::Vector3d linear_strain(2e-3, -0.6e-3, 1.5e-3);

struct Patch {
    NodeSet nodes = patch_nodes();
    MlsApproximation mls{nodes};
    BlockPattern pattern{nodes};
    Eigen::Matrix3d D = elasticity_matrix({E, 0.3, 1.0, PlaneCondition::plane_stress});
    std::vector<BoundaryPoint> left = segment_quadrature({0, 1}, {0, 0}, 4, 4); // x = 0, n = -x
    std::vector<QuadraturePoint> cells = cell_quadrature({0, 2, 0, 1}, 8, 4, 4);
    double beta = 100.0 * E / spacing; // stabilisation [Pa/m]
};

} // namespace

BOOST_AUTO_TEST_CASE(
    nitsche_matrix_is_symmetric,
    *boost::unit_test::description("K^N is symmetric (the symmetric Nitsche form).")) {
    const Patch p;
    const SparseMatrix k = nitsche_matrix(p.mls, p.pattern, p.left, p.D, p.beta, {}, 1.0);
    const SparseMatrix kt = k.transpose();
    // Each entry is a sum of ~16 products of size ~ beta h: round-off 1e-14 relative.
    BOOST_TEST((k - kt).norm() <= 1e-13 * k.norm());
}

BOOST_AUTO_TEST_CASE(
    nitsche_terms_are_consistent_with_a_reproduced_field,
    *boost::unit_test::description(
        "consistency. MLS reproduces the linear field exactly with the parameters u_I = u(x_I), so "
        "u^h = ubar on Gamma_u and the beta and symmetry terms cancel point by point: K^N U - F^N "
        "must equal - int_Gu Phi^T sigma n dGamma, i.e. minus the traction vector of the same "
        "stress on the same points (an identity of the quadrature sums, round-off only).")) {
    const Patch p;
    Eigen::VectorXd u(2 * p.nodes.size());
    for (int i = 0; i < p.nodes.size(); ++i)
        u.segment<2>(2 * i) = linear_field(p.nodes.position(i));
    const SparseMatrix k = nitsche_matrix(p.mls, p.pattern, p.left, p.D, p.beta, {}, 1.0);
    const Eigen::VectorXd f =
        nitsche_force_vector(p.mls, p.left, p.D, p.beta, {}, linear_field, 1.0);
    const Eigen::Vector3d sigma = p.D * linear_strain;
    const Eigen::VectorXd t = traction_force_vector(
        p.mls, p.left,
        [&](const Eigen::Vector2d&, const Eigen::Vector2d& n) {
            return Eigen::Vector2d(sigma(0) * n.x() + sigma(2) * n.y(),
                                   sigma(2) * n.x() + sigma(1) * n.y());
        },
        1.0);
    const Eigen::VectorXd residual = k * u - f + t;
    // beta terms are ~ beta |u| h ~ 4e8 * 3e-3 * 0.25 ~ 3e5 N and cancel: round-off ~ 1e-10 of
    // that; the traction terms are ~ |sigma| h ~ 1e4 N.
    BOOST_TEST(residual.cwiseAbs().maxCoeff() <= 1e-9 * (f.cwiseAbs().maxCoeff()));
    BOOST_TEST(t.cwiseAbs().maxCoeff() > 1e3); // the identity is not trivially 0 = 0
}

BOOST_AUTO_TEST_CASE(nitsche_needs_a_large_enough_stabilisation,
                     *boost::unit_test::description(
                         "the whole Nitsche problem is SPD above the coercivity threshold and the "
                         "static solver reports the loss of definiteness below it (beta = 1e-3 E / "
                         "h: the negative consistency terms dominate).")) {
    const Patch p;
    const SparseMatrix k = stiffness_matrix(p.mls, p.pattern, p.cells, p.D, 1.0);
    BOOST_CHECK_NO_THROW(
        StaticSolver(k + nitsche_matrix(p.mls, p.pattern, p.left, p.D, p.beta, {}, 1.0)));
    BOOST_CHECK_THROW(StaticSolver(k + nitsche_matrix(p.mls, p.pattern, p.left, p.D,
                                                      1e-3 * E / spacing, {}, 1.0)),
                      std::runtime_error);
}

BOOST_AUTO_TEST_CASE(nitsche_refuses_non_positive_stabilisation_and_thickness,
                     *boost::unit_test::description("bad input names the parameter.")) {
    const Patch p;
    for (double beta : {0.0, -1.0, std::nan("")})
        BOOST_CHECK_THROW(nitsche_matrix(p.mls, p.pattern, p.left, p.D, beta, {}, 1.0),
                          std::invalid_argument);
    BOOST_CHECK_THROW(nitsche_force_vector(p.mls, p.left, p.D, p.beta, {}, linear_field, 0.0),
                      std::invalid_argument);
}
