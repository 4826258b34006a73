// ============================================================================================
// Case `asperity` — thesis §5.2-5.4.3, Fig. 5-7 to 5-10 (a disc travelling on an asperity
// surface)
// --------------------------------------------------------------------------------------------
// Experiment: a disc of radius r = 0.3 m (density 2000 kg/m^3, mass per unit thickness) starts
//   on top of the first of a row of fixed base discs r_b = 0.05 m (edge to edge, or with gaps
//   gap_ratio * r_b between edges) with a horizontal velocity v0 = 0.5 m/s (also 0.3, 1.0),
//   bounces and slides over them under gravity, frictionless, and comes to rest in a valley.
//
//        ->  ( M )                     y
//   ____(o)(o)(o)(o)(o)(o)(o)____      ^
//        1  2  3  ...  base discs      +--> x      substrate y = 0 under the base discs
//
// DEM (kernel): Hertz contact in PFC form, k_H = 2 G sqrt(2 R~)/(3 (1 - nu)), R~ = 2 r r_b/(r +
//   r_b), G = 100 GPa, nu = 0.3; viscous normal dashpot, damping ratio beta_n (tangent
//   stiffness, tension `full`); the base discs are fixed (never integrated, fixed pairs never
//   tested). The energy ledger per base disc follows thesis eq. 5.39-5.41 (mechanical energy
//   E_m = E_k + E_s + U, dashpot energy E_beta, total E_t = E_m + E_beta).
// Oracle: a hard disc (no overlap) as a hybrid system integrated by SUNDIALS CVODE with root
//   functions (oracles/asperity/event_driven.hpp): flight, sliding, collisions v_n -> -e v_n,
//   lift-off, transfer, reversal, chattering ended below a rebound normal speed of 1e-5 m/s,
//   rest detected. e is given, or from beta_n by Kawaguchi et al. (1992) (thesis eq. 5.21 with
//   its minus sign restored) or by the Hertz + viscous dashpot relation of Antypov & Elliott
//   (2011) with alpha = sqrt(6) beta_n (restitution_from). The thesis's own fixed-step
//   algorithm (eq. 5.4-5.38, corrected; oracles/asperity/stepped.hpp) is the second reference.
// Compared: rest_valley (exactly), rest_x, travel_distance, time_to_rest, collision_count,
//   energy_dissipated; the horizontal velocity and the energies against distance. Error
//   model: the DEM differs from the hard disc by its overlap delta ~ (m v_n^2/k_H)^(2/5) and
//   contact duration ~ delta/v_n (both ~ G^(-2/5)), and by the time step (first order: the
//   lagged dashpot). The studies measure both orders and the resulting trajectory error.
// Outcomes (both engines, the `outcome` field): "rests in a valley" (the thesis's case);
//   "trapped in a pocket on the substrate" when the gaps are so wide (gap_ratio > 5.21 for
//   the default radii) that the disc reaches the substrate and cannot touch both base discs
//   from there: frictionless, it then shuttles between them for ever with its speed falling
//   by e per collision, so the run ends when its mechanical energy falls below the top of a
//   base disc and the answer is the pocket (rest_valley) and trapped_time, with no rest_x,
//   time_to_rest or energy_dissipated; "still moving at the end time" when max_travel_time
//   (500 s) passes first; "passes the end of the surface" when the disc passes the top of
//   the last (or first) base disc.
// Labels: verification (the asperity studies), unit (oracle self-tests), stress (bad input).
// Sample runs:
//   demefg run asperity
//   demefg oracle asperity --set initial_velocity=1.0 --set restitution_from=kawaguchi
//   demefg run asperity --set damping_ratio=0.9 --set gap_ratio=0.5 --out out/gap
// ============================================================================================
#include "cases/asperity/case.hpp"

#include "cases/asperity/mixed_surface.hpp"
#include "cases/framework/progress.hpp"

#include "oracles/asperity/event_driven.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/solver.hpp"
#include "dem/vtk_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace demefg::cases {

