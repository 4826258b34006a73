// Unit tests of the EFG-DE coupling (core/coupling): the deformed boundary follows u^h, not
// the nodal parameters; the two contact-velocity rules agree on linear fields (MLS reproduces
// them) and differ on a quadratic one exactly as eq. 6.40's interpolation of parameters says;
// a disc's reaction enters the EFG load vector with the resultant -F and the moment X_H x (-F)
// to round-off (partition of unity and linear reproduction); a disc at the convex corner is
// one disc-point contact; bad input is refused naming the parameter.
#define BOOST_TEST_MODULE coupling_unit
#include <boost/test/unit_test.hpp>

#include "coupling/efg_boundary.hpp"
#include "coupling/efg_wall.hpp"
#include "coupling/interface_load.hpp"
#include "coupling/staggered_step.hpp"
#include "dem/solver.hpp"
#include "efg/nodes.hpp"

#include <cmath>

using namespace demefg;
using coupling::Vec2;

namespace {

/// A 6 x 3 grid on [0, 1] x [0, 0.2] and its top edge (nodes 12 ... 17) then the right
/// edge down (11, 5): the cantilever's chain in miniature.
struct Body {
    efg::NodeSet nodes = efg::regular_node_grid({0.0, 1.0, 0.0, 0.2}, 6, 3, 2.0);
    efg::MlsApproximation mls{nodes};
    std::vector<int> chain = {12, 13, 14, 15, 16, 17, 11, 5};
    std::vector<Vec2> points() const {
        std::vector<Vec2> p;
        for (int n : chain)
            p.push_back(nodes.position(n));
        return p;
    }
    Eigen::VectorXd field(const std::function<Vec2(const Vec2&)>& f) const {
        Eigen::VectorXd u(2 * nodes.size());
        for (int i = 0; i < nodes.size(); ++i)
            u.segment<2>(2 * i) = f(nodes.position(i));
        return u;
    }
};

double cross(const Vec2& a, const Vec2& b) {
    return a.x() * b.y() - a.y() * b.x();
}

} // namespace

BOOST_AUTO_TEST_CASE(
    the_boundary_moves_with_u_h_and_a_rigid_motion_moves_it_rigidly,
    *boost::unit_test::description(
        "nodal parameters U_I = c give x_k = X_k + c (partition of unity), and the linear field "
        "U_I = B x_I gives x_k = X_k + B X_k, to 1e-14 m")) {
    const Body b;
    const coupling::EfgBoundary boundary(b.mls, b.points(), b.chain);
    std::vector<Vec2> x;
    const Vec2 c(1e-3, -2e-3);
    boundary.deformed_positions(b.field([&](const Vec2&) { return c; }), x);
    for (int k = 0; k < boundary.size(); ++k)
        BOOST_TEST((x[std::size_t(k)] - boundary.reference()[std::size_t(k)] - c).norm() < 1e-14);
    Eigen::Matrix2d B;
    B << 1e-3, 2e-3, -3e-3, 5e-4;
    boundary.deformed_positions(b.field([&](const Vec2& p) { return Vec2(B * p); }), x);
    for (int k = 0; k < boundary.size(); ++k) {
        const Vec2& X = boundary.reference()[std::size_t(k)];
        BOOST_TEST((x[std::size_t(k)] - X - B * X).norm() < 1e-14);
    }
}

BOOST_AUTO_TEST_CASE(
    the_contact_velocity_rules_agree_on_linear_fields_and_differ_on_a_quadratic,
    *boost::unit_test::description(
        "for U'_I = a + B x_I all three rules give a + B X_H (MLS reproduces linear fields, eq. "
        "6.40 "
        "interpolates them exactly); for U'_I = (x_I^2, 0) the thesis rule is the chord "
        "(x_i^2 + x_{i+1}^2)/2 at mid-segment while the consistent rule is sum phi_I x_I^2, "
        "which differs from it by a fraction of h^2 (MLS is not interpolating)")) {
    const Body b;
    const coupling::EfgBoundary boundary(b.mls, b.points(), b.chain);
    const Vec2 a(0.3, -0.1);
    Eigen::Matrix2d B;
    B << 0.2, -0.4, 0.7, 0.1;
    const Eigen::VectorXd linear = b.field([&](const Vec2& p) { return Vec2(a + B * p); });
    const Eigen::VectorXd quadratic =
        b.field([&](const Vec2& p) { return Vec2(p.x() * p.x(), 0.0); });
    using coupling::ContactVelocityRule;
    for (int k = 0; k + 1 < boundary.size(); ++k)
        for (double s : {0.0, 0.25, 0.5, 1.0}) {
            const Vec2 X = boundary.material_point(k, s);
            const Vec2 v1 =
                boundary.contact_velocity(ContactVelocityRule::consistent, k, s, linear);
            const Vec2 v2 =
                boundary.contact_velocity(ContactVelocityRule::thesis_linear, k, s, linear);
            BOOST_TEST((v1 - (a + B * X)).norm() < 1e-13);
            BOOST_TEST((v2 - (a + B * X)).norm() < 1e-13);
            const Vec2 v3 = boundary.contact_velocity(ContactVelocityRule::polyline, k, s, linear);
            BOOST_TEST((v3 - (a + B * X)).norm() < 1e-13);
        }
    const double h = 0.2;
    const Vec2 xi = boundary.reference()[2], xj = boundary.reference()[3];
    const double chord = 0.5 * (xi.x() * xi.x() + xj.x() * xj.x());
    const Vec2 thesis =
        boundary.contact_velocity(ContactVelocityRule::thesis_linear, 2, 0.5, quadratic);
    const Vec2 consistent =
        boundary.contact_velocity(ContactVelocityRule::consistent, 2, 0.5, quadratic);
    BOOST_TEST(std::abs(thesis.x() - chord) < 1e-15);
    BOOST_TEST(std::abs(consistent.x() - thesis.x()) > 1e-3 * h * h);
}

