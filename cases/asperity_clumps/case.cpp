// ============================================================================================
// Case `asperity-clumps` — thesis §5.4.8, Fig. 5-20 to 5-23 (asperities with sub-asperities)
// --------------------------------------------------------------------------------------------
// Experiment: the `asperity` travel (thesis §5.3) with clumps. A moving body of core radius
//   r = 0.3 m (label 1) starts with a horizontal velocity v0 = 0.5 m/s on a row of fixed base
//   bodies of core radius r_b = 0.05 m (label 2), edge to edge (or gaps gap_ratio r_b between
//   core edges); density 2000 kg/m^3, Hertz G = 100 GPa, nu = 0.3, viscous dashpot
//   beta_n = 0.5, frictionless, gravity: the validation case's properties, as the thesis keeps
//   them. Each body is a clump of type A, B or C (thesis Fig. 5-20):
//
//         A                 B                      C
//       .---.            o-.---.-o              ooo.---.ooo
//      (     )          (         )            o(         )o       sub-discs centred on the
//       '---'            o-'---'-o              ooo'---'ooo        core's perimeter circle
//
//   Assumption (Fig. 5-20 is not in the thesis text, only "each disc sharing a section of the
//   circular perimeter"): A is one disc of radius R; B is a core disc of radius R with
//   sub_count_b = 8 discs of radius sub_ratio_b R = 0.2 R centred on the core's perimeter,
//   evenly spaced from the top (angles 90 + 360 k/n degrees), so each shares an arc of the
//   core's perimeter; C is the same with sub_count_c = 16 discs of sub_ratio_c R = 0.2 R,
//   twice as dense ("in the order of increasing number of asperities"). The counts and the
//   ratios are parameters. A clump's mass and moment of inertia are density x the union's
//   area and polar moment (overlaps counted once; dem/clump_mass.hpp), as in PFC.
//   Models A1A2, A1B2, B1B2, C1B2 (moving_clump, base_clump); rotation=fixed holds the moving
//   clump's rotation ("rolling was restricted for all cases", Fig. 5-21, 5-22), rotation=free
//   lets it turn (Fig. 5-23); start=peak puts the body on top of base body 1, touching (the
//   `asperity` start), start=trough at rest height in valley 1, touching both base bodies
//   with no overlap ("placed in the trough of interest to stand still"; the static overlap
//   under the weight, (M g / 2 / k_H)^(2/3) ~ 2e-5 m, is left to the first steps).
// DEM (kernel): the moving body is a kernel clump (Scene::add_clump; hold_clump_rotation for
//   rotation=fixed), also for type A (a one-member clump). A base body of type B or C is fixed:
//   it is built as its member discs added as fixed particles -- fixed bodies are never
//   integrated and pairs of fixed bodies never tested, so a fixed clump needs no kernel
//   support; a type A base body is one fixed disc, as in `asperity`. Each member pair gets its
//   own k_H from R~ of the two member radii (PFC form, thesis eq. 5.1); the substrate y = 0 is
//   a rigid segment. The ledger: E_t = E_k + E_r + E_s + U + E_beta (thesis eq. 5.39-5.41 with
//   the rotational term of the free clump).
// Oracle: for A1A2 (a disc on discs) the event-driven hard disc of `asperity`
//   (oracles/asperity/event_driven.hpp, CVODE with root functions), from the same start, e =
//   Antypov-Elliott(sqrt(6) beta_n). Other models have no oracle: `demefg oracle` refuses them
//   naming moving_clump and base_clump. The study checks the ledger of every model and the
//   thesis's qualitative claims.
// Compared: rest_valley, travel_distance (from the start), time_to_rest, energy_dissipated,
//   energy_balance_error; series: horizontal velocity, cumulative dashpot dissipation and
//   angular velocity against distance. Error model: as `asperity` (overlap and contact time
//   ~ G^(-2/5), the lagged dashpot first order in dt; the ledger's balance error too).
// Time step: dt_fraction (0.05, the `asperity` default) of the critical step at the hardest
//   impact over every pair of member radii, with the normal effective mass of the moving clump
//   M I/(I + M b^2) (b the largest member offset: the longest lever arm a normal force through
//   a member's centre can have) when it is free to turn, M when it is held.
// Labels: verification (asperity.clumps), stress (parameter and run fuzz).
// Sample runs:
//   demefg run asperity-clumps
//   demefg run asperity-clumps --set moving_clump=C --set base_clump=B --set start=trough
//   demefg run asperity-clumps --set moving_clump=B --set base_clump=B --set start=trough
//       --set rotation=free --out out/b1b2-free      (one line)
//   demefg oracle asperity-clumps --set start=trough
// ============================================================================================
#include "cases/asperity_clumps/case.hpp"