Parameters asperity_parameters() {
    return Parameters(
        "asperity",
        {
            number("radius", "m", 0.3, positive(), "moving disc radius r"),
            number("base_radius", "m", 0.05, positive(), "base disc radius r_b"),
            number("base_count", "-", 40.0, Range{3.0, 1e5, true, true},
                   "number of base discs (an integer)"),
            number("gap_ratio", "-", 0.0, non_negative(),
                   "gap between base disc edges as a multiple of base_radius"),
            choice("surface", {"even", "mixed"}, "even",
                   "even: equal base discs and gaps; mixed: radii and gap ratios drawn from "
                   "normal distributions about base_radius and gap_ratio (thesis §5.4.6)"),
            number("base_radius_sd", "m", 0.005, non_negative(),
                   "surface=mixed: standard deviation of the base radii"),
            number("gap_ratio_sd", "-", 0.25, non_negative(),
                   "surface=mixed: standard deviation of the gap ratios"),
            number("seed", "-", 1.0, Range{0.0, 4294967295.0, true, true},
                   "surface=mixed: the generator's seed (an integer)"),
            number("density", "kg/m^3", 2000.0, positive(), "density of all discs"),
            number("shear_modulus", "Pa", 1e11, positive(), "Hertz shear modulus G"),
            number("poisson_ratio", "-", 0.3, Range{-1.0, 0.5, false, true},
                   "Hertz Poisson's ratio nu"),
            number("damping_ratio", "-", 0.5, non_negative(),
                   "critical damping ratio beta_n of the viscous normal dashpot"),
            number("initial_velocity", "m/s", 0.5, positive(), "horizontal start velocity v0"),
            number("gravity", "m/s^2", 9.81, positive(), "gravitational acceleration g"),
            number("dt", "s", std::nullopt, positive(),
                   "DEM time step (default: 1/20 of the critical step at the hardest impact)"),
            number("restitution_coefficient", "-", std::nullopt, closed(0.0, 1.0),
                   "oracle: e (default: from damping_ratio by restitution_from)"),
            number("max_travel_time", "s", 500.0, positive(),
                   "horizon: a disc still moving then is answered as moving (both engines)"),
            number("max_particle_steps", "-", 1e10, Range{1.0, 1e18, true, true},
                   "cap on the DEM's work: steps to max_travel_time times discs"),
            choice("restitution_from", {"hertz", "kawaguchi"}, "hertz",
                   "oracle: e from damping_ratio by Antypov-Elliott (Hertz + dashpot) or "
                   "Kawaguchi (linear spring-dashpot, the thesis's eq. 5.21)"),
        });
}

namespace {

// The DEM step as a fraction of the critical step at the hardest impact: omega dt <= 0.06,
// so the first-order error of the lagged dashpot in e, about beta omega dt (1 + e), stays
// below 0.04 at the hardest impact and smaller at the usual ones (the study measures it).
constexpr double dt_fraction_of_critical = 0.05;

} // namespace

