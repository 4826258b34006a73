// Bad input to the EFG kernel (label stress): every rejection is one std::invalid_argument
// line that names the parameter (or the point and its nodes), the value and the allowed range.
#define BOOST_TEST_MODULE efg_bad_input
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "cases/cantilever_efg/cantilever.hpp"
#include "efg/material.hpp"
#include "efg/mls_shape.hpp"
#include "efg/newmark.hpp"
#include "efg/quadrature.hpp"

#include <functional>
#include <stdexcept>
#include <string>

using namespace demefg;
using demefg::verification::rejects;

namespace {
efg::Elasticity steel(double nu, efg::PlaneCondition c) {
    return {2.1e11, nu, 1.0, c};
}
} // namespace

BOOST_AUTO_TEST_CASE(
    poisson_ratio_outside_its_range_is_rejected_naming_the_range,
    *boost::unit_test::description(
        "nu outside (-1, 0.5) is rejected for plane strain; plane stress accepts 0.5.")) {
    using efg::PlaneCondition;
    rejects([] { efg::elasticity_matrix(steel(0.5, PlaneCondition::plane_strain)); },
            {"poisson_ratio", "0.5", "(-1, 0.5) for plane strain"});
    rejects([] { efg::elasticity_matrix(steel(-1.0, PlaneCondition::plane_stress)); },
            {"poisson_ratio", "-1", "(-1, 0.5]"});
    rejects([] { efg::elasticity_matrix(steel(0.6, PlaneCondition::plane_stress)); },
            {"poisson_ratio", "0.6"});
    BOOST_CHECK_NO_THROW(efg::elasticity_matrix(steel(0.5, PlaneCondition::plane_stress)));
}

BOOST_AUTO_TEST_CASE(
    non_positive_moduli_and_sizes_are_rejected,
    *boost::unit_test::description(
        "non-positive moduli and sizes are rejected naming the parameter and range.")) {
    rejects(
        [] {
            efg::elasticity_matrix({0.0, 0.3, 1.0, efg::PlaneCondition::plane_stress});
        },
        {"youngs_modulus", "(0, inf)"});
    rejects(
        [] {
            efg::elasticity_matrix({1e9, 0.3, -0.1, efg::PlaneCondition::plane_stress});
        },
        {"thickness", "-0.1", "(0, inf)"});
    rejects(
        [] {
            efg::regular_node_grid({0.0, -1.0, 0.0, 1.0}, 5, 5, 2.0);
        },
        {"width", "(0, inf)"});
    rejects([] { efg::regular_node_grid({0.0, 1.0, 0.0, 1.0}, 5, 5, 0.0); }, {"d_max", "(0, inf)"});
    rejects([] { efg::gauss_legendre(0); }, {"gauss_order", "[1, 64]"});
    rejects(
        [] {
            cases::CantileverEfgParameters p;
            p.length = -48.0;
            cases::solve_timoshenko_cantilever(p);
        },
        {"width", "-48"});
    rejects(
        [] {
            cases::CantileverEfgParameters p;
            p.penalty_factor = 0.0;
            cases::solve_timoshenko_cantilever(p);
        },
        {"penalty_factor", "(0, inf)"});
    rejects(
        [] {
            cases::CantileverEfgParameters p;
            p.basis = "cubic";
            cases::solve_timoshenko_cantilever(p);
        },
        {"basis", "orthogonal|moment"});
}

BOOST_AUTO_TEST_CASE(
    fewer_than_two_nodes_along_an_axis_is_rejected,
    *boost::unit_test::description("fewer than 2 nodes along an axis is rejected.")) {
    rejects(
        [] {
            efg::regular_node_grid({0.0, 1.0, 0.0, 1.0}, 1, 5, 2.0);
        },
        {"nodes_x", "1", "[2, inf)"});
    rejects(
        [] {
            efg::regular_node_grid({0.0, 1.0, 0.0, 1.0}, 5, 0, 2.0);
        },
        {"nodes_y", "0", "[2, inf)"});
}

BOOST_AUTO_TEST_CASE(
    too_small_support_names_the_point_and_the_nodes_it_sees,
    *boost::unit_test::description(
        "a support too small to invert the moment matrix names the point and its nodes.")) {
    // d_max = 0.6: each point sees at most the nodes of one row/column pair, too few or
    // collinear for a linear basis somewhere in the domain.
    const efg::NodeSet nodes = efg::regular_node_grid({0.0, 1.0, 0.0, 1.0}, 3, 3, 0.6);
    const efg::MlsApproximation mls(nodes);
    rejects([&] { mls.evaluate(Eigen::Vector2d(0.0, 0.25)); },
            {"x = (0, 0.25)", "sees 2 node(s)", "0 (0, 0)", "3 (0, 0.5)", "d_max"});
    // Three collinear nodes: enough in number, singular all the same.
    const efg::NodeSet line(std::vector<Eigen::Vector2d>{{0, 0}, {0.5, 0}, {1, 0}},
                            std::vector<double>(3, 1.0), std::vector<double>(3, 1.0));
    const efg::MlsApproximation on_line(line);
    rejects([&] { on_line.evaluate(Eigen::Vector2d(0.4, 0.1)); },
            {"x = (0.4, 0.1)", "sees 3 node(s)"});
}

BOOST_AUTO_TEST_CASE(
    newmark_parameters_out_of_range_are_rejected,
    *boost::unit_test::description("Newmark parameters out of range are rejected.")) {
    efg::SparseMatrix m(2, 2);
    m.setIdentity();
    const efg::SparseMatrix none; // no damping (the integrator keeps a pointer: named)
    rejects([&] { efg::NewmarkIntegrator(m, none, m, {0.5, 0.25, 0.0}); }, {"dt", "(0, inf)"});
    rejects([&] { efg::NewmarkIntegrator(m, none, m, {0.5, -0.1, 0.1}); }, {"newmark_beta"});
}
