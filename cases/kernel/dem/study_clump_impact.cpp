// Study — contacts of 2D clumps (core/dem/clumps.hpp, the clump pass of core/dem/solver.hpp):
//  1. a tilted, spinning dumbbell of overlapping discs dropped on a frictionless plane, against
//     the hard-contact impulse oracle (oracles/granular/dumbbell_impact.hpp) as the normal
//     stiffness grows, undamped (e = 1) and damped (zeta = 0.1);
//  2. two clumps colliding with several contacts at once: momentum and angular momentum to
//     round-off, energy to O(dt^2);
//  3. a spinning clump thrown onto a plane with friction and dashpots: the energy ledger
//     balances to O(dt^2);
//  4. a clump resting on a plane: the contact forces carry its weight, the torques balance, the
//     weight splits by the lever rule about the oracle's centroid.
// Each error model sits with its part below. Every table row carries the run's wall time.
//
// Labels: verification. Sample runs:
//   demefg report --out /tmp/rep --filter 'dem.clump_impact'
//   ctest --test-dir build -R study.dem.clump_impact
#include "cases/framework/study.hpp"
#include "cases/kernel/dem/clump_layouts.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "oracles/contact/restitution_closed_form.hpp"
#include "oracles/granular/dumbbell_impact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace demefg::cases {

namespace {

using Frictionless = dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous>;
using Frictional =
    dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous, dem::tangential::LinearHistory>;
constexpr double u = 0x1p-53; // unit round-off
constexpr double pi = std::numbers::pi;
// The tables the energy figure draws from.
constexpr const char* collision_table = "dem_clump_collision";
constexpr const char* ledger_table = "dem_clump_ledger";

dem::Material elastic(double k, double zeta) {
    dem::Material m;
    m.normal_stiffness = k;
    m.damping_ratio = zeta;
    return m;
}

// ---------------------------------------------------------------------------------------------
// 1. The dumbbell impact. Two discs r = 0.1 m, centres 2d = 0.12 m apart (overlap 40 %), tilted,
// spinning and moving, gravity off, touching the frictionless plane y = 0 at t = 0; the kernel's
// post-impact V and omega against the impulse oracle fed with the oracle's mass properties.
// Error model: the contact lasts T_c = pi sqrt(m_eff/k), m_eff = 1/(1/M + (r_c x n)^2/I); the
// body turns by omega T_c meanwhile and the lever arm r_c x n changes by O(omega T_c r), so the
// impulse's moment is off by O(T_c): error ~ k^{-1/2}, order 0.5 in 1/k. The time step is
// T_c/2000, so the leapfrog's own error, O((dt/T_c)^2) = O(1e-6) relative, is far below the
// finest O(omega T_c) = 4.1e-3. Checked: the least-squares slope of log error against log k over
// k = 1e5 ... 1e8 within 0.5 +- 0.1 (the O(T_c^2) term bends the coarse end), and the finest
// error below 2 omega T_c.
struct DumbbellRun {
    double error;       ///< max over v_n, v_t, r omega of |kernel - oracle|, over v_n
    double turn;        ///< omega T_c: the angle the body turns during the contact [rad]
    double restitution; ///< e fed to the oracle
    double wall_seconds;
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
    if (!(expected.other_disc_gap > 0.0))
        throw std::logic_error("dumbbell impact: the other disc touches the plane too");