AsperitySetup asperity_setup(const Parameters& p) {
    AsperitySetup s;
    s.radius = p.number("radius");
    s.base_radius = p.number("base_radius");
    const double count = p.number("base_count");
    if (count != std::floor(count))
        p.reject("base_count", "the integers in [3, 1e+05]", "a number of discs");
    s.base_count = int(count);
    s.gap_ratio = p.number("gap_ratio");
    s.surface_kind = p.choice("surface");
    for (const char* name : {"base_radius_sd", "gap_ratio_sd", "seed"})
        if (s.surface_kind == "even" && p.given(name))
            throw UsageError(std::string("parameter ") + name + " = " + p.text(name) +
                             " applies to surface=mixed only (surface is even: equal base discs "
                             "and gaps)");
    const double seed = p.number("seed");
    if (seed != std::floor(seed)) p.reject("seed", "the integers in [0, 4294967295]", "a seed");
    s.seed = (unsigned long)seed;
    s.base_radius_sd = p.number("base_radius_sd");
    s.gap_ratio_sd = p.number("gap_ratio_sd");
    if (s.surface_kind == "mixed") {
        s.surface = mixed_asperity_surface(
            {s.base_count, s.base_radius, s.base_radius_sd, s.gap_ratio, s.gap_ratio_sd, s.seed});
    } else {
        s.base_radius_sd = s.gap_ratio_sd = 0.0;
        s.seed = 0;
        s.surface = oracle::even_asperity_surface(s.base_count, s.base_radius, s.gap_ratio);
    }
    const double largest_base = *std::max_element(s.surface.radius.begin(), s.surface.radius.end());
    const double smallest_base =
        *std::min_element(s.surface.radius.begin(), s.surface.radius.end());
    s.density = p.number("density");
    s.gravity = p.number("gravity");
    s.initial_velocity = p.number("initial_velocity");
    s.shear_modulus = p.number("shear_modulus");
    s.poisson_ratio = p.number("poisson_ratio");
    s.damping_ratio = p.number("damping_ratio");
    // `full` tension Hertz contacts end at zero overlap only for alpha = sqrt(6) beta <
    // sqrt(5) (Antypov & Elliott 2011).
    const double beta_limit = std::sqrt(5.0 / 6.0);
    if (!(s.damping_ratio < beta_limit))
        p.reject("damping_ratio", "[0, " + format_number(beta_limit) + ")",
                 "above it a Hertz contact with tension=full never separates");
    s.mass = dem::particle_mass<2>(s.density, s.radius);
    // k_H grows with R~: the largest base disc makes the stiffest contact.
    s.hertz_stiffness = dem::hertz_stiffness_pfc(s.shear_modulus, s.poisson_ratio,
                                                 dem::hertz_radius_pfc(s.radius, largest_base));
    require_positive(p, "the disc mass", s.mass, "kg/m", {"radius", "density"});
    require_positive(p, "the Hertz stiffness", s.hertz_stiffness, "N/m^1.5",
                     {"shear_modulus", "poisson_ratio", "radius", "base_radius"});
    s.spacing = (2.0 + s.gap_ratio) * s.base_radius;
    s.max_travel_time = p.number("max_travel_time");
    // The energy every balance is relative to.
    require_positive(p, "the initial kinetic energy rho pi r^2 v0^2 / 2",
                     0.5 * s.density * std::numbers::pi * s.radius * s.radius * s.initial_velocity *
                         s.initial_velocity,
                     "J/m", {"density", "radius", "initial_velocity"});
    if (s.surface_kind == "even") {
        const double reach = std::sqrt((s.radius + s.base_radius) * (s.radius + s.base_radius) -
                                       s.radius * s.radius);
        s.pocket_free_play = s.spacing - 2.0 * reach;
    } else {
        s.pocket_free_play = -std::numeric_limits<double>::infinity();
        for (int k = 0; k + 1 < s.base_count; ++k)
            s.pocket_free_play =
                std::max(s.pocket_free_play,
                         oracle::asperity_detail::pocket_free_play(s.surface, k, s.radius));
    }

    // Every normal impact speed is below the speed the disc can have anywhere: v0 plus the
    // fall from the top of a base disc to the substrate at most.
    const double fall = s.radius + largest_base;
    s.max_impact_speed =
        std::sqrt(s.initial_velocity * s.initial_velocity + 2.0 * s.gravity * fall);
    // Peak overlap of an elastic Hertz impact at that speed, (5 m V^2 / (4 k_H))^(2/5), and
    // the tangent stiffness there: the stiffest state a contact reaches.
    s.peak_overlap = std::pow(
        5.0 * s.mass * s.max_impact_speed * s.max_impact_speed / (4.0 * s.hertz_stiffness), 0.4);
    const double peak = s.peak_overlap;
    // At the hardest impact the overlap must stay below the base disc's radius, or the disc
    // passes through it (the G = 1 GPa row of the stiffness study reaches 0.2 r_b).
    if (!(peak < smallest_base))
        throw UsageError("parameters shear_modulus = " + p.text("shear_modulus") +
                         ", poisson_ratio = " + p.text("poisson_ratio") + ", density = " +
                         p.text("density") + ", initial_velocity = " + p.text("initial_velocity") +
                         " give a peak Hertz overlap of " + format_number(peak) +
                         " m at the hardest impact, not below the smallest base radius " +
                         format_number(smallest_base) +
                         " m: the disc would pass through a base disc (raise shear_modulus)");
    const double k_tangent = 1.5 * s.hertz_stiffness * std::sqrt(peak);
    const double c = 2.0 * s.damping_ratio * std::sqrt(s.mass * k_tangent);
    s.stable_dt = dem::critical_time_step(k_tangent, c, s.mass);
    if (auto dt = p.optional_number("dt")) {
        s.dt = *dt;
        if (!(s.dt < s.stable_dt))
            p.reject("dt", "(0, " + format_number(s.stable_dt) + ") s",
                     "above the central-difference limit at the hardest impact");
    } else {
        s.dt = dt_fraction_of_critical * s.stable_dt;
    }
    require_positive(p, "the time step", s.dt, "s",
                     p.given("dt") ? std::vector<std::string>{"dt"}
                                   : std::vector<std::string>{"shear_modulus", "radius", "density",
                                                              "initial_velocity"});
    if (!(s.max_travel_time >= 10.0 * s.dt))
        p.reject("max_travel_time", "[" + format_number(10.0 * s.dt) + ", inf) s",
                 "the horizon must span ten time steps at least (dt = " + format_number(s.dt) +
                     " s)");
    // The cost, before any work: at most max_travel_time / dt steps, each touching every
    // disc (the moving one and the base discs, through the pair-list rebuilds).
    const double particle_steps = s.max_travel_time / s.dt * (double(s.base_count) + 1.0);
    if (!(particle_steps <= p.number("max_particle_steps")))
        throw UsageError("parameters dt = " + fmt(s.dt) + " s" +
                         (p.given("dt") ? "" : " (from the critical step)") + " and base_count = " +
                         p.text("base_count") + " make up to " + fmt(particle_steps) +
                         " particle-steps (" + format_number(s.max_travel_time) +
                         " s of travel, max_travel_time), above max_particle_steps = " +
                         p.text("max_particle_steps") +
                         ": raise max_particle_steps, or lower max_travel_time, to run it");

    if (auto e = p.optional_number("restitution_coefficient")) {
        s.restitution = *e;
        s.restitution_from = "given";
    } else if (p.choice("restitution_from") == "kawaguchi") {
        s.restitution = oracle::kawaguchi_restitution(s.damping_ratio);
        s.restitution_from = "kawaguchi";
    } else {
        s.restitution = oracle::antypov_elliott_restitution(std::sqrt(6.0) * s.damping_ratio);
        s.restitution_from = "hertz";
    }
    return s;
}

