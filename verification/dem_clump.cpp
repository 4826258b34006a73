// Verification of 2D clumps in the DEM kernel (dem/clumps.hpp, dem/clump_mass.hpp): rigid
// bodies of overlapping member discs.
//  - add_clump's bookkeeping: the clump's mass and inertia are density x thickness x the
//    union's (the mass properties against the exact union are the study dem.clump_mass,
//    cases/kernel/dem/study_clump_mass.cpp);
//  - free flight: momentum, angular momentum and energy kept to round-off, members rigid;
//  - a dumbbell dropped on a frictionless plane against the impulse oracle
//    (oracles/granular/dumbbell_impact.hpp), converging as k^{-1/2};
//  - two clumps colliding with several contacts at once: momentum and angular momentum to
//    round-off, energy to O(dt^2);
//  - a clump resting on a plane: the contact forces carry its weight, the torques balance;
//  - bad inputs refused with a message naming the parameter.
#define BOOST_TEST_MODULE dem_clump
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "cases/kernel/dem/clump_layouts.hpp"
#include "dem/clump_mass.hpp"
#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "oracles/contact/restitution_closed_form.hpp"
#include "oracles/exact_geometry/clump_area.hpp"
#include "oracles/granular/dumbbell_impact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace demefg;
using cases::clump_chain;
using cases::clump_to_oracle;
using verification::rejects;
using verification::within;

