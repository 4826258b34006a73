// Unit tests of 2D clumps in the DEM kernel (dem/clumps.hpp, dem/clump_mass.hpp): rigid
// bodies of overlapping member discs.
//  - add_clump's bookkeeping: the clump's mass and inertia are density x thickness x the
//    union's, each member carries the clump's mass and index and its rigid velocity;
//  - free flight: momentum, angular momentum and energy kept to round-off, members rigid;
//  - rotation held fixed (hold_clump_rotation): omega = theta = 0 under an off-centre impact;
//  - bad inputs refused with a message naming the parameter.
// The comparisons with oracles, whose numbers the report shows, are studies:
// dem.clump_mass (mass properties against the exact union, cases/kernel/dem/
// study_clump_mass.cpp) and dem.clump_impact (the dumbbell impact against the impulse oracle,
// two clumps colliding, the ledger with friction, a clump at rest; study_clump_impact.cpp).
#define BOOST_TEST_MODULE dem_clump
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "cases/kernel/dem/clump_layouts.hpp"
#include "dem/clump_mass.hpp"
#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "oracles/exact_geometry/clump_area.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

using namespace demefg;
using cases::clump_chain;
using cases::clump_to_oracle;
using verification::rejects;
using verification::within;

namespace {

using Frictionless = dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous>;
constexpr double u = 0x1p-53; // unit round-off

dem::Material elastic(double k, double zeta) {
    dem::Material m;
    m.normal_stiffness = k;
    m.damping_ratio = zeta;
    return m;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    a_clump_takes_the_union_mass_and_inertia_times_density_and_thickness,
    *boost::unit_test::description(
        "add_clump gives the clump density x thickness x the oracle's area and polar moment, its "
        "centre at the oracle's centroid, and each member the clump's mass, inertia and index.")) {
    dem::Scene<2> scene;
    scene.thickness = 0.3;
    scene.particles.add(Vec<2>(5.0, 5.0), Vec<2>::Zero(), 0.1, 1.0); // a free particle first
    const auto members = clump_chain({0.1, 0.06, 0.09}, 0.4, 0.8, Vec<2>(1.0, 2.0));
    const double density = 2500.0;
    const std::size_t c = scene.add_clump(members, density, Vec<2>(0.5, -0.2), 3.0, 0);
    const auto o = oracle::exact::clump_mass_properties(clump_to_oracle(members));
    BOOST_TEST(c == 0u);
    BOOST_TEST(within(scene.clumps.mass[0], density * 0.3 * o.area, 1e-12));
    BOOST_TEST(within(scene.clumps.inertia[0], density * 0.3 * o.polar_moment, 1e-12));
    BOOST_TEST((scene.clumps.position[0] - Vec<2>(o.centroid.x(), o.centroid.y())).norm() <= 1e-13);
    BOOST_TEST(scene.particles.size() == 4u);
    BOOST_TEST(scene.particles.clump[0] == -1);
    for (std::size_t k = 1; k < 4; ++k) {
        BOOST_TEST(scene.particles.clump[k] == 0);
        BOOST_TEST(scene.particles.mass[k] == scene.clumps.mass[0]);
        const Vec<2> r = scene.particles.position[k] - scene.clumps.position[0];
        const Vec<2> v = Vec<2>(0.5, -0.2) + 3.0 * Vec<2>(-r.y(), r.x());
        BOOST_TEST((scene.particles.velocity[k] - v).norm() <= 1e-15);
    }
}

// ---------------------------------------------------------------------------------------------
// Free flight. Without contacts the clump's force and torque are exactly 0, so the leapfrog
// keeps V_x and omega bit for bit and integrates the uniform fall exactly: v^n = v^0 + n dt g,
// X^n = X^0 + n dt v^0 + (n dt)^2 g/2, so the ledger's (1/2) M |v^n|^2 - M g . X^n is constant
// in exact arithmetic. What is left is round-off: N steps of a few operations each on
// quantities of the energy's scale E_s = (1/2) M |v|^2 + M |g| |X| + (1/2) I omega^2, bounded
// by 16 N u E_s. The members are placed afresh from X + R(theta) b each step, so their
// mutual distances carry no accumulated error: 8 u (|X| + |b|).
BOOST_AUTO_TEST_CASE(
    a_free_clump_keeps_momentum_angular_momentum_energy_and_shape_to_round_off,
    *boost::unit_test::description(
        "a spinning clump flying under gravity with no contacts keeps its horizontal momentum, "
        "its angular momentum about its centre and its total energy to round-off at every step, "
        "turns by omega t, and its members keep their mutual distances to round-off.")) {
    dem::Scene<2> scene;
    scene.gravity = Vec<2>(0.0, -9.81);
    scene.materials = {elastic(1e6, 0.0)};
    const auto members = clump_chain({0.1, 0.05, 0.08, 0.06}, 0.3, 1.3, Vec<2>(0.2, 3.0));
    const double omega0 = 7.0;
    scene.add_clump(members, 1000.0, Vec<2>(1.5, 4.0), omega0, 0);
    const double M = scene.clumps.mass[0], I = scene.clumps.inertia[0];
    const Vec<2> v0 = scene.clumps.velocity[0];
    dem::SolverOptions options;
    options.dt = 1e-3;
    dem::Solver<2, Frictionless> solver(scene, Frictionless{}, options);
    std::vector<double> distances;
    const auto& p = scene.particles;
    for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
            distances.push_back(
                (members[std::size_t(a)].centre - members[std::size_t(b)].centre).norm());
    const int steps = 1500;
    double energy0 = 0.0;
    for (int n = 0; n < steps; ++n) {
        solver.step();
        const double energy = solver.energy().total();
        if (n == 0) energy0 = energy;
        const double X = scene.clumps.position[0].norm();
        const double scale =
            0.5 * M * (v0.squaredNorm() + 2 * 9.81 * 9.81 * n * options.dt * n * options.dt) +
            M * 9.81 * X + 0.5 * I * omega0 * omega0;
        BOOST_TEST_CONTEXT("step " << n) {
            BOOST_TEST(M * scene.clumps.velocity[0].x() == M * v0.x());
            BOOST_TEST(I * scene.clumps.angular_velocity[0] == I * omega0);
            BOOST_TEST(std::abs(energy - energy0) <= 16.0 * (n + 1) * u * scale);
            int pair = 0;
            for (int a = 0; a < 4; ++a)
                for (int b = a + 1; b < 4; ++b) {
                    const double d =
                        (p.position[std::size_t(a)] - p.position[std::size_t(b)]).norm();
                    BOOST_TEST(std::abs(d - distances[std::size_t(pair++)]) <= 8.0 * u * (X + 0.5));
                }
        }
    }
    BOOST_TEST(within(scene.clumps.angle[0], omega0 * steps * options.dt, 4.0 * steps * u));
    BOOST_TEST(solver.energy().rotational == 0.5 * I * omega0 * omega0);
}

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(
    bad_clumps_are_refused_naming_the_parameter,
    *boost::unit_test::description(
        "add_clump refuses no members, a radius <= 0 or non-finite, max/min radius > 1e3, a "
        "member disjoint from the rest, a density <= 0, and clumps in 3D; the solver refuses body "
        "damping with clumps; each with one line naming the parameter, its value and the range.")) {
    dem::Scene<2> scene;
    const Vec<2> o = Vec<2>::Zero();
    rejects([&] { scene.add_clump({}, 1000.0); }, {"members", "at least one"});
    rejects(
        [&] {
            scene.add_clump({{o, 0.1}, {Vec<2>(0.1, 0), 0.0}}, 1000.0);
        },
        {"member 1", "radius = 0", "(0, inf)"});
    rejects([&] { scene.add_clump({{o, -0.1}}, 1000.0); }, {"member 0", "radius = -0.1"});
    rejects([&] { scene.add_clump({{o, std::nan("")}}, 1000.0); }, {"member 0", "radius = nan"});
    rejects(
        [&] {
            scene.add_clump({{o, 0.1}, {Vec<2>(0.05, 0), 1e-5}}, 1000.0);
        },
        {"max/min radius = 10000", "[1, 1000]"});
    rejects(
        [&] {
            scene.add_clump({{o, 0.1}, {Vec<2>(0.15, 0), 0.1}, {Vec<2>(0.5, 0), 0.1}}, 1000.0);
        },
        {"member 2", "disjoint", "connected"});
    rejects([&] { scene.add_clump({{o, 0.1}}, 0.0); }, {"density = 0", "(0, inf)"});
    rejects([&] { scene.add_clump({{o, 0.1}}, -5.0); }, {"density = -5", "(0, inf)"});
    BOOST_TEST(scene.clumps.size() == 0u); // nothing half-added
    BOOST_TEST(scene.particles.size() == 0u);
    dem::Scene<3> space;
    rejects([&] { space.add_clump({{o, 0.1}}, 1000.0); }, {"3D", "not supported yet"});
    // Touching members (0 % overlap) are connected.
    BOOST_CHECK_NO_THROW(scene.add_clump({{o, 0.1}, {Vec<2>(0.2, 0), 0.1}}, 1000.0));
    scene.materials = {elastic(1e6, 0.0)};
    dem::SolverOptions options;
    options.dt = 1e-4;
    options.global_damping = 0.1;
    rejects([&] { dem::Solver<2, Frictionless>(scene, Frictionless{}, options); },
            {"global_damping = 0.1", "not supported", "clumps"});
}

// ---------------------------------------------------------------------------------------------
// Rotation held fixed (Scene::hold_clump_rotation; thesis §5.4.8 "rolling was restricted"). A
// dumbbell falls on a rigid plane tilted so that only its lower member touches it: the normal
// force's line misses the centre of mass, so a free clump turns (its torque is the force times
// a lever arm of the member offset, nonzero once the contact is open), and one held fixed does
// not: omega and theta stay exactly 0 (the kick is skipped, not cancelled). The ledger of the
// held clump balances to the same order as the free one's: the constraint does no work.
BOOST_AUTO_TEST_CASE(
    a_clump_held_fixed_in_rotation_keeps_omega_zero_when_hit_off_centre,
    *boost::unit_test::description(
        "a dumbbell hitting a plane with one member off its centre's vertical turns when free "
        "(|omega| > 0.1 rad/s after the impact) and keeps omega = theta = 0 exactly with "
        "hold_clump_rotation, its ledger balancing within 1e-3 of the impact energy; an index "
        "that names no clump is refused.")) {
    const auto run = [](bool hold, double& omega, double& theta, double& balance) {
        dem::Scene<2> scene;
        scene.gravity = Vec<2>(0.0, -9.81);
        scene.materials = {elastic(1e6, 0.1)};
        // Members at x = 0 and x = 0.15 (radius 0.1): the left one 0.05 m lower, so it meets
        // the plane y = 0 first, 0.075 m to the left of the centre of mass.
        const std::vector<dem::ClumpMember> members{{Vec<2>(0.0, 0.12), 0.1},
                                                    {Vec<2>(0.15, 0.17), 0.1}};
        scene.add_clump(members, 1000.0, Vec<2>(0.0, -1.0), 0.0, 0);
        if (hold) scene.hold_clump_rotation(0);
        scene.add_plane(Vec<2>::Zero(), Vec<2>(0.0, 1.0));
        dem::SolverOptions options;
        options.dt = 1e-5;
        dem::Solver<2, Frictionless> solver(scene, Frictionless{}, options);
        double e0 = 0.0, worst = 0.0;
        for (int n = 0; n < 20000; ++n) { // 0.2 s: the impact (~5 ms) and after
            solver.step();
            if (n == 0) e0 = solver.energy().total();
            worst = std::max(worst, std::abs(solver.energy().total() - e0));
            if (hold && (scene.clumps.angular_velocity[0] != 0.0 || scene.clumps.angle[0] != 0.0))
                break;
        }
        omega = scene.clumps.angular_velocity[0];
        theta = scene.clumps.angle[0];
        balance = worst / (0.5 * scene.clumps.mass[0] * 1.0);
    };
    double omega = 0, theta = 0, balance = 0;
    run(false, omega, theta, balance);
    BOOST_TEST(std::abs(omega) > 0.1); // it turns: the lever arm is 0.075 m
    // The lagged dashpot's ledger error is first order in dt, of the order zeta omega dt =
    // 0.1 x sqrt(1e6 / 60) x 1e-5 = 1.3e-4 of the impact energy (M = 59 kg/m); 1e-3 leaves a
    // factor of seven.
    BOOST_TEST(balance <= 1e-3);
    run(true, omega, theta, balance);
    BOOST_TEST(omega == 0.0);
    BOOST_TEST(theta == 0.0);
    BOOST_TEST(balance <= 1e-3);
    dem::Scene<2> scene;
    rejects([&] { scene.hold_clump_rotation(0); }, {"clump 0", "outside"});
}

// ---------------------------------------------------------------------------------------------
// The normal stability check of a free clump's member (Clumps::normal_factor). A dumbbell rests
// its lower member on a plane 0.075 m to the left of its centre of mass: the contact point
// moves along the normal with the clump's mass there, m* = 1/(1/M + 0.075^2/I) < M, and the
// leapfrog step is stable for dt < 2 sqrt(m*/k) (undamped). A step between that limit and
// 2 sqrt(M/k), the limit of the clump's whole mass, is refused; the limit the error names is
// the bound the kernel uses, 2 sqrt(M f/k) with f = I/(I + M d^2), d = |b| >= 0.075, which lies
// below the true limit; the same step is accepted when the rotation is held fixed (then the
// mass along the normal is M), and a step just below the bound is accepted.
BOOST_AUTO_TEST_CASE(
    a_free_clump_is_refused_a_step_its_member_contact_cannot_take,
    *boost::unit_test::description(
        "a dumbbell touching a plane off its centre of mass: dt between 2 sqrt(m*/k) (m* the "
        "clump's mass along the normal at the contact) and 2 sqrt(M/k) is refused, naming the "
        "bound 2 sqrt(M I/(I + M d^2)/k) <= 2 sqrt(m*/k); accepted with the rotation held "
        "fixed, and just below the bound.")) {
    constexpr double k = 1e6; // [N/m], undamped
    const auto scene_of = [&](bool hold) {
        dem::Scene<2> scene;
        scene.materials = {elastic(k, 0.0), dem::Material{}}; // the plane rigid: k is the disc's
        // Members at x = 0 and 0.15 (radius 0.1), the left one 0.05 m lower and 1e-4 m into
        // the plane y = 0, moving down at 1 m/s: in contact at the first step.
        const std::vector<dem::ClumpMember> members{{Vec<2>(0.0, 0.0999), 0.1},
                                                    {Vec<2>(0.15, 0.1499), 0.1}};
        scene.add_clump(members, 1000.0, Vec<2>(0.0, -1.0), 0.0, 0);
        if (hold) scene.hold_clump_rotation(0);
        scene.add_plane(Vec<2>::Zero(), Vec<2>(0.0, 1.0), Vec<2>::Zero(), 1);
        return scene;
    };
    const dem::Scene<2> probe = scene_of(false);
    const double M = probe.clumps.mass[0], I = probe.clumps.inertia[0];
    const Vec<2> b = probe.clumps.offset[0];                   // member 0 from the centre of mass
    BOOST_TEST(within(std::abs(b.x()), 0.075, 1e-12));         // equal members: X at their midpoint
    const double m_star = 1.0 / (1.0 / M + b.x() * b.x() / I); // (b x n)^2 = b_x^2, n = e_y
    const double d2 = std::max(b.squaredNorm(), probe.clumps.offset[1].squaredNorm());
    const double bound = 2.0 * std::sqrt(M * I / (I + M * d2) / k);
    const double true_limit = 2.0 * std::sqrt(m_star / k), whole = 2.0 * std::sqrt(M / k);
    BOOST_TEST(bound <= true_limit);
    BOOST_TEST(true_limit < whole);
    const auto first_steps = [&](bool hold, double dt) {
        dem::Scene<2> scene = scene_of(hold);
        dem::SolverOptions options;
        options.dt = dt;
        dem::Solver<2, Frictionless> solver(scene, Frictionless{}, options);
        for (int n = 0; n < 3; ++n)
            solver.step();
    };
    const double between = 0.5 * (true_limit + whole);
    try {
        first_steps(false, between);
        BOOST_FAIL("a step above the member contact's limit was taken");
    } catch (const dem::InstabilityError& e) {
        BOOST_TEST(std::string(e.what()).find("stable limit") != std::string::npos);
        // the named limit is the bound (sqrt and the series rule: a few ulp)
        BOOST_TEST(within(e.stable_dt, bound, 1e-12));
    }
    BOOST_CHECK_NO_THROW(first_steps(true, between));
    BOOST_CHECK_NO_THROW(first_steps(false, 0.99 * bound));
}