oracle::AsperityInput asperity_oracle_input(const AsperitySetup& s) {
    oracle::AsperityInput in;
    in.surface = s.surface;
    in.radius = s.radius;
    in.mass = s.mass;
    in.gravity = s.gravity;
    in.start_x = in.surface.centre_x.front();
    in.start_y = s.radius + s.surface.radius.front(); // on top of the first base disc, touching
    in.start_vx = s.initial_velocity;
    in.start_vy = 0.0;
    in.restitution = s.restitution;
    in.end_time = s.max_travel_time;
    return in;
}

const char* outcome_text(TravelOutcome outcome) {
    switch (outcome) {
    case TravelOutcome::rests:
        return "rests in a valley";
    case TravelOutcome::trapped:
        return "trapped in a pocket on the substrate";
    case TravelOutcome::leaves:
        return "passes the end of the surface";
    case TravelOutcome::moving:
        break;
    }
    return "still moving at the end time";
}

AsperityMeasurement measurement_from_oracle(const AsperitySetup& s,
                                            const oracle::AsperityResult& r) {
    AsperityMeasurement m;
    const double x0 = s.surface.centre_x.front();
    m.outcome = r.trapped            ? TravelOutcome::trapped
                : r.rest_valley >= 0 ? TravelOutcome::rests
                                     : TravelOutcome::moving;
    m.rest_valley = r.rest_valley + 1;
    m.rest_x = r.rest_x;
    m.rest_y = r.rest_y;
    m.travel_distance = r.rest_x - x0;
    m.time_to_rest = r.time_to_rest;
    m.collision_count = long(r.collisions.size());
    m.energy_dissipated = r.energy_dissipated;
    m.steps = r.solver_steps;
    m.samples = r.samples;
    m.strain.assign(r.samples.size(), 0.0);
    m.primary_loss.assign(std::size_t(s.base_count), 0.0);
    m.total_loss.assign(std::size_t(s.base_count), 0.0);
    m.contacts_per_disc.assign(std::size_t(s.base_count), 0);
    double lost = 0.0; // collision losses so far [J/m]
    for (const auto& c : r.collisions) {
        if (c.base >= 0) {
            const auto j = std::size_t(c.base);
            m.total_loss[j] += c.energy_lost;
            if (c.primary) m.primary_loss[j] = c.energy_lost;
            ++m.contacts_per_disc[j];
            // The start disc is touched from the start: not a disc the motion reaches.
            if (c.primary && c.base != 0)
                m.first_contacts.push_back({c.base, c.time, c.x, c.contact_angle, lost});
        }
        lost += c.energy_lost;
    }
    return m;
}