#include "cases/framework/progress.hpp"

#include "oracles/asperity/event_driven.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace demefg::cases {

namespace {

constexpr double pi = std::numbers::pi;

ClumpType clump_type(const std::string& name) {
    return name == "A" ? ClumpType::A : name == "B" ? ClumpType::B : ClumpType::C;
}

int sub_count(ClumpType type, const ClumpShapes& s) {
    return type == ClumpType::A ? 0 : type == ClumpType::B ? s.count_b : s.count_c;
}

double sub_ratio(ClumpType type, const ClumpShapes& s) {
    return type == ClumpType::B ? s.ratio_b : s.ratio_c;
}

} // namespace

const char* clump_name(ClumpType type) {
    return type == ClumpType::A ? "A" : type == ClumpType::B ? "B" : "C";
}

std::vector<dem::ClumpMember> clump_members(ClumpType type, double core, const ClumpShapes& shapes,
                                            const Vec<2>& at) {
    std::vector<dem::ClumpMember> m{{at, core}};
    const int n = sub_count(type, shapes);
    const double rho = sub_ratio(type, shapes) * core;
    for (int k = 0; k < n; ++k) {
        const double angle = 0.5 * pi + 2.0 * pi * k / n;
        m.push_back({at + core * Vec<2>(std::cos(angle), std::sin(angle)), rho});
    }
    return m;
}

double clump_boundary_radius(ClumpType type, double core, const ClumpShapes& shapes, double phi) {
    double r = core;
    for (const auto& m : clump_members(type, core, shapes, Vec<2>::Zero())) {
        // The ray x = t (cos phi, sin phi) leaves the member at t = d cos(a) + sqrt(rho^2 -
        // d^2 sin^2(a)), a the angle between the ray and the member's centre direction.
        const Vec<2> u(std::cos(phi), std::sin(phi));
        const double along = m.centre.dot(u);
        const double across2 = m.centre.squaredNorm() - along * along;
        if (across2 <= m.radius * m.radius)
            r = std::max(r, along + std::sqrt(m.radius * m.radius - across2));
    }
    return r;
}