BOOST_AUTO_TEST_CASE(
    a_reaction_enters_the_load_vector_with_its_resultant_and_moment,
    *boost::unit_test::description(
        "a disc pressed into the top edge between nodes, and one at the convex corner: the "
        "nodal forces Phi(X_H)^T(-F) (consistent rule) or (1 - s) Phi(X_k)^T(-F) + "
        "s Phi(X_k+1)^T(-F) (polyline rule) sum to -F and their moment about the origin is "
        "X_H x (-F), to 1e-12 relative; the corner disc has one contact, a vertex")) {
    Body b;
    const coupling::EfgBoundary boundary(b.mls, b.points(), b.chain);
    using Model = dem::ContactModel<dem::normal::Hooke, dem::damping::None>;
    for (const auto rule :
         {coupling::ContactVelocityRule::consistent, coupling::ContactVelocityRule::polyline})
        for (const Vec2& centre :
             {Vec2(0.47, 0.2 + 0.05 - 1e-3), Vec2(1.0 + 1e-3, 0.2 + 0.05 - 1e-3)}) {
            dem::Scene<2> scene;
            dem::Material disc;
            disc.normal_stiffness = 1e6;
            scene.materials = {disc, dem::Material{}};
            auto& wall = scene.add_wall(coupling::EfgBoundaryWall(boundary, rule));
            wall.material = 1;
            scene.particles.add(centre, Vec2::Zero(), 0.05, 1.0, false, 0);
            dem::SolverOptions o;
            o.dt = 1e-5;
            dem::Solver<2, Model> solver(scene, Model{}, o);
            BOOST_TEST_REQUIRE(solver.contacts().size() == 1u);
            const auto& c = solver.contacts()[0];
            const bool corner = centre.x() > 1.0;
            BOOST_TEST((c.feature % 2 == 1) == corner); // odd features are vertices
            Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * b.nodes.size());
            const Vec2 resultant = coupling::add_interface_loads(
                wall, 0, solver.contacts(), {scene.particles.position, wall.vertices()},
                scene.particles, 1.0, f);
            const Vec2 reaction = -coupling::force_on_particle(c);
            BOOST_TEST((resultant - reaction).norm() == 0.0);
            Vec2 sum = Vec2::Zero();
            double moment = 0.0;
            for (int i = 0; i < b.nodes.size(); ++i) {
                sum += f.segment<2>(2 * i);
                moment += cross(b.nodes.position(i), f.segment<2>(2 * i));
            }
            const auto at = wall.locate(c.point(centre, 0.05), c.feature);
            const Vec2 X = boundary.material_point(at.segment, at.fraction);
            BOOST_TEST((sum - reaction).norm() < 1e-12 * reaction.norm());
            BOOST_TEST(std::abs(moment - cross(X, reaction)) < 1e-12 * reaction.norm());
        }
}

BOOST_AUTO_TEST_CASE(
    bad_coupling_input_is_refused,
    *boost::unit_test::description(
        "a boundary of one point, a zero-length segment, the thesis rule without nodes, a "
        "point not at its node and an unknown rule name are refused with the reason")) {
    const Body b;
    auto refused = [](auto f, const std::string& needle) {
        try {
            f();
        } catch (const std::invalid_argument& e) {
            return std::string(e.what()).find(needle) != std::string::npos;
        }
        return false;
    };
    BOOST_TEST(refused([&] { coupling::EfgBoundary(b.mls, {Vec2(0, 0.2)}); }, "at least 2"));
    BOOST_TEST(refused(
        [&] {
            coupling::EfgBoundary(b.mls, {Vec2(0, 0.2), Vec2(0, 0.2)});
        },
        "coincide"));
    BOOST_TEST(refused(
        [&] {
            coupling::EfgBoundary(b.mls, {Vec2(0, 0.2), Vec2(0.1, 0.2)}, {12, 13});
        },
        "is not at node"));
    const coupling::EfgBoundary no_nodes(b.mls, {Vec2(0.1, 0.2), Vec2(0.3, 0.2)});
    BOOST_TEST(refused(
        [&] { coupling::EfgBoundaryWall(no_nodes, coupling::ContactVelocityRule::thesis_linear); },
        "must be a node"));
    BOOST_TEST(refused([&] { coupling::contact_velocity_rule("linear"); }, "contact_velocity"));
}