AsperityMeasurement run_asperity_oracle(const AsperitySetup& s, double sample_interval,
                                        double chatter_speed, double relative_tolerance) {
    oracle::AsperityInput in = asperity_oracle_input(s);
    in.sample_interval = sample_interval;
    in.chatter_speed = chatter_speed;
    in.relative_tolerance = relative_tolerance;
    const auto t0 = std::chrono::steady_clock::now();
    try {
        const oracle::AsperityResult r = oracle::solve_asperity_event_driven(in);
        AsperityMeasurement m = measurement_from_oracle(s, r);
        m.wall_seconds = seconds_since(t0);
        return m;
    } catch (const oracle::AsperityPastEnd& e) {
        // A physical outcome: the surface is too short for this travel.
        AsperityMeasurement m;
        m.outcome = TravelOutcome::leaves;
        m.time_to_rest = e.time;
        m.rest_x = e.x;
        m.collision_count = -1; // not known: the oracle's record ends with the exception
        m.wall_seconds = seconds_since(t0);
        return m;
    }
}

// ---- The kernel run ----------------------------------------------------------------------
//
// Phases: build the scene (moving disc 0, base discs 1..N fixed, the substrate as a segment),
// step, and at each step read the contact list for the per-base-disc ledger (thesis eq.
// 5.39-5.41), the samples, the collision count (contact episodes with base discs) and the
// rest test.
//
// Rest: the disc touches two base discs (adjacent ones on an even surface) and its speed has stayed
// below rest_speed for rest_hold seconds. rest_speed = 1e-3 m/s: below it the disc's rocking in the
// valley changes the time to rest by less than 0.1 s (the oracle's time to rest moves by 0.09 s
// between chatter speeds 1e-3 and 1e-6 m/s); rest_hold = 0.2 s spans several rocking
// periods at that speed and many contact periods, so a turning point is not taken for rest.

namespace {

constexpr double rest_speed = 1e-3; // [m/s]
constexpr double rest_hold = 0.2;   // [s]

using Model = dem::ContactModel<dem::normal::Hertz, dem::damping::Viscous>;

} // namespace