Parameters asperity_clumps_parameters() {
    return Parameters(
        "asperity-clumps",
        {
            choice("moving_clump", {"A", "B", "C"}, "A",
                   "the moving body (label 1): A one disc, B, C with sub-asperities"),
            choice("base_clump", {"A", "B", "C"}, "A", "the base bodies (label 2)"),
            choice("rotation", {"fixed", "free"}, "fixed",
                   "the moving clump's rotation: held fixed (Fig. 5-21, 5-22) or free (5-23)"),
            choice("start", {"peak", "trough"}, "peak",
                   "on top of base body 1, or at rest height in valley 1 (between 1 and 2)"),
            number("sub_count_b", "-", 8.0, Range{1.0, 64.0, true, true},
                   "clump B: sub-asperity discs on the core's perimeter (an integer)"),
            number("sub_ratio_b", "-", 0.2, Range{0.01, 0.5, true, true},
                   "clump B: sub-disc radius / core radius"),
            number("sub_count_c", "-", 16.0, Range{1.0, 64.0, true, true},
                   "clump C: sub-asperity discs on the core's perimeter (an integer)"),
            number("sub_ratio_c", "-", 0.2, Range{0.01, 0.5, true, true},
                   "clump C: sub-disc radius / core radius"),
            number("radius", "m", 0.3, positive(), "moving body core radius r"),
            number("base_radius", "m", 0.05, positive(), "base body core radius r_b"),
            number("base_count", "-", 40.0, Range{3.0, 1e4, true, true},
                   "number of base bodies (an integer)"),
            number("gap_ratio", "-", 0.0, closed(0.0, 100.0),
                   "gap between base core edges as a multiple of base_radius"),
            number("density", "kg/m^3", 2000.0, positive(), "density of all bodies"),
            number("shear_modulus", "Pa", 1e11, positive(), "Hertz shear modulus G"),
            number("poisson_ratio", "-", 0.3, Range{-1.0, 0.5, false, true},
                   "Hertz Poisson's ratio nu"),
            number("damping_ratio", "-", 0.5, non_negative(),
                   "critical damping ratio beta_n of the viscous normal dashpot"),
            number("initial_velocity", "m/s", 0.5, positive(), "horizontal start velocity v0"),
            number("gravity", "m/s^2", 9.81, positive(), "gravitational acceleration g"),
            number("dt_fraction", "-", 0.05, Range{1e-4, 0.9, true, true},
                   "DEM step as a fraction of the critical step at the hardest impact")
                .unless("dt"),
            number("dt", "s", std::nullopt, positive(), "DEM time step (default: dt_fraction)"),
            number("max_travel_time", "s", 60.0, positive(),
                   "horizon: a body still moving then is answered as moving"),
            number("max_particle_steps", "-", 1e10, Range{1.0, 1e18, true, true},
                   "cap on the DEM's work: steps to max_travel_time times member discs"),
        });
}

namespace {

int integer_parameter(const Parameters& p, const std::string& name, double lower, double upper) {
    const double x = p.number(name);
    if (x != std::floor(x))
        p.reject(name,
                 "the integers in [" + format_number(lower) + ", " + format_number(upper) + "]",
                 "a count");
    return int(x);
}

/// Height of the moving clump's centre (members `moving`, offsets from it) above y = 0 when it
/// touches the highest of the `base` members under it at horizontal position x, no overlap.
double touching_height(const std::vector<dem::ClumpMember>& moving,
                       const std::vector<dem::ClumpMember>& base, double x) {
    double y = 0.0;
    for (const auto& a : moving)
        for (const auto& b : base) {
            const double reach = a.radius + b.radius;
            const double dx = x + a.centre.x() - b.centre.x();
            if (std::abs(dx) >= reach) continue;
            y = std::max(y, b.centre.y() + std::sqrt(reach * reach - dx * dx) - a.centre.y());
        }
    return y;
}

std::vector<dem::ClumpMember> base_members(const ClumpTravelSetup& s, int count) {
    std::vector<dem::ClumpMember> all;
    for (int j = 0; j < count; ++j) {
        const auto m = clump_members(s.base, s.base_radius, s.shapes,
                                     Vec<2>(s.base_radius + s.spacing * j, 0.0));
        all.insert(all.end(), m.begin(), m.end());
    }
    return all;
}

} // namespace

