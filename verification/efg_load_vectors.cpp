// EFG load vectors (core/efg/assembly.hpp) and the point-mass matrix (point_mass.hpp), label
// unit: the body-force and traction vectors
// act on nodal parameters, yet their resultant and moment are those of the applied load,
// exactly: partition of unity (sum_I phi_I = 1) and linear reproduction (sum_I phi_I x_I = x)
// turn the nodal sums into quadrature sums of the load, and Gauss rules integrate the load's
// polynomial moments exactly.
#define BOOST_TEST_MODULE efg_load_vectors
#include <boost/test/unit_test.hpp>

#include "efg/assembly.hpp"
#include "efg/point_mass.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using namespace demefg::efg;

namespace {

constexpr double thickness = 0.5; // [m]

// 9 x 5 nodes on [0, 2] x [0, 1], interior ones moved by up to 0.2 spacing, supports 2.2
// spacings (fixed seed).
NodeSet load_nodes() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> shift(-0.05, 0.05);
    std::vector<Eigen::Vector2d> p;
    for (int j = 0; j <= 4; ++j)
        for (int i = 0; i <= 8; ++i) {
            Eigen::Vector2d x(0.25 * i, 0.25 * j);
            if (i > 0 && i < 8 && j > 0 && j < 4) x += Eigen::Vector2d(shift(rng), shift(rng));
            p.push_back(x);
        }
    const std::size_t n = p.size();
    return NodeSet(std::move(p), std::vector<double>(n, 0.55), std::vector<double>(n, 0.55));
}

// Resultant [N] and moment about the origin [N m] of a nodal force vector, with the forces
// placed at the nodes: M = sum_I x_I F_Iy - y_I F_Ix.
struct Resultant {
    Eigen::Vector2d force = Eigen::Vector2d::Zero();
    double moment = 0.0;
};
Resultant resultant(const NodeSet& nodes, const Eigen::VectorXd& f) {
    Resultant r;
    for (int i = 0; i < nodes.size(); ++i) {
        const Eigen::Vector2d fi = f.segment<2>(2 * i), x = nodes.position(i);
        r.force += fi;
        r.moment += x.x() * fi.y() - x.y() * fi.x();
    }
    return r;
}

} // namespace

BOOST_AUTO_TEST_CASE(body_force_vector_has_the_resultant_and_moment_of_the_load,
                     *boost::unit_test::description(
                         "a body force b(x) = (b0 + b1 y, c0 + c1 x) [N/m^3] on [0, 2] x [0, 1] "
                         "gives the resultant t (2 b0 + b1, 2 c0 + 2 c1) and the moment t int (x "
                         "b_y - y b_x) dOmega = t (2 c0 + 8/3 c1 - b0 - 2/3 b1), to round-off (the "
                         "3 x 3 Gauss rule integrates the quadratic moment integrand exactly).")) {
    const NodeSet nodes = load_nodes();
    const MlsApproximation mls(nodes);
    const auto cells = cell_quadrature({0, 2, 0, 1}, 8, 4, 3);
    const double b0 = 3.0, b1 = -1.5, c0 = -9.81 * 2000.0, c1 = 40.0;
    const Eigen::VectorXd f = body_force_vector(
        mls, cells,
        [&](const Eigen::Vector2d& x) { return Eigen::Vector2d(b0 + b1 * x.y(), c0 + c1 * x.x()); },
        thickness);
    const Resultant r = resultant(nodes, f);
    const double scale = thickness * std::abs(c0) * 2.0; // |resultant| ~ 2e4 N
    BOOST_TEST(std::abs(r.force.x() - thickness * (2 * b0 + b1)) <= 1e-12 * scale);
    BOOST_TEST(std::abs(r.force.y() - thickness * (2 * c0 + 2 * c1)) <= 1e-12 * scale);
    BOOST_TEST(std::abs(r.moment - thickness * (2 * c0 + 8.0 / 3.0 * c1 - b0 - 2.0 / 3.0 * b1)) <=
               1e-12 * scale);
}

BOOST_AUTO_TEST_CASE(traction_vector_has_the_resultant_and_moment_of_the_load,
                     *boost::unit_test::description(
                         "a traction linear along the edge x = 2 (normal +x), tbar = (0, q0 + q1 "
                         "y) [Pa], gives the resultant t (q0 + q1/2) and the moment about the "
                         "origin t int_0^1 2 (q0 + q1 y) dy = 2 t (q0 + q1/2), to round-off.")) {
    const NodeSet nodes = load_nodes();
    const MlsApproximation mls(nodes);
    const auto edge = segment_quadrature({2, 0}, {2, 1}, 4, 2);
    const double q0 = 1e4, q1 = -3e3;
    const Eigen::VectorXd f = traction_force_vector(
        mls, edge,
        [&](const Eigen::Vector2d& x, const Eigen::Vector2d& n) {
            BOOST_TEST(std::abs(n.x() - 1.0) <= 1e-15); // outward normal of the right edge
            return Eigen::Vector2d(0.0, q0 + q1 * x.y());
        },
        thickness);
    const Resultant r = resultant(nodes, f);
    const double expected = thickness * (q0 + 0.5 * q1);
    BOOST_TEST(std::abs(r.force.x()) <= 1e-12 * expected);
    BOOST_TEST(std::abs(r.force.y() - expected) <= 1e-12 * expected);
    BOOST_TEST(std::abs(r.moment - 2.0 * expected) <= 1e-12 * expected);
}

BOOST_AUTO_TEST_CASE(point_mass_matrix_carries_the_mass_at_its_point,
                     *boost::unit_test::description(
                         "a point mass m at x0 moving with a rigid translation v (all nodal "
                         "parameters v: u^h = v everywhere by partition of unity) has momentum m v "
                         "and kinetic energy m |v|^2 / 2, exactly; the matrix is symmetric and "
                         "positive semi-definite of rank 2 (it sees one point).")) {
    const NodeSet nodes = load_nodes();
    const MlsApproximation mls(nodes);
    const BlockPattern pattern(nodes);
    const double m = 12.5;            // [kg]
    const Eigen::Vector2d v(0.3, -2); // [m/s]
    const SparseMatrix mp = point_mass_matrix(mls, pattern, {1.37, 0.61}, m);
    Eigen::VectorXd u(2 * nodes.size());
    for (int i = 0; i < nodes.size(); ++i)
        u.segment<2>(2 * i) = v;
    const Eigen::VectorXd p = mp * u; // nodal momenta
    Eigen::Vector2d momentum = Eigen::Vector2d::Zero();
    for (int i = 0; i < nodes.size(); ++i)
        momentum += p.segment<2>(2 * i);
    BOOST_TEST((momentum - m * v).norm() <= 1e-13 * m * v.norm());
    BOOST_TEST(std::abs(0.5 * u.dot(p) - 0.5 * m * v.squaredNorm()) <= 1e-13 * m * v.squaredNorm());
    BOOST_TEST((SparseMatrix(mp.transpose()) - mp).norm() <= 1e-15 * mp.norm());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig{Eigen::MatrixXd(mp)};
    const Eigen::VectorXd lambda = eig.eigenvalues();
    int positive = 0;
    for (int i = 0; i < lambda.size(); ++i)
        positive += lambda(i) > 1e-12 * m ? 1 : 0;
    BOOST_TEST(lambda.minCoeff() >= -1e-12 * m);
    BOOST_TEST(positive == 2);
    BOOST_CHECK_THROW(point_mass_matrix(mls, pattern, {1.0, 0.5}, -1.0), std::invalid_argument);
}