AsperityMeasurement run_asperity_dem(const AsperitySetup& s, const AsperityDemControls& ctl) {
    using demefg::Vec;
    const auto clock_start = std::chrono::steady_clock::now();
    dem::Scene<2> scene;
    scene.gravity = Vec<2>(0.0, -s.gravity);
    const auto& bx = s.surface.centre_x;
    const auto& br = s.surface.radius;
    const double x0 = bx.front();
    // Material 0: the disc and the base discs (G, nu, zeta; a disc-base pair gets k_H from
    // R~ of the two radii, s.hertz_stiffness). Material 1: the rigid substrate with the same
    // zeta (a disc on it gets k_H from R~ = r).
    dem::Material grain;
    grain.shear_modulus = s.shear_modulus;
    grain.poisson_ratio = s.poisson_ratio;
    grain.damping_ratio = s.damping_ratio;
    dem::Material substrate; // rigid
    substrate.damping_ratio = s.damping_ratio;
    scene.materials = {grain, substrate};
    const double y_start = s.radius + br.front();
    scene.particles.add(Vec<2>(x0, y_start), Vec<2>(s.initial_velocity, 0.0), s.radius, s.mass);
    for (std::size_t j = 0; j < bx.size(); ++j)
        scene.particles.add(Vec<2>(bx[j], 0.0), Vec<2>::Zero(), br[j],
                            dem::particle_mass<2>(s.density, br[j]), true);
    const double x_last = bx.back();
    // The substrate: reached only through gaps wide enough (gap_ratio large).
    scene.add_wall(dem::SegmentWall(Vec<2>(x0 - br.front(), 0.0), Vec<2>(x_last + br.back(), 0.0)))
        .material = 1;

    dem::SolverOptions options;
    options.dt = s.dt;
    dem::Solver<2, Model> solver(scene, Model{}, options);
    const auto& x = scene.particles.position[0];
    const auto& v = scene.particles.velocity[0];

    AsperityMeasurement m;
    const auto n_base = std::size_t(s.base_count);
    m.primary_loss.assign(n_base, 0.0);
    m.total_loss.assign(n_base, 0.0);
    m.contacts_per_disc.assign(n_base, 0);
    std::vector<char> touching(n_base, 0), primary_open(n_base, 0), seen(n_base, 0);
    // The base discs touched in the last step and in this one (a few; kept so that a step
    // visits its contacts, not all base discs).
    std::vector<int> touched_before, touched_now;
    const long sample_every = std::max(1L, std::lround(ctl.sample_interval / s.dt));
    const double kinetic_0 = 0.5 * s.mass * s.initial_velocity * s.initial_velocity;
    Progress progress("asperity kernel run (at rest in a valley ends it)", 0.0);
    double total_0 = 0.0, worst_balance = 0.0, slow_since = -1.0, mechanical = 0.0;
    for (;;) {
        const Vec<2> x_n = x;                                     // level n
        const Vec<2> v_before = v;                                // v^{n-1/2}
        const double dissipated_before = solver.energy().dashpot; // through step n-1 [J/m]
        if (ctl.vtk_every > 0 && solver.step_count() % ctl.vtk_every == 0)
            dem::write_vtp<2>((std::filesystem::path(ctl.vtk_dir) /
                               ("asperity_" + std::to_string(solver.step_count()) + ".vtp"))
                                  .string(),
                              scene.particles);
        solver.step();
        const long n = solver.step_count() - 1;
        const double t = solver.force_time();
        progress.tick(double(n));
        const Vec<2> v_n = 0.5 * (v_before + v); // v^n
        const auto& ledger = solver.energy();
        if (n == 0) total_0 = ledger.total();
        worst_balance = std::max(worst_balance, std::abs(ledger.total() - total_0));
        // Per base disc: contact episodes and the dashpot work of the step, the solver's
        // per-contact increments (the ledger's dashpot term is their sum); a contact that
        // ended in this step adds its closing half first.
        const auto& ended = solver.ended_contacts();
        for (std::size_t k = 0; k < ended.size(); ++k) {
            if (ended[k].kind != dem::PartnerKind::particle) continue;
            const auto j = std::size_t(ended[k].partner - 1);
            m.total_loss[j] += solver.ended_work()[k].dashpot;
            if (primary_open[j]) m.primary_loss[j] += solver.ended_work()[k].dashpot;
        }
        touched_now.clear();
        int touching_count = 0, first = -1, second = -1;
        bool on_substrate = false;
        for (std::size_t k = 0; k < solver.contacts().size(); ++k) {
            const auto& c = solver.contacts()[k];
            if (c.kind == dem::PartnerKind::wall) on_substrate = true;
            if (c.kind != dem::PartnerKind::particle) continue;
            const auto j = std::size_t(c.partner - 1);
            touched_now.push_back(int(j));
            const double work = solver.contact_work()[k].dashpot;
            m.total_loss[j] += work;
            if (primary_open[j] || !seen[j]) {
                primary_open[j] = 1;
                seen[j] = 1;
                m.primary_loss[j] += work;
            }
            (first < 0 ? first : second) = int(j);
            ++touching_count;
        }
        std::sort(touched_now.begin(), touched_now.end()); // new episodes in disc order
        for (const int jj : touched_now) {
            const auto j = std::size_t(jj);
            if (touching[j]) continue;
            if (m.contacts_per_disc[j] == 0 && j != 0) // first contact, not the start disc
                m.first_contacts.push_back({jj, t, x_n.x(),
                                            std::atan2(x_n.y(), x_n.x() - bx[j]), // from y = 0
                                            dissipated_before});
            ++m.contacts_per_disc[j];
            ++m.collision_count;
        }
        for (const int j : touched_before) // episodes that ended in this step
            if (!std::binary_search(touched_now.begin(), touched_now.end(), j)) {
                primary_open[std::size_t(j)] = 0;
                touching[std::size_t(j)] = 0;
            }
        for (const int j : touched_now)
            touching[std::size_t(j)] = 1;
        touched_before.swap(touched_now);
        mechanical = ledger.kinetic + ledger.strain + s.mass * s.gravity * (x_n.y() - y_start);
        if (n % sample_every == 0) {
            oracle::AsperitySample sm;
            sm.time = t;
            sm.x = x_n.x();
            sm.y = x_n.y();
            sm.vx = v_n.x();
            sm.vy = v_n.y();
            sm.kinetic = ledger.kinetic;
            sm.potential = s.mass * s.gravity * (x_n.y() - y_start);
            sm.dissipated = ledger.dashpot;
            m.samples.push_back(sm);
            m.strain.push_back(ledger.strain);
        }
        if (x_n.x() > x_last || x_n.x() < x0) { // past the top of the last or first disc
            slow_since = t;
            m.outcome = TravelOutcome::leaves;
            break;
        }
        const double end_time = ctl.end_time > 0.0 ? ctl.end_time : s.max_travel_time;
        if (t >= end_time * (1.0 - 1e-12)) {
            slow_since = t;
            m.outcome = TravelOutcome::moving;
            break;
        }
        // A pocket holds the disc once it is on the substrate with less mechanical energy
        // (kinetic + strain + m g y, base centres at y = 0) than the top of a base disc needs.
        const auto trapped_here = [&] { // on the substrate, only where some valley is a pocket
            const int k = oracle::asperity_detail::valley_of(s.surface, x_n.x());
            return oracle::asperity_detail::pocket_free_play(s.surface, k, s.radius) > 0.0 &&
                   ledger.kinetic + ledger.strain + s.mass * s.gravity * x_n.y() <
                       s.mass * s.gravity *
                           oracle::asperity_detail::pocket_escape_height(s.surface, k, s.radius);
        };
        if (on_substrate && s.pocket_free_play > 0.0 && trapped_here()) {
            slow_since = t;
            m.outcome = TravelOutcome::trapped;
            break;
        }
        // Two base discs (adjacent on an even surface; on a mixed one a low disc between them
        // may be out of reach).
        const bool valley = touching_count == 2 && first != second;
        if (valley && v_n.norm() < rest_speed) {
            if (slow_since < 0.0) slow_since = t;
            if (t - slow_since >= rest_hold) break;
        } else {
            slow_since = -1.0;
        }
    }
    m.steps = solver.step_count();
    m.time_to_rest = slow_since;
    m.rest_x = x.x();
    m.rest_y = x.y();
    m.rest_valley = m.outcome == TravelOutcome::moving || m.outcome == TravelOutcome::leaves
                        ? 0
                        : oracle::asperity_detail::valley_of(s.surface, x.x()) + 1;
    m.travel_distance = x.x() - x0;
    m.energy_dissipated = -mechanical; // E_m(0) = kinetic_0 + 0 strain + 0 potential
    m.energy_dissipated += kinetic_0;
    m.energy_balance_error = worst_balance / kinetic_0;
    m.wall_seconds = seconds_since(clock_start);
    return m;
}