ClumpTravelSetup asperity_clumps_setup(const Parameters& p) {
    ClumpTravelSetup s;
    s.moving = clump_type(p.choice("moving_clump"));
    s.base = clump_type(p.choice("base_clump"));
    s.rotation_fixed = p.choice("rotation") == "fixed";
    s.trough_start = p.choice("start") == "trough";
    s.shapes.count_b = integer_parameter(p, "sub_count_b", 1, 64);
    s.shapes.count_c = integer_parameter(p, "sub_count_c", 1, 64);
    s.shapes.ratio_b = p.number("sub_ratio_b");
    s.shapes.ratio_c = p.number("sub_ratio_c");
    s.radius = p.number("radius");
    s.base_radius = p.number("base_radius");
    s.base_count = integer_parameter(p, "base_count", 3, 1e4);
    s.gap_ratio = p.number("gap_ratio");
    s.density = p.number("density");
    s.gravity = p.number("gravity");
    s.initial_velocity = p.number("initial_velocity");
    s.shear_modulus = p.number("shear_modulus");
    s.poisson_ratio = p.number("poisson_ratio");
    s.damping_ratio = p.number("damping_ratio");
    s.max_travel_time = p.number("max_travel_time");
    // `full` tension Hertz contacts end at zero overlap only for alpha = sqrt(6) beta <
    // sqrt(5) (Antypov & Elliott 2011), as in `asperity`.
    const double beta_limit = std::sqrt(5.0 / 6.0);
    if (!(s.damping_ratio < beta_limit))
        p.reject("damping_ratio", "[0, " + format_number(beta_limit) + ")",
                 "above it a Hertz contact with tension=full never separates");
    // The radii must stay on a physical scale: every derived quantity below is a power of them.
    require_on_scale(p, "the moving core radius", s.radius, "m", {"radius"});
    require_on_scale(p, "the base core radius", s.base_radius, "m", {"base_radius"});
    s.spacing = (2.0 + s.gap_ratio) * s.base_radius;

    const auto moving = clump_members(s.moving, s.radius, s.shapes, Vec<2>::Zero());
    std::vector<dem::ClumpMember> base;
    try {
        dem::validate_clump_members(moving);
        dem::validate_clump_members(clump_members(s.base, s.base_radius, s.shapes, Vec<2>::Zero()));
        // Every base body the moving one can reach from its start (its reach plus a base
        // body's, over the spacing, and one more on each side).
        const double reach = s.radius * 1.5 + s.base_radius * 1.5; // sub-discs <= 0.5 core
        base = base_members(s, std::min(s.base_count, 3 + int(std::ceil(2.0 * reach / s.spacing))));
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("parameters radius, base_radius, sub_ratio_b, sub_ratio_c: ") +
                         e.what());
    }
    const dem::UnionMoments u = dem::union_moments(moving);
    s.mass = s.density * u.area;
    const double inertia = s.density * u.polar_moment;
    require_on_scale(p, "the moving clump's mass", s.mass, "kg/m", {"radius", "density"});
    // The energy every balance is relative to.
    require_positive(p, "the initial kinetic energy M v0^2 / 2",
                     0.5 * s.mass * s.initial_velocity * s.initial_velocity, "J/m",
                     {"density", "radius", "initial_velocity"});
    // The start: touching, no overlap (offsets about the core's centre).
    s.start_x = s.base_radius + (s.trough_start ? 0.5 * s.spacing : 0.0);
    s.start_y = touching_height(moving, base, s.start_x);
    // A body that reaches the substrate between two base bodies can be trapped in a pocket
    // there: that outcome is the `asperity` case's (its gap study), not this one's.
    const double lowest = touching_height(moving, base, s.base_radius + 0.5 * s.spacing);
    const double moving_reach =
        s.radius * (1.0 + (s.moving == ClumpType::A ? 0.0 : sub_ratio(s.moving, s.shapes)));
    if (!(lowest > moving_reach)) {
        // The largest gap_ratio that keeps the body off the substrate, by bisection (the valley
        // height falls as the gap widens).
        double ok = 0.0, bad = s.gap_ratio;
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (ok + bad);
            ClumpTravelSetup t = s;
            t.gap_ratio = mid;
            t.spacing = (2.0 + mid) * s.base_radius;
            const double y =
                touching_height(moving, base_members(t, 3), s.base_radius + 0.5 * t.spacing);
            (y > moving_reach ? ok : bad) = mid;
        }
        p.reject("gap_ratio", "[0, " + format_number(ok) + "]",
                 "wider, the moving body reaches the substrate in a valley: the `asperity` "
                 "case's pockets");
    }

    // The hardest impact: v0 plus the fall from the start height to the substrate, at the
    // stiffest member pair (the largest R~), with the clump's smallest normal effective mass.
    s.max_impact_speed =
        std::sqrt(s.initial_velocity * s.initial_velocity + 2.0 * s.gravity * s.start_y);
    double lever = 0.0;
    for (const auto& m : moving)
        lever = std::max(lever, (m.centre - u.centroid).norm());
    const double m_eff =
        s.rotation_fixed ? s.mass : s.mass * inertia / (inertia + s.mass * lever * lever);
    double r_moving = 0.0, r_base = 0.0, r_small = s.radius;
    for (const auto& m : moving) {
        r_moving = std::max(r_moving, m.radius);
        r_small = std::min(r_small, m.radius);
    }
    for (const auto& m : base) {
        r_base = std::max(r_base, m.radius);
        r_small = std::min(r_small, m.radius);
    }
    const double k_h = dem::hertz_stiffness_pfc(s.shear_modulus, s.poisson_ratio,
                                                dem::hertz_radius_pfc(r_moving, r_base));
    require_on_scale(p, "the Hertz stiffness", k_h, "N/m^1.5",
                     {"shear_modulus", "poisson_ratio", "radius", "base_radius"});
    const double peak =
        std::pow(5.0 * m_eff * s.max_impact_speed * s.max_impact_speed / (4.0 * k_h), 0.4);
    if (!(peak < 0.5 * r_small))
        throw UsageError("parameters shear_modulus = " + p.text("shear_modulus") + ", density = " +
                         p.text("density") + ", initial_velocity = " + p.text("initial_velocity") +
                         " give a peak Hertz overlap of " + format_number(peak) +
                         " m at the hardest impact, not below half the "
                         "smallest member radius " +
                         format_number(r_small) + " m (raise shear_modulus)");
    const double k_tangent = 1.5 * k_h * std::sqrt(peak);
    s.stable_dt = dem::critical_time_step(
        k_tangent, 2.0 * s.damping_ratio * std::sqrt(m_eff * k_tangent), m_eff);
    if (auto dt = p.optional_number("dt")) {
        s.dt = *dt;
        if (!(s.dt < s.stable_dt))
            p.reject("dt", "(0, " + format_number(s.stable_dt) + ") s",
                     "above the central-difference limit at the hardest impact");
    } else {
        s.dt = p.number("dt_fraction") * s.stable_dt;
    }
    require_positive(p, "the time step", s.dt, "s", {"dt", "dt_fraction", "shear_modulus"});
    if (!(s.max_travel_time >= 10.0 * s.dt))
        p.reject("max_travel_time", "[" + format_number(10.0 * s.dt) + ", inf) s",
                 "the horizon must span ten time steps at least (dt = " + format_number(s.dt) +
                     " s)");
    const double members = double(moving.size()) + double(s.base_count) * double(base.size()) / 2.0;
    const double particle_steps = s.max_travel_time / s.dt * members;
    if (!(particle_steps <= p.number("max_particle_steps")))
        throw UsageError(
            "parameters dt = " + fmt(s.dt) + " s, base_count = " + p.text("base_count") +
            " and max_travel_time = " + p.text("max_travel_time") + " s make up to " +
            fmt(particle_steps) +
            " particle-steps, above max_particle_steps = " + p.text("max_particle_steps") +
            ": raise max_particle_steps, or lower max_travel_time, to run it");
    s.restitution = oracle::antypov_elliott_restitution(std::sqrt(6.0) * s.damping_ratio);
    return s;
}

