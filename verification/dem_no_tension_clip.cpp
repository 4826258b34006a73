// The no-tension clip reached by a run (label verification): a sphere resting on a plane at
// its static overlap is kicked upwards so fast that the dashpot would pull (c v0 > k delta_s
// = m g), and it must leave while its overlap is still positive. With tension=no_tension the
// contact is open all along but carries no force, so the sphere is in free flight from the
// first step: the leapfrog integrates a constant acceleration exactly, and its heights are
// z0 + v0 t - g t^2/2 to round-off, the oracle here. (The restitution case ends a no-tension
// contact where the unclamped force crosses zero, so none of its runs reaches the clip.)
#define BOOST_TEST_MODULE dem_no_tension_clip
#include <boost/test/unit_test.hpp>

#include "dem/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace demefg::dem;
using demefg::Vec;

BOOST_AUTO_TEST_CASE(
    a_kicked_resting_sphere_leaves_in_free_flight,
    *boost::unit_test::description(
        "a sphere resting on its static overlap delta_s = m g/k, kicked upwards at v0 with c v0 "
        "= 4.3 m g (linear spring, viscous zeta 0.5, no_tension): the clip holds the force at "
        "0 for every step of the remaining contact (about 20), and the heights follow free "
        "flight z0 + v0 t - g t^2/2 to round-off (4 steps u z), also after the contact ends")) {
    const double r = 5e-3, m = particle_mass<3>(2600.0, r), k = 1e5, zeta = 0.5, g = 9.81;
    const double overlap = m * g / k, c = 2.0 * zeta * std::sqrt(m * k);
    const double v0 = 4.3 * m * g / c; // the dashpot would pull 3.3 m g at the start
    Scene<3> scene;
    Material bead;
    bead.normal_stiffness = k;
    bead.damping_ratio = zeta;
    scene.materials = {bead};
    scene.gravity = Vec<3>(0, 0, -g);
    const double z0 = r - overlap;
    scene.particles.add(Vec<3>(0, 0, z0), Vec<3>(0, 0, v0), r, m);
    scene.add_plane(Vec<3>::Zero(), Vec<3>::UnitZ(), Vec<3>::Zero(), 0);
    using M = ContactModel<normal::Hooke, damping::Viscous>;
    M model;
    model.tension = TensionPolicy::no_tension;
    SolverOptions o;
    o.dt = 0.01 * std::sqrt(m / k);
    Solver<3, M> solver(scene, model, o);
    const auto& p = solver.scene().particles;
    long clipped_steps = 0;
    double worst = 0.0;
    const long steps = 200;
    for (long n = 1; n <= steps; ++n) {
        solver.step();
        for (const auto& contact : solver.contacts()) {
            BOOST_TEST(contact.force.total == 0.0); // the clip: no pull, and nothing to push
            ++clipped_steps;
        }
        const double t = double(n) * o.dt;
        const double free_flight = z0 + v0 * t - 0.5 * g * t * t;
        worst = std::max(worst, std::abs(p.position[0].z() - free_flight));
    }
    const double travel = v0 * double(steps) * o.dt;
    BOOST_TEST_MESSAGE(clipped_steps << " clipped steps; worst height error " << worst
                                     << " m of a travel " << travel << " m");
    BOOST_TEST(clipped_steps >= 10); // the clip was reached, on several steps
    BOOST_TEST(solver.contacts().empty());
    // Free flight in the leapfrog is exact but for round-off: a few ulps of the height per
    // step, 4 steps u (z0 + travel) [m]; the unclipped dashpot would move the sphere by
    // ~ 1e-8 m over the contact.
    BOOST_TEST(worst <=
               4.0 * double(steps) * std::numeric_limits<double>::epsilon() * (z0 + travel));
}

BOOST_AUTO_TEST_CASE(
    the_clip_acts_from_the_first_newton_of_pull,
    *boost::unit_test::description(
        "the contact law alone, with prescribed kinematics whose unclipped total k delta + c "
        "delta_dot runs from +2 % to -2 % of the spring force k delta (the band where the "
        "force crosses zero): with no_tension the total is max(k delta + c delta_dot, 0) and "
        "the dashpot's share total - spring (to an ulp)")) {
    using M = ContactModel<normal::Hooke, damping::Viscous>;
    M model;
    model.tension = TensionPolicy::no_tension;
    Material bead, wall;
    bead.normal_stiffness = 1e5;
    bead.damping_ratio = wall.damping_ratio = 0.5;
    const double m = 1e-3, overlap = 1e-6;
    const auto pair = model.prepare(MaterialPair{bead, wall, 5e-3, rigid, m, rigid});
    const double spring = 1e5 * overlap, c = 2.0 * 0.5 * std::sqrt(m * 1e5);
    for (int i = -20; i <= 20; ++i) {
        const double unclipped = 0.001 * i * spring; // -2 % ... +2 % of k delta
        ContactKinematics<3> k;
        k.overlap = overlap;
        k.normal = Vec<3>::UnitZ();
        k.overlap_rate = (unclipped - spring) / c;
        k.dt = 1e-7;
        M::History<3> h;
        const auto out = model.evaluate<3>(k, pair, h);
        const double expected = std::max(spring + c * k.overlap_rate, 0.0);
        BOOST_TEST(out.normal.total == expected, "at " << 0.1 * i << " % of k delta");
        // total = spring + dashpot in floating point: the identity holds to an ulp of the spring.
        BOOST_TEST(std::abs(out.normal.dashpot - (out.normal.total - out.normal.spring)) <=
                   4.0 * std::numeric_limits<double>::epsilon() * spring);
    }
}