// ---- Outputs -------------------------------------------------------------------------------

namespace {

Table velocity_series(const AsperityMeasurement& m) {
    Table t;
    t.name = "velocity_vs_distance";
    t.columns = {"time [s]", "distance [m]", "horizontal_velocity [m/s]",
                 "vertical_velocity [m/s]"};
    const double x0 = m.samples.empty() ? 0.0 : m.samples.front().x;
    for (const auto& s : m.samples)
        t.add_row({s.time, s.x - x0, s.vx, s.vy});
    return t;
}

Table energy_series(const AsperityMeasurement& m) {
    Table t;
    t.name = "energy_vs_distance";
    t.columns = {"distance [m]",     "kinetic [J/m]",    "potential [J/m]", "strain [J/m]",
                 "mechanical [J/m]", "dissipated [J/m]", "total [J/m]"};
    const double x0 = m.samples.empty() ? 0.0 : m.samples.front().x;
    for (std::size_t i = 0; i < m.samples.size(); ++i) {
        const auto& s = m.samples[i];
        const double e_m = s.kinetic + s.potential + m.strain[i]; // thesis eq. 5.40
        t.add_row({s.x - x0, s.kinetic, s.potential, m.strain[i], e_m, s.dissipated,
                   e_m + s.dissipated}); // eq. 5.41
    }
    return t;
}

CaseResult to_case_result(const std::string& engine, const AsperityMeasurement& m) {
    CaseResult r;
    r.engine = engine;
    r.outcome = outcome_text(m.outcome);
    const bool rests = m.outcome == TravelOutcome::rests;
    const bool trapped = m.outcome == TravelOutcome::trapped;
    const auto only = [](bool applies, double value) {
        return applies ? std::optional<double>(value) : std::nullopt;
    };
    // The valley it rests in or the pocket that holds it; a disc still moving has neither.
    const bool moving = m.outcome == TravelOutcome::moving;
    const bool leaves = m.outcome == TravelOutcome::leaves;
    r.output("rest_valley", only(rests || trapped, double(m.rest_valley)));
    r.output("rest_x", only(rests, m.rest_x));
    r.output("travel_distance", only(rests, m.travel_distance));
    r.output("time_to_rest", only(rests, m.time_to_rest));
    r.output("trapped_time", only(trapped, m.time_to_rest));
    r.output("moving_at_time", only(moving, m.time_to_rest));
    r.output("left_surface_time", only(leaves, m.time_to_rest));
    r.output("collision_count", only(m.collision_count >= 0, double(m.collision_count)));
    r.output("energy_dissipated", only(rests, m.energy_dissipated));
    if (trapped)
        r.notes.push_back(
            "trapped: the disc reached the substrate in a pocket (a valley too wide to touch "
            "both base discs from the substrate) with too little energy to climb over either; "
            "frictionless, it shuttles between them with its speed falling by e at each "
            "collision and never comes to rest (the time to rest diverges); the run ends when "
            "the pocket closes, collision_count counts up to then");
    if (moving) r.notes.push_back("no rest by max_travel_time: the disc is still moving");
    if (leaves)
        r.notes.push_back("the disc passes the top of the last (or first) base disc at "
                          "left_surface_time: the surface is too short for this travel (raise "
                          "base_count)");
    r.series.push_back(velocity_series(m));
    r.series.push_back(energy_series(m));
    r.wall_seconds = m.wall_seconds;
    return r;
}

} // namespace