oracle::AsperityInput clump_oracle_input(const ClumpTravelSetup& s) {
    oracle::AsperityInput in;
    in.surface = oracle::even_asperity_surface(s.base_count, s.base_radius, s.gap_ratio);
    in.radius = s.radius;
    in.mass = s.mass;
    in.gravity = s.gravity;
    in.start_x = s.start_x;
    in.start_y = s.start_y;
    in.start_vx = s.initial_velocity;
    in.restitution = s.restitution;
    in.end_time = s.max_travel_time;
    return in;
}

// ---- The kernel run ----------------------------------------------------------------------
//
// Phases: build the scene (the moving clump first, its members particles 0..m-1; the base
// bodies' members fixed; the substrate), step, and at each step read the contact list for the
// collision count (contact episodes with base bodies), the samples and the rest test.
//
// Rest: the clump touches the base and its speed (and |omega| times its reach) has stayed
// below rest_speed for rest_hold, the `asperity` test without its two-adjacent-discs clause (a
// clump can rest against two sub-discs of one base body).

namespace {

constexpr double rest_speed = 1e-3; // [m/s], as `asperity`
constexpr double rest_hold = 0.2;   // [s], as `asperity`

using Model = dem::ContactModel<dem::normal::Hertz, dem::damping::Viscous>;

} // namespace