namespace {

using Frictionless = dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous>;
constexpr double u = 0x1p-53; // unit round-off
constexpr double pi = std::numbers::pi;

/// Least-squares slope of log y against log x.
double log_slope(const std::vector<double>& x, const std::vector<double>& y) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
        const double a = std::log(x[k]), b = std::log(y[k]);
        sx += a;
        sy += b;
        sxx += a * a;
        sxy += a * b;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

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
// The dumbbell impact. Two discs r = 0.1 m, centres 2d = 0.12 m apart (overlap 40 %), tilted,
// spinning and moving, gravity off, touching the frictionless plane y = 0 at t = 0; the kernel's
// post-impact V and omega against the impulse oracle fed with the oracle's mass properties.
// Error model: the contact lasts T_c = pi sqrt(m_eff/k), m_eff = 1/(1/M + (r_c x n)^2/I);
// the body turns by omega T_c meanwhile and the lever arm r_c x n changes by O(omega T_c r),
// so the impulse's moment is off by O(T_c): error ~ k^{-1/2}. The time step is T_c/2000, so
// the leapfrog's own error, O((dt/T_c)^2) = O(1e-6) relative, is far below the finest
// O(omega T_c) = 4.1e-3. Asserted: the least-squares slope of log error against log k over
// k = 1e5 ... 1e8 within 0.5 +- 0.1 (the O(T_c^2) term bends the coarse end), and the
// finest error below 2 omega T_c.
namespace {

struct DumbbellRun {
    double error; ///< max over v_n, v_t, r omega of |kernel - oracle|, over v_n
    double turn;  ///< omega T_c: the angle the body turns during the contact [rad]
};

DumbbellRun drop_dumbbell(double k, double zeta) {
    const double r = 0.1, d = 0.06, theta = -0.7, density = 1000.0;
    const Vec<2> axis(std::cos(theta), std::sin(theta));
    const double lowest = d * std::abs(axis.y()) + r; // centre height at touching
    const Vec<2> X(0.0, lowest);
    const std::vector<dem::ClumpMember> members{{X + d * axis, r}, {X - d * axis, r}};
    const auto mp = oracle::exact::clump_mass_properties(clump_to_oracle(members));
    oracle::Dumbbell body;
    body.mass = density * mp.area;
    body.inertia = density * mp.polar_moment;
    body.disc_radius = r;
    body.half_distance = d;
    body.angle = theta;
    body.velocity = Eigen::Vector2d(0.3, -1.0);
    body.angular_velocity = 2.0;
    const auto arm_oracle = oracle::dumbbell_impact(body, Eigen::Vector2d(0, 1), 1.0);
    const double arm = arm_oracle.contact_arm.x(); // r_c x n with n = y
    const double m_eff = 1.0 / (1.0 / body.mass + arm * arm / body.inertia);
    // The kernel's dashpot takes the clump's mass: c = 2 zeta sqrt(M k), so the oscillator of
    // mass m_eff sees zeta_eff = zeta sqrt(M/m_eff), and e follows from Kawaguchi's relation.
    const double zeta_eff = zeta * std::sqrt(body.mass / m_eff);
    const double e = oracle::kawaguchi_restitution(zeta_eff);
    const auto expected = oracle::dumbbell_impact(body, Eigen::Vector2d(0, 1), e);
    BOOST_REQUIRE(expected.other_disc_gap > 0.0);

    dem::Scene<2> scene;
    dem::Material plane; // rigid
    plane.damping_ratio = zeta;
    scene.materials = {elastic(k, zeta), plane};
    scene.add_clump(members, density, Vec<2>(0.3, -1.0), 2.0, 0);
    scene.add_plane(Vec<2>::Zero(), Vec<2>(0.0, 1.0), Vec<2>::Zero(), 1);
    BOOST_REQUIRE(within(scene.clumps.mass[0], body.mass, 1e-12));
    const double T_c = pi * std::sqrt(m_eff / k);
    dem::SolverOptions options;
    options.dt = T_c / 2000.0;
    dem::Solver<2, Frictionless> solver(scene, Frictionless{}, options);
    bool touched = false;
    while (true) {
        solver.step();
        if (!solver.contacts().empty()) touched = true;
        if (touched && solver.contacts().empty()) break;
        BOOST_REQUIRE(solver.time() < 10.0 * T_c);
    }
    // After the contact the clump flies freely: V^{n+1/2}, omega^{n+1/2} are the post-impact
    // state exactly.
    const Vec<2> v = scene.clumps.velocity[0];
    const double w = scene.clumps.angular_velocity[0];
    const double vn = expected.normal_speed;
    const double error =
        std::max({std::abs(v.y() - expected.velocity.y()), std::abs(v.x() - expected.velocity.x()),
                  r * std::abs(w - expected.angular_velocity)}) /
        vn;
    return {error, body.angular_velocity * T_c};
}

} // namespace

BOOST_AUTO_TEST_CASE(
    a_dumbbell_on_a_frictionless_plane_converges_to_the_impulse_oracle_as_k_to_the_minus_half,
    *boost::unit_test::description(
        "the post-impact v_n, v_t and omega of a tilted, spinning dumbbell of overlapping discs "
        "dropped on a frictionless plane converge to the hard-contact impulse oracle with an "
        "observed order 0.5 +- 0.1 in the normal stiffness (undamped, e = 1, and zeta = 0.1 with "
        "e from the contact's effective mass), dt = T_c/2000.")) {
    for (const double zeta : {0.0, 0.1}) {
        std::vector<double> stiffness, errors;
        double finest_turn = 0.0;
        for (double k = 1e5; k < 1.1e8; k *= 4.0) {
            const DumbbellRun run = drop_dumbbell(k, zeta);
            stiffness.push_back(k);
            errors.push_back(run.error);
            finest_turn = run.turn;
            BOOST_TEST_MESSAGE("zeta " << zeta << " k " << k << " error " << run.error
                                       << " omega T_c " << run.turn);
        }
        const double order = -log_slope(stiffness, errors);
        BOOST_TEST_MESSAGE("zeta " << zeta << ": observed order " << order << " in k");
        BOOST_TEST(std::abs(order - 0.5) <= 0.1);
        BOOST_TEST(errors.back() <= 2.0 * finest_turn);
    }
}

// ---------------------------------------------------------------------------------------------
// Two clumps colliding, frictionless and undamped, gravity off. Every contact force acts on
// the two members along their line of centres, equal and opposite, so the total force and the
// total torque about the origin vanish; the leapfrog then keeps P = sum M V^{n+1/2} and
// L = sum (I omega^{n+1/2} + M X^n x V^{n+1/2}) exactly (the drift leaves X x V unchanged, the
// kick adds dt times the total torque). Round-off: each step adds a few u of the largest
// contact impulse F_max dt to each: bounded by 32 N u F_max dt (P) and that times the extent
// (L). The energy error of the leapfrog is O(dt^2): asserted as an observed order 2 +- 0.3
// from dt = T_c/50 to T_c/400.
namespace {

struct Collision {
    double momentum_error, angular_error, momentum_bound, angular_bound;
    double energy_error;
    std::size_t most_contacts;
};

Collision collide(double dt_fraction) {
    dem::Scene<2> scene;
    const double k = 1e6;
    scene.materials = {elastic(k, 0.0)};
    // An upright dumbbell (members overlapping 25 %) and an L of three members approaching it
    // side on, slightly offset and spinning: both members of the dumbbell hit the L's column.
    const std::vector<dem::ClumpMember> a{{Vec<2>(-0.3, 0.0), 0.1}, {Vec<2>(-0.3, 0.15), 0.1}};
    const std::vector<dem::ClumpMember> b{
        {Vec<2>(0.0, 0.02), 0.1}, {Vec<2>(0.0, 0.17), 0.1}, {Vec<2>(0.12, 0.17), 0.08}};
    scene.add_clump(a, 1000.0, Vec<2>(0.8, 0.0), 0.5, 0);
    scene.add_clump(b, 1500.0, Vec<2>(-0.6, 0.1), -1.0, 0);
    const double m_c =
        scene.clumps.mass[0] * scene.clumps.mass[1] / (scene.clumps.mass[0] + scene.clumps.mass[1]);
    const double T_c = pi * std::sqrt(m_c / k);
    dem::SolverOptions options;
    options.dt = T_c * dt_fraction;
    dem::Solver<2, Frictionless> solver(scene, Frictionless{}, options);
    const auto& c = scene.clumps;
    auto momentum = [&] { return Vec<2>(c.mass[0] * c.velocity[0] + c.mass[1] * c.velocity[1]); };
    auto angular = [&] {
        double L = 0.0;
        for (std::size_t b = 0; b < 2; ++b) {
            const Vec<2>& X = c.position[b];
            const Vec<2>& V = c.velocity[b];
            L += c.inertia[b] * c.angular_velocity[b] + c.mass[b] * (X.x() * V.y() - X.y() * V.x());
        }
        return L;
    };
    // P and L of V^{-1/2} with X^0: the pairing the leapfrog keeps.
    const Vec<2> P0 = momentum();
    const double L0 = angular();
    Collision out{0, 0, 0, 0, 0, 0};
    double energy0 = 0.0, f_max = 0.0;
    bool touched = false;
    long n = 0, after = 0; // steps; steps since the last contact ended
    for (; after < 100; ++n) {
        BOOST_REQUIRE(solver.time() < 1.0);
        solver.step();
        if (n == 0) energy0 = solver.energy().total();
        out.most_contacts = std::max(out.most_contacts, solver.contacts().size());
        for (const auto& contact : solver.contacts())
            f_max = std::max(f_max, std::abs(contact.force.total));
        if (!solver.contacts().empty()) touched = true;
        after = touched && solver.contacts().empty() ? after + 1 : 0;
        out.momentum_error = std::max(out.momentum_error, (momentum() - P0).norm());
        out.angular_error = std::max(out.angular_error, std::abs(angular() - L0));
        out.energy_error = std::max(out.energy_error, std::abs(solver.energy().total() - energy0));
    }
    BOOST_REQUIRE(touched);
    const double extent = 1.0; // |X| + the clumps' size [m], generous
    out.momentum_bound = 32.0 * double(n) * u * f_max * options.dt + 8 * u * P0.norm();
    out.angular_bound = out.momentum_bound * extent + 8 * u * std::abs(L0);
    out.energy_error /= energy0;
    return out;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    two_colliding_clumps_keep_momentum_and_angular_momentum_to_round_off_and_energy_to_dt_squared,
    *boost::unit_test::description(
        "two clumps colliding with several contacts at once (frictionless, undamped) keep their "
        "total momentum and angular momentum to round-off, and their energy with an error of "
        "observed order 2 +- 0.3 in dt.")) {
    std::vector<double> dts, errors;
    for (const double fraction : {1.0 / 50, 1.0 / 100, 1.0 / 200, 1.0 / 400}) {
        const Collision c = collide(fraction);
        BOOST_TEST_MESSAGE("dt = T_c * " << fraction << ": |dP| " << c.momentum_error << " (bound "
                                         << c.momentum_bound << "), |dL| " << c.angular_error
                                         << " (bound " << c.angular_bound << "), energy error "
                                         << c.energy_error << ", most contacts "
                                         << c.most_contacts);
        BOOST_TEST(c.most_contacts >= 2u);
        BOOST_TEST(c.momentum_error <= c.momentum_bound);
        BOOST_TEST(c.angular_error <= c.angular_bound);
        dts.push_back(fraction);
        errors.push_back(c.energy_error);
    }
    const double order = log_slope(dts, errors);
    BOOST_TEST_MESSAGE("energy error: observed order " << order << " in dt");
    BOOST_TEST(std::abs(order - 2.0) <= 0.3);
}

// ---------------------------------------------------------------------------------------------
// A clump at rest on a plane. An asymmetric L of three members (two on the plane, the third on
// top of one of them) starts at its touching height, at rest, under gravity, with a damped
// frictionless contact (zeta = 0.7). Its vertical and rocking modes decay at least as
// exp(-zeta omega_min t), omega_min the slowest of them ~ sqrt(k/M); after 60 / (zeta
// omega_min) the residual is ~e^-60 of the initial sag, below round-off: the velocities at
// the round-off floor (below), the contact forces carry M g to 1e-9 and their moments about the
// centre of mass balance to 1e-9 M g r. The two contact forces split M g by the lever rule about
// the oracle's centroid, F_1 = M g (x_2 - X)/(x_2 - x_1), to 1e-4: the settled tilt, (delta_1 -
// delta_2)/(x_2 - x_1) ~ M g / (k r) = 1e-5, moves the contact points by ~1e-5 r (frictionless: no
// horizontal force, so X_x and x_i keep their initial abscissae but for that tilt).
BOOST_AUTO_TEST_CASE(
    a_clump_resting_on_a_plane_carries_its_weight_and_balances_its_torque,
    *boost::unit_test::description(
        "a three-member clump released on a plane under gravity with a damped frictionless "
        "contact comes to rest; its two contact forces sum to its weight, their moments about its "
        "centre cancel, and they split the weight by the lever rule about the oracle's "
        "centroid.")) {
    const double r = 0.05, g = 9.81, density = 2000.0;
    const std::vector<dem::ClumpMember> members{
        {Vec<2>(0.0, r), r}, {Vec<2>(0.08, r), r}, {Vec<2>(0.08, r + 0.07), 0.04}};
    const auto mp = oracle::exact::clump_mass_properties(clump_to_oracle(members));
    const double M = density * mp.area;
    const double k = M * g / (1e-5 * r); // static sag ~ 1e-5 r
    dem::Scene<2> scene;
    scene.gravity = Vec<2>(0.0, -g);
    dem::Material plane;
    plane.damping_ratio = 0.7;
    scene.materials = {elastic(k, 0.7), plane};
    scene.add_clump(members, density, Vec<2>::Zero(), 0.0, 0);
    scene.add_plane(Vec<2>::Zero(), Vec<2>(0.0, 1.0), Vec<2>::Zero(), 1);
    const double omega_min = std::sqrt(k / M) * 0.25; // rocking is slower than bouncing; margin
    const double T = 2 * pi / std::sqrt(k / M);
    dem::SolverOptions options;
    options.dt = T / 100.0;
    dem::Solver<2, Frictionless> solver(scene, Frictionless{}, options);
    const double run = 60.0 / (0.7 * omega_min);
    const auto& c = scene.clumps;
    while (solver.time() < run)
        solver.step();
    // At rest the state is a floating-point fixed point: a velocity whose drift dt v is below
    // the round-off of the position (u |X|) moves nothing and so changes no force. The floor
    // is then ~ u |X| / dt; asserted 16 u (|X| + r) / dt = 1.7e-11 m/s, against ~7e-5 m/s
    // at the first contact.
    const double floor = 16.0 * u * (c.position[0].norm() + r) / options.dt;
    BOOST_TEST_MESSAGE("at rest: |V| = " << c.velocity[0].norm()
                                         << ", r |omega| = " << r * std::abs(c.angular_velocity[0])
                                         << " (floor " << floor << " m/s)");
    BOOST_TEST(c.velocity[0].norm() <= floor);
    BOOST_TEST(std::abs(c.angular_velocity[0]) * r <= floor);
    BOOST_REQUIRE(solver.contacts().size() == 2u);
    double lift = 0.0, moment = 0.0;
    std::vector<double> forces(2, 0.0);
    for (const auto& contact : solver.contacts()) {
        const Vec<2> x = contact.point(scene.particles.position[std::size_t(contact.particle)],
                                       scene.particles.radius[std::size_t(contact.particle)]);
        const Vec<2> f = contact.force.total * contact.normal;
        lift += f.y();
        const Vec<2> arm = x - c.position[0];
        moment += arm.x() * f.y() - arm.y() * f.x();
        forces[std::size_t(contact.particle - c.first[0])] = contact.force.total;
    }
    BOOST_TEST(within(lift, M * g, 1e-9));
    BOOST_TEST(std::abs(moment) <= 1e-9 * M * g * r);
    const double X = mp.centroid.x(), x1 = 0.0, x2 = 0.08;
    BOOST_TEST(within(forces[0], M * g * (x2 - X) / (x2 - x1), 1e-4));
    BOOST_TEST(within(forces[1], M * g * (X - x1) / (x2 - x1), 1e-4));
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
// The ledger with friction and dashpots: a spinning L-shaped clump thrown onto a plane under
// gravity (linear spring, viscous dashpot zeta = 0.3, shear spring k_t = k_n with Coulomb
// mu = 0.4), bouncing, sliding and rocking on several contacts at once. The ledger's total
// (kinetic + rotational + potential + strain + dissipated - boundary work) stays constant up
// to the leapfrog's O(dt^2) error: the largest drift over the run, at dt = T_c/50 ... T_c/400,
// has an observed order 2 +- 0.4 (contacts opening and closing between steps leave
// irregular O(dt^2) remainders, so the band is wider than the smooth collision's), and the
// finest drift is below 1e-3 of the energy dissipated.
namespace {

using Frictional =
    dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous, dem::tangential::LinearHistory>;

struct LedgerRun {
    double drift, dissipated;
    std::size_t most_contacts;
};

LedgerRun throw_clump(double dt_fraction) {
    dem::Scene<2> scene;
    scene.gravity = Vec<2>(0.0, -9.81);
    const double k = 1e6;
    dem::Material grain = elastic(k, 0.3), plane;
    grain.shear_stiffness = k;
    grain.friction = plane.friction = 0.4;
    plane.damping_ratio = 0.3;
    scene.materials = {grain, plane};
    const std::vector<dem::ClumpMember> members{
        {Vec<2>(0.0, 0.12), 0.05}, {Vec<2>(0.07, 0.12), 0.05}, {Vec<2>(0.07, 0.19), 0.04}};
    scene.add_clump(members, 2000.0, Vec<2>(1.0, -0.5), -6.0, 0);
    scene.add_plane(Vec<2>::Zero(), Vec<2>(0.0, 1.0), Vec<2>::Zero(), 1);
    const double T_c = pi * std::sqrt(scene.clumps.mass[0] / k);
    dem::SolverOptions options;
    options.dt = T_c * dt_fraction;
    dem::Solver<2, Frictional> solver(scene, Frictional{}, options);
    LedgerRun out{0, 0, 0};
    double energy0 = 0.0;
    for (long n = 0; solver.time() < 0.4; ++n) {
        solver.step();
        const auto& e = solver.energy();
        if (n == 0) energy0 = e.total();
        out.drift = std::max(out.drift, std::abs(e.total() - energy0));
        out.dissipated = e.dashpot + e.slip;
        out.most_contacts = std::max(out.most_contacts, solver.contacts().size());
    }
    return out;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    the_energy_ledger_balances_to_dt_squared_for_a_clump_with_friction_and_dashpots,
    *boost::unit_test::description(
        "a spinning clump thrown onto a plane with a damped frictional contact: the ledger's "
        "total energy plus dissipation stays constant with an error of observed order 2 +- 0.4 "
        "in dt, the finest below 1e-3 of the energy dissipated.")) {
    std::vector<double> dts, drifts;
    LedgerRun finest{};
    for (const double fraction : {1.0 / 50, 1.0 / 100, 1.0 / 200, 1.0 / 400}) {
        finest = throw_clump(fraction);
        BOOST_TEST_MESSAGE("dt = T_c * " << fraction << ": ledger drift " << finest.drift
                                         << " J of " << finest.dissipated << " J dissipated, "
                                         << finest.most_contacts << " contacts at most");
        dts.push_back(fraction);
        drifts.push_back(finest.drift);
    }
    const double order = log_slope(dts, drifts);
    BOOST_TEST_MESSAGE("ledger drift: observed order " << order << " in dt");
    BOOST_TEST(std::abs(order - 2.0) <= 0.4);
    BOOST_TEST(finest.most_contacts >= 2u);
    BOOST_TEST(finest.drift <= 1e-3 * finest.dissipated);
}