void add_dem_travel_outputs(CaseResult& r, double energy_balance_error, double dt, double stable_dt,
                            long steps) {
    r.output("energy_balance_error", energy_balance_error);
    constexpr double balance_tolerance = 0.01;
    if (energy_balance_error > balance_tolerance)
        r.warnings.push_back("the energy ledger is off by " + fmt(energy_balance_error) +
                             " of the initial kinetic energy, above " + fmt(balance_tolerance) +
                             ": lower dt");
    r.output("time_step", dt);
    r.output("stable_time_step", stable_dt);
    r.output("steps", double(steps));
}

CaseInfo asperity_case_info() {
    CaseInfo info;
    info.writes_snapshots = true;
    info.parameters = asperity_parameters;
    info.run = [](const Parameters& p, const RunOptions& o) {
        const AsperitySetup s = asperity_setup(p);
        AsperityDemControls ctl;
        ctl.vtk_every = o.vtk_every;
        ctl.vtk_dir = o.out_dir;
        const AsperityMeasurement m = run_asperity_dem(s, ctl);
        CaseResult r = to_case_result("dem", m);
        add_dem_travel_outputs(r, m.energy_balance_error, s.dt, s.stable_dt, m.steps);
        r.notes.push_back("collision_count counts contact episodes with base discs; "
                          "time_to_rest: speed below 1e-3 m/s in a valley for 0.2 s");
        return r;
    };
    info.oracle = [](const Parameters& p) {
        const AsperitySetup s = asperity_setup(p);
        const AsperityMeasurement m = run_asperity_oracle(s);
        CaseResult r = to_case_result("oracle", m);
        r.output("restitution_coefficient_used", s.restitution);
        r.notes.push_back("hard disc, event-driven (CVODE rtol 1e-10), e from " +
                          s.restitution_from + "; chattering ended below 1e-5 m/s");
        return r;
    };
    return info;
}

} // namespace demefg::cases