ClumpTravel run_clump_travel(const ClumpTravelSetup& s, double sample_interval, double end_time) {
    const auto clock_start = std::chrono::steady_clock::now();
    dem::Scene<2> scene;
    scene.gravity = Vec<2>(0.0, -s.gravity);
    dem::Material grain;
    grain.shear_modulus = s.shear_modulus;
    grain.poisson_ratio = s.poisson_ratio;
    grain.damping_ratio = s.damping_ratio;
    dem::Material substrate; // rigid
    substrate.damping_ratio = s.damping_ratio;
    scene.materials = {grain, substrate};
    const auto moving = clump_members(s.moving, s.radius, s.shapes, Vec<2>(s.start_x, s.start_y));
    scene.add_clump(moving, s.density, Vec<2>(s.initial_velocity, 0.0), 0.0, 0);
    if (s.rotation_fixed) scene.hold_clump_rotation(0);
    const int first_base = int(scene.particles.size());
    std::vector<int> body_of; // base body of each fixed particle, from first_base
    for (int j = 0; j < s.base_count; ++j)
        for (const auto& m : clump_members(s.base, s.base_radius, s.shapes,
                                           Vec<2>(s.base_radius + s.spacing * j, 0.0))) {
            scene.particles.add(m.centre, Vec<2>::Zero(), m.radius,
                                dem::particle_mass<2>(s.density, m.radius), true);
            body_of.push_back(j);
        }
    const double x0 = s.base_radius, x_last = x0 + s.spacing * (s.base_count - 1);
    scene
        .add_wall(
            dem::SegmentWall(Vec<2>(x0 - s.base_radius, 0.0), Vec<2>(x_last + s.base_radius, 0.0)))
        .material = 1;
    double reach = 0.0;
    for (const auto& m : moving)
        reach = std::max(reach, (m.centre - scene.clumps.position[0]).norm() + m.radius);

    dem::SolverOptions options;
    options.dt = s.dt;
    dem::Solver<2, Model> solver(scene, Model{}, options);
    const auto& X = scene.clumps.position[0];
    const auto& V = scene.clumps.velocity[0];
    const auto& W = scene.clumps.angular_velocity[0];
    const double y_start = X.y(), x_start = X.x();

    ClumpTravel m;
    const auto n_base = std::size_t(s.base_count);
    std::vector<char> touching(n_base, 0), now(n_base, 0);
    const long sample_every = std::max(1L, std::lround(sample_interval / s.dt));
    const double kinetic_0 = 0.5 * s.mass * s.initial_velocity * s.initial_velocity;
    const double horizon = end_time > 0.0 ? end_time : s.max_travel_time;
    Progress progress("asperity-clumps kernel run (at rest ends it)", horizon / s.dt);
    double total_0 = 0.0, worst = 0.0, slow_since = -1.0, mechanical = 0.0;
    for (;;) {
        const Vec<2> x_n = X, v_before = V;
        const double w_before = W;
        solver.step();
        const long n = solver.step_count() - 1;
        const double t = solver.force_time();
        progress.tick(double(n));
        const Vec<2> v_n = 0.5 * (v_before + V);
        const double w_n = 0.5 * (w_before + W);
        const auto& ledger = solver.energy();
        if (n == 0) total_0 = ledger.total();
        worst = std::max(worst, std::abs(ledger.total() - total_0));
        std::fill(now.begin(), now.end(), 0);
        bool any = false;
        for (const auto& c : solver.contacts()) {
            any = true;
            if (c.kind != dem::PartnerKind::particle || c.partner < first_base) continue;
            now[std::size_t(body_of[std::size_t(c.partner - first_base)])] = 1;
        }
        for (std::size_t j = 0; j < n_base; ++j) {
            if (now[j] && !touching[j]) ++m.collision_count;
            touching[j] = now[j];
        }
        const double potential = s.mass * s.gravity * (x_n.y() - y_start);
        mechanical = ledger.kinetic + ledger.rotational + ledger.strain + potential;
        m.max_abs_omega = std::max(m.max_abs_omega, std::abs(w_n));
        if (n % sample_every == 0)
            m.samples.push_back({t, x_n.x(), x_n.y(), v_n.x(), v_n.y(), w_n, ledger.kinetic,
                                 ledger.rotational, potential, ledger.strain, ledger.dashpot});
        // Past the top of the last or the first body. The peak start puts the centre of mass on
        // the first top up to the rounding of the union's centroid (1e-17 m): the first top
        // counts as passed half a base radius behind it, where a body going back is on its
        // way off the surface's end, not one that has just started.
        if (x_n.x() > x_last || x_n.x() < x0 - 0.5 * s.base_radius) {
            slow_since = t;
            m.outcome = TravelOutcome::leaves;
            break;
        }
        if (t >= horizon * (1.0 - 1e-12)) {
            slow_since = t;
            m.outcome = TravelOutcome::moving;
            break;
        }
        if (any && v_n.norm() + std::abs(w_n) * reach < rest_speed) {
            if (slow_since < 0.0) slow_since = t;
            if (t - slow_since >= rest_hold) break;
        } else {
            slow_since = -1.0;
        }
    }
    m.steps = solver.step_count();
    m.time_to_rest = slow_since;
    m.rest_x = X.x();
    m.rest_valley =
        m.outcome == TravelOutcome::rests ? int(std::floor((X.x() - x0) / s.spacing)) + 1 : 0;
    m.travel_distance = X.x() - x_start;
    m.energy_dissipated = kinetic_0 - mechanical; // E_m(0) = kinetic_0
    m.energy_balance_error = worst / kinetic_0;
    m.wall_seconds = seconds_since(clock_start);
    return m;
}