    const auto t0 = std::chrono::steady_clock::now();
    dem::Scene<2> scene;
    dem::Material plane; // rigid
    plane.damping_ratio = zeta;
    scene.materials = {elastic(k, zeta), plane};
    scene.add_clump(members, density, Vec<2>(0.3, -1.0), 2.0, 0);
    scene.add_plane(Vec<2>::Zero(), Vec<2>(0.0, 1.0), Vec<2>::Zero(), 1);
    if (std::abs(scene.clumps.mass[0] - body.mass) > 1e-12 * body.mass)
        throw std::logic_error("dumbbell impact: kernel and oracle masses differ");
    const double T_c = pi * std::sqrt(m_eff / k);
    dem::SolverOptions options;
    options.dt = T_c / 2000.0;
    dem::Solver<2, Frictionless> solver(scene, Frictionless{}, options);
    bool touched = false;
    while (true) {
        solver.step();
        if (!solver.contacts().empty()) touched = true;
        if (touched && solver.contacts().empty()) break;
        if (solver.time() > 10.0 * T_c)
            throw std::runtime_error("dumbbell impact: the contact lasts beyond 10 T_c");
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
    return {error, body.angular_velocity * T_c, e, seconds_since(t0)};
}

void dumbbell_part(Study& s, std::ostringstream& notes) {
    Table t;
    t.name = "dem_clump_dumbbell";
    t.columns = {"series",    "zeta",        "e",         "k [N/m]",
                 "1/k [m/N]", "error [v_n]", "omega_T_c", "kernel_wall_s"};
    std::vector<double> orders; // undamped, damped: for the figure's legend
    for (const double zeta : {0.0, 0.1}) {
        const std::string series = zeta == 0.0 ? "undamped" : "damped";
        std::vector<double> compliance, errors;
        double finest_turn = 0.0, e = 1.0;
        for (double k = 1e5; k < 1.1e8; k *= 4.0) {
            const DumbbellRun run = drop_dumbbell(k, zeta);
            compliance.push_back(1.0 / k);
            errors.push_back(run.error);
            finest_turn = run.turn;
            e = run.restitution;
            t.add_row(
                {series, zeta, run.restitution, k, 1.0 / k, run.error, run.turn, run.wall_seconds});
        }
        const std::string label = "dumbbell zeta = " + fmt(zeta) + " (e = " + fmt(e, "%.4g") + ")";
        // The oracle is a closed form (an impulse and two divisions): its own error is
        // round-off, a few u of v_n.
        s.convergence({label + ": post-impact state against 1/k", compliance, errors, 0.5, 16.0 * u,
                       std::nullopt});
        const double order = observed_order(compliance, errors);
        orders.push_back(order);
        s.check(label + ": observed order in 1/k over k = 1e5 ... 1e8 within 0.5 +- 0.1",
                std::abs(order - 0.5) <= 0.1, "order " + fmt(order, "%.3f"));
        s.check(label + ": the finest error (k = 1e8) is below 2 omega T_c",
                errors.back() <= 2.0 * finest_turn,
                "error " + fmt(errors.back()) + " v_n, 2 omega T_c = " + fmt(2.0 * finest_turn));
        notes << label << ": observed order " << fmt(order, "%.3f") << " in 1/k, finest error "
              << fmt(errors.back()) << " v_n (omega T_c = " << fmt(finest_turn) << "). ";
    }
    s.tables.push_back(t);
    Figure f;
    f.name = "dem_clump_dumbbell";
    f.title = "Dumbbell on a frictionless plane: kernel against the impulse oracle";
    f.xlabel = "k [N/m]";
    f.ylabel = "max error of v_n, v_t, r omega [v_n]";
    f.log_x = f.log_y = true;
    f.curves.push_back({t.name, "k [N/m]", "error [v_n]",
                        "undamped, e = 1: order " + fmt(orders[0], "%.3f"), "linespoints", "series",
                        "undamped"});
    f.curves.push_back({t.name, "k [N/m]", "error [v_n]",
                        "damped, zeta = 0.1: order " + fmt(orders[1], "%.3f"), "linespoints",
                        "series", "damped"});
    f.curves.push_back({t.name, "k [N/m]", "omega_T_c", "omega T_c (the error model)", "lines",
                        "series", "undamped"});
    s.figures.push_back(f);
}

// ---------------------------------------------------------------------------------------------
// 2. Two clumps colliding, frictionless and undamped, gravity off. Every contact force acts on
// the two members along their line of centres, equal and opposite, so the total force and the
// total torque about the origin vanish; the leapfrog then keeps P = sum M V^{n+1/2} and
// L = sum (I omega^{n+1/2} + M X^n x V^{n+1/2}) exactly (the drift leaves X x V unchanged, the
// kick adds dt times the total torque). Round-off: each step adds a few u of the largest
// contact impulse F_max dt to each: bounded by 32 N u F_max dt (P) and that times the extent
// (L). The energy error of the leapfrog is O(dt^2): checked as an observed order 2 +- 0.3 from
// dt = T_c/50 to T_c/400.
struct Collision {
    double momentum_error, angular_error, momentum_bound, angular_bound;
    double energy_error; ///< largest |E - E_0| / E_0 over the run
    std::size_t most_contacts;
    long steps;
    double wall_seconds;
};

Collision collide(double dt_fraction) {
    const auto t0 = std::chrono::steady_clock::now();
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
    Collision out{0, 0, 0, 0, 0, 0, 0, 0};
    double energy0 = 0.0, f_max = 0.0;
    bool touched = false;
    long n = 0, after = 0; // steps; steps since the last contact ended
    for (; after < 100; ++n) {
        if (solver.time() > 1.0) throw std::runtime_error("two clumps: still in contact after 1 s");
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
    if (!touched) throw std::runtime_error("two clumps: they never touched");
    const double extent = 1.0; // |X| + the clumps' size [m], generous
    out.momentum_bound = 32.0 * double(n) * u * f_max * options.dt + 8 * u * P0.norm();
    out.angular_bound = out.momentum_bound * extent + 8 * u * std::abs(L0);
    out.energy_error /= energy0;
    out.steps = n;
    out.wall_seconds = seconds_since(t0);
    return out;
}

/// Returns the energy error's observed order in dt.
double collision_part(Study& s, std::ostringstream& notes) {
    Table t;
    t.name = collision_table;
    t.columns = {"T_c/dt",
                 "steps",
                 "most_contacts",
                 "momentum_error [N s]",
                 "momentum_bound [N s]",
                 "angular_error [N m s]",
                 "angular_bound [N m s]",
                 "energy_rel_error",
                 "kernel_wall_s"};
    std::vector<double> dts, errors;
    long fewest_contacts = 1 << 30, finest_steps = 0;
    double worst_p = 0.0, worst_l = 0.0; // largest error / bound
    for (const double resolution : {50.0, 100.0, 200.0, 400.0}) {
        const Collision c = collide(1.0 / resolution);
        t.add_row({resolution, (long long)c.steps, (long long)c.most_contacts, c.momentum_error,
                   c.momentum_bound, c.angular_error, c.angular_bound, c.energy_error,
                   c.wall_seconds});
        fewest_contacts = std::min(fewest_contacts, long(c.most_contacts));
        worst_p = std::max(worst_p, c.momentum_error / c.momentum_bound);
        worst_l = std::max(worst_l, c.angular_error / c.angular_bound);
        dts.push_back(1.0 / resolution);
        errors.push_back(c.energy_error);
        finest_steps = c.steps;
    }
    s.tables.push_back(t);
    s.check("two clumps: every run has two or more contacts at once", fewest_contacts >= 2,
            "fewest of the runs' largest contact counts " + std::to_string(fewest_contacts));
    s.check("two clumps: the total momentum is kept within its round-off bound 32 N u F_max dt "
            "+ 8 u |P| at every step of every run",
            worst_p <= 1.0, "largest error / bound " + fmt(worst_p));
    s.check("two clumps: the total angular momentum is kept within its round-off bound at "
            "every step of every run",
            worst_l <= 1.0, "largest error / bound " + fmt(worst_l));
    const double order = observed_order(dts, errors);
    s.check("two clumps: the energy error has observed order 2 +- 0.3 in dt over T_c/50 ... "
            "T_c/400",
            std::abs(order - 2.0) <= 0.3, "order " + fmt(order, "%.3f"));
    // The energy is conserved exactly by the dynamics; what the ledger resolves is its round-off,
    // a few u per step over the finest run's steps.
    s.convergence({"two clumps: energy error against dt", dts, errors, 2.0,
                   16.0 * double(finest_steps) * u, std::nullopt});
    notes << "Two clumps (" << fewest_contacts << " or more contacts at once in every run): "
          << "momentum and angular momentum errors at most " << fmt(worst_p) << " and "
          << fmt(worst_l) << " of their round-off bounds; energy error observed order "
          << fmt(order, "%.3f") << " in dt, finest " << fmt(errors.back()) << " of E. ";
    return order;
}

// ---------------------------------------------------------------------------------------------
// 3. The ledger with friction and dashpots: a spinning L-shaped clump thrown onto a plane under
// gravity (linear spring, viscous dashpot zeta = 0.3, shear spring k_t = k_n with Coulomb
// mu = 0.4), bouncing, sliding and rocking on several contacts at once. The ledger's total
// (kinetic + rotational + potential + strain + dissipated - boundary work) stays constant up to
// the leapfrog's O(dt^2) error: the largest drift over the run, at dt = T_c/50 ... T_c/400, has
// an observed order 2 +- 0.4 (contacts opening and closing between steps leave irregular
// O(dt^2) remainders, so the band is wider than the smooth collision's), and the finest drift
// is below 1e-3 of the energy dissipated.
struct LedgerRun {
    double drift, dissipated;
    std::size_t most_contacts;
    long steps;
    double energy_scale; ///< the ledger's terms at the start: kinetic + rotational + |potential|
    double wall_seconds;
};

LedgerRun throw_clump(double dt_fraction) {
    const auto t0 = std::chrono::steady_clock::now();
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
    LedgerRun out{0, 0, 0, 0, 0, 0};
    double energy0 = 0.0;
    for (long n = 0; solver.time() < 0.4; ++n, ++out.steps) {
        solver.step();
        const auto& e = solver.energy();
        if (n == 0) {
            energy0 = e.total();
            out.energy_scale = e.kinetic + e.rotational + std::abs(e.potential);
        }
        out.drift = std::max(out.drift, std::abs(e.total() - energy0));
        out.dissipated = e.dashpot + e.slip;
        out.most_contacts = std::max(out.most_contacts, solver.contacts().size());
    }
    out.wall_seconds = seconds_since(t0);
    return out;
}

/// Returns the ledger drift's observed order in dt.
double ledger_part(Study& s, std::ostringstream& notes) {
    Table t;
    t.name = ledger_table;
    t.columns = {"T_c/dt",         "most_contacts",    "ledger_drift [J]",
                 "dissipated [J]", "drift/dissipated", "kernel_wall_s"};
    std::vector<double> dts, drifts;
    LedgerRun finest{};
    for (const double resolution : {50.0, 100.0, 200.0, 400.0}) {
        finest = throw_clump(1.0 / resolution);
        t.add_row({resolution, (long long)finest.most_contacts, finest.drift, finest.dissipated,
                   finest.drift / finest.dissipated, finest.wall_seconds});
        dts.push_back(1.0 / resolution);
        drifts.push_back(finest.drift);
    }
    s.tables.push_back(t);
    const double order = observed_order(dts, drifts);
    // The ledger balances exactly in the dynamics' limit dt -> 0; what it resolves is its
    // round-off, a few u of its largest term per step over the finest run's steps.
    s.convergence({"thrown clump: ledger drift against dt", dts, drifts, 2.0,
                   16.0 * double(finest.steps) * u * finest.energy_scale, std::nullopt});
    s.check("thrown clump with friction and dashpots: the ledger drift has observed order "
            "2 +- 0.4 in dt over T_c/50 ... T_c/400",
            std::abs(order - 2.0) <= 0.4, "order " + fmt(order, "%.3f"));
    s.check("thrown clump: the finest run has two or more contacts at once",
            finest.most_contacts >= 2u, std::to_string(finest.most_contacts) + " at most");
    s.check("thrown clump: the finest ledger drift is below 1e-3 of the energy dissipated",
            finest.drift <= 1e-3 * finest.dissipated,
            fmt(finest.drift) + " J of " + fmt(finest.dissipated) + " J");
    notes << "Thrown clump with friction and dashpots: ledger drift observed order "
          << fmt(order, "%.3f") << " in dt, finest " << fmt(finest.drift / finest.dissipated)
          << " of the " << fmt(finest.dissipated) << " J dissipated. ";
    return order;
}

// ---------------------------------------------------------------------------------------------
// 4. A clump at rest on a plane. An asymmetric L of three members (two on the plane, the third
// on top of one of them) starts at its touching height, at rest, under gravity, with a damped
// frictionless contact (zeta = 0.7). Its vertical and rocking modes decay at least as
// exp(-zeta omega_min t), omega_min the slowest of them ~ sqrt(k/M); after 60 / (zeta
// omega_min) the residual is ~e^-60 of the initial sag, below round-off: the velocities at the
// round-off floor (below), the contact forces carry M g to 1e-9 and their moments about the
// centre of mass balance to 1e-9 M g r. The two contact forces split M g by the lever rule
// about the oracle's centroid, F_1 = M g (x_2 - X)/(x_2 - x_1), to 1e-4: the settled tilt,
// (delta_1 - delta_2)/(x_2 - x_1) ~ M g / (k r) = 1e-5, moves the contact points by ~1e-5 r
// (frictionless: no horizontal force, so X_x and x_i keep their initial abscissae but for that
// tilt).
void rest_part(Study& s, std::ostringstream& notes) {
    const auto t0 = std::chrono::steady_clock::now();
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
    // the round-off of the position (u |X|) moves nothing and so changes no force. The floor is
    // then ~ u |X| / dt; checked 16 u (|X| + r) / dt = 1.7e-11 m/s, against ~7e-5 m/s at the
    // first contact.
    const double floor = 16.0 * u * (c.position[0].norm() + r) / options.dt;
    const std::size_t contacts = solver.contacts().size();
    double lift = 0.0, moment = 0.0;
    std::vector<double> forces(2, 0.0);
    for (const auto& contact : solver.contacts()) {
        const Vec<2> x = contact.point(scene.particles.position[std::size_t(contact.particle)],
                                       scene.particles.radius[std::size_t(contact.particle)]);
        const Vec<2> f = contact.force.total * contact.normal;
        lift += f.y();
        const Vec<2> arm = x - c.position[0];
        moment += arm.x() * f.y() - arm.y() * f.x();
        const int member = contact.particle - c.first[0];
        if (member >= 0 && member < 2) forces[std::size_t(member)] = contact.force.total;
    }
    const double X = mp.centroid.x(), x1 = 0.0, x2 = 0.08;
    const double F1 = M * g * (x2 - X) / (x2 - x1), F2 = M * g * (X - x1) / (x2 - x1);
    const double lift_error = std::abs(lift - M * g) / (M * g);
    const double moment_error = std::abs(moment) / (M * g * r);
    const double split_error =
        std::max(std::abs(forces[0] - F1) / F1, std::abs(forces[1] - F2) / F2);
    const double speed = c.velocity[0].norm(), spin = r * std::abs(c.angular_velocity[0]);
    Table t;
    t.name = "dem_clump_rest";
    t.columns = {"contacts",       "|V| [m/s]",      "r|omega| [m/s]",  "floor [m/s]",
                 "lift_rel_error", "moment [M g r]", "F_1 [N]",         "F_1_lever [N]",
                 "F_2 [N]",        "F_2_lever [N]",  "split_rel_error", "kernel_wall_s"};
    t.add_row({(long long)contacts, speed, spin, floor, lift_error, moment_error, forces[0], F1,
               forces[1], F2, split_error, seconds_since(t0)});
    s.tables.push_back(t);
    s.check("resting clump: |V| and r |omega| at the round-off floor 16 u (|X| + r)/dt",
            speed <= floor && spin <= floor,
            "|V| " + fmt(speed) + ", r|omega| " + fmt(spin) + ", floor " + fmt(floor) + " m/s");
    s.check("resting clump: it rests on exactly its two lower members", contacts == 2u,
            std::to_string(contacts) + " contacts");
    s.check("resting clump: the contact forces carry M g to 1e-9", lift_error <= 1e-9,
            "relative error " + fmt(lift_error));
    s.check("resting clump: their moments about the centre of mass cancel to 1e-9 M g r",
            moment_error <= 1e-9, fmt(moment_error) + " M g r");
    s.check("resting clump: the forces split M g by the lever rule about the oracle's "
            "centroid to 1e-4",
            split_error <= 1e-4, "relative error " + fmt(split_error));
    notes << "Resting clump: weight carried to " << fmt(lift_error) << ", torque to "
          << fmt(moment_error) << " M g r, lever-rule split to " << fmt(split_error) << ". ";
}

} // namespace

Study dem_clump_impact(const StudyOptions&) {
    Study s;
    s.title = "Clump contacts: a dumbbell's impact, two clumps colliding, the ledger, a clump at "
              "rest";
    s.question = "Do clumps of overlapping discs take the hard-contact impulse of a rigid body "
                 "as the contact stiffens, keep momentum, angular momentum and energy when they "
                 "collide on several contacts, balance the energy ledger with friction and "
                 "dashpots, and carry their weight by the lever rule when at rest?";
    s.oracle = "oracles/granular/dumbbell_impact.hpp: the hard-contact impulse of a rigid "
               "dumbbell on a frictionless plane with Newton restitution, J = (1+e) v_n / (1/m + "
               "(r_c x n)^2 / I), e from Kawaguchi's relation at the contact's effective mass; "
               "the mass properties from oracles/exact_geometry/clump_area.hpp; conservation "
               "laws (momentum, angular momentum, energy) and statics (weight, torque, lever "
               "rule about the oracle's centroid).";
    s.acceptance = "Dumbbell: observed order 0.5 +- 0.1 in 1/k over k = 1e5 ... 1e8 (contact "
                   "time ~ k^-1/2, the lever arm turns by omega T_c), finest error below 2 "
                   "omega T_c. Collision: P and L within their round-off bounds, energy order "
                   "2 +- 0.3 in dt. Ledger with friction: order 2 +- 0.4, finest drift below "
                   "1e-3 of the dissipation. Rest: velocities at the round-off floor, weight "
                   "and torque to 1e-9, lever split to 1e-4.";
    std::ostringstream notes;
    dumbbell_part(s, notes);
    const double collision_order = collision_part(s, notes);
    const double ledger_order = ledger_part(s, notes);
    rest_part(s, notes);
    Figure f;
    f.name = "dem_clump_energy";
    f.title = "Clumps: energy error of the leapfrog against the time step";
    f.xlabel = "T_c / dt";
    f.ylabel = "relative energy error";
    f.log_x = f.log_y = true;
    f.curves.push_back(
        {collision_table, "T_c/dt", "energy_rel_error",
         "two clumps colliding: max |E - E_0| / E_0, order " + fmt(collision_order, "%.3f"),
         "linespoints", "", ""});
    f.curves.push_back({ledger_table, "T_c/dt", "drift/dissipated",
                        "thrown clump with friction: max ledger drift / dissipated, order " +
                            fmt(ledger_order, "%.3f"),
                        "linespoints", "", ""});
    s.figures.push_back(f);
    s.discussion = notes.str() +
                   "The dumbbell's error is that of a finite contact time: the body turns during "
                   "the contact and the impulse's lever arm with it, so the error follows omega "
                   "T_c ~ k^-1/2 (the omega T_c curve of the figure). The dashpot takes the "
                   "clump's mass, so the damped case's e is Kawaguchi's at zeta sqrt(M/m_eff).";
    return s;
}

} // namespace demefg::cases