// ---- Outputs -------------------------------------------------------------------------------

namespace {

Table travel_series(const ClumpTravel& m) {
    Table t;
    t.name = "travel_vs_distance";
    t.columns = {"time [s]",
                 "distance [m]",
                 "horizontal_velocity [m/s]",
                 "vertical_velocity [m/s]",
                 "angular_velocity [rad/s]",
                 "kinetic [J/m]",
                 "rotational [J/m]",
                 "potential [J/m]",
                 "strain [J/m]",
                 "dissipated [J/m]",
                 "total [J/m]"};
    const double x0 = m.samples.empty() ? 0.0 : m.samples.front().x;
    for (const auto& s : m.samples)
        t.add_row({s.time, s.x - x0, s.vx, s.vy, s.omega, s.kinetic, s.rotational, s.potential,
                   s.strain, s.dissipated,
                   s.kinetic + s.rotational + s.potential + s.strain + s.dissipated});
    return t;
}

CaseResult travel_result(const std::string& engine, const ClumpTravel& m) {
    CaseResult r;
    r.engine = engine;
    r.outcome = outcome_text(m.outcome);
    const bool rests = m.outcome == TravelOutcome::rests;
    const auto only = [](bool applies, double value) {
        return applies ? std::optional<double>(value) : std::nullopt;
    };
    r.output("rest_valley", only(rests, double(m.rest_valley)));
    r.output("rest_x", only(rests, m.rest_x));
    r.output("travel_distance", only(rests, m.travel_distance));
    r.output("time_to_rest", only(rests, m.time_to_rest));
    r.output("moving_at_time", only(m.outcome == TravelOutcome::moving, m.time_to_rest));
    r.output("left_surface_time", only(m.outcome == TravelOutcome::leaves, m.time_to_rest));
    r.output("collision_count", only(m.collision_count >= 0, double(m.collision_count)));
    r.output("energy_dissipated", only(rests, m.energy_dissipated));
    if (m.outcome == TravelOutcome::leaves)
        r.notes.push_back("the body passes the top of the last (or first) base body: the surface "
                          "is too short for this travel (raise base_count)");
    r.series.push_back(travel_series(m));
    r.wall_seconds = m.wall_seconds;
    return r;
}

} // namespace

CaseInfo asperity_clumps_case_info() {
    CaseInfo info;
    info.parameters = asperity_clumps_parameters;
    info.run = [](const Parameters& p, const RunOptions&) {
        const ClumpTravelSetup s = asperity_clumps_setup(p);
        const ClumpTravel m = run_clump_travel(s);
        CaseResult r = travel_result("dem", m);
        r.output("max_angular_velocity", m.max_abs_omega);
        r.output("moving_mass", s.mass);
        add_dem_travel_outputs(r, m.energy_balance_error, s.dt, s.stable_dt, m.steps);
        r.notes.push_back("collision_count counts contact episodes with base bodies; "
                          "time_to_rest: speed below 1e-3 m/s, touching, for 0.2 s");
        return r;
    };
    info.oracle = [](const Parameters& p) {
        if (p.choice("moving_clump") != "A" || p.choice("base_clump") != "A")
            throw UsageError("moving_clump = " + p.choice("moving_clump") +
                             ", base_clump = " + p.choice("base_clump") +
                             ": the hard-disc oracle applies only with moving_clump=A and "
                             "base_clump=A (a disc on discs)");
        const ClumpTravelSetup s = asperity_clumps_setup(p);
        oracle::AsperityInput in = clump_oracle_input(s);
        in.sample_interval = 0.01;
        const auto t0 = std::chrono::steady_clock::now();
        ClumpTravel m;
        try {
            const oracle::AsperityResult o = oracle::solve_asperity_event_driven(in);
            m.outcome = o.rest_valley >= 0 ? TravelOutcome::rests : TravelOutcome::moving;
            m.rest_valley = o.rest_valley + 1;
            m.rest_x = o.rest_x;
            m.travel_distance = o.rest_x - s.start_x;
            m.time_to_rest = o.time_to_rest;
            m.collision_count = long(o.collisions.size());
            m.energy_dissipated = o.energy_dissipated;
            for (const auto& smp : o.samples)
                m.samples.push_back({smp.time, smp.x, smp.y, smp.vx, smp.vy, 0.0, smp.kinetic, 0.0,
                                     smp.potential, 0.0, smp.dissipated});
        } catch (const oracle::AsperityPastEnd& e) {
            m.outcome = TravelOutcome::leaves;
            m.time_to_rest = e.time;
            m.collision_count = -1;
        }
        m.wall_seconds = seconds_since(t0);
        CaseResult r = travel_result("oracle", m);
        r.output("restitution_coefficient_used", s.restitution);
        r.notes.push_back("hard disc, event-driven (CVODE rtol 1e-10), e from Antypov-Elliott; "
                          "chattering ended below 1e-5 m/s");
        return r;
    };
    return info;
}

} // namespace demefg::cases
