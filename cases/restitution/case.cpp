// ============================================================================================
// Case `restitution` — thesis §4.2.2, Fig. 4-5 (damping-ratio calibration by drop tests)
// --------------------------------------------------------------------------------------------
// Experiment: a bead of radius r = 5 mm (density 1300 or 2600 kg/m^3) is released with its
//   centre at H = 340 mm above a rigid base, bounces once, and rises to a centre height h.
//   The contact is a spring (linear, or Hertz in PFC form) with a viscous dashpot of critical
//   damping ratio zeta (or a stiffness-proportional dashpot), `full` or `no_tension`.
//
//        o  <- centre at H, at rest            y
//        |                                     ^
//        v  falls H - r, speed V               |
//   =====O===== rigid base (plane; a segment in 2D)
//
// Oracle: the one-contact ODE m delta'' = m g - F(delta, delta') integrated by SUNDIALS CVODE
//   to rtol 1e-12 with root functions for the end of contact (oracles/contact/contact_ode.hpp);
//   with g = 0 the closed forms: Kawaguchi et al. (1992) e = exp(-zeta pi / sqrt(1 - zeta^2))
//   (thesis eq. 4.1) for linear `full`, Schwager & Poeschel (2007) for linear `no_tension`,
//   Antypov & Elliott (2011) for Hertz + viscous `full`.
// Compared: restitution_coefficient e = |normal velocity out / in| (a velocity ratio),
//   rebound_height_ratio (h - r)/(H - r) (= e^2 when the contact ends at zero overlap),
//   contact_duration, max_overlap, max_normal_force; energy_balance_error of the kernel's
//   ledger. Error model: the central-difference step samples a force that switches on at
//   the touch and (with a dashpot) jumps, so e converges at first order in dt for damped
//   contacts and at second order for elastic ones; the studies measure the order.
// The kernel run: cases/restitution/drop.cpp.
// Labels: verification (restitution studies), stress (bad input, stability), crosscode
//   (crosscode_restitution_export: the LAMMPS export, cases/restitution/lammps_export.cpp).
// Sample runs:
//   demefg run restitution
//   demefg run restitution --set model=hertz --set shear_modulus=3e10 --set poisson_ratio=0.3
//   demefg oracle restitution --set damping_ratio=0.5 --set tension=no_tension --out out/o
//   demefg export lammps restitution --set damping_ratio=0.3 --out out/lmp
// ============================================================================================
#include "cases/restitution/case.hpp"

#include "cases/restitution/error_model.hpp"

#include "oracles/contact/contact_ode.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include "dem/contact_duration.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/particles.hpp"
#include "dem/stability.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace demefg::cases {

Parameters restitution_parameters() {
    return Parameters(
        "restitution",
        {
            choice("dimension", {"3", "2"}, "3", "3: sphere on a plane; 2: disc on a segment"),
            number("radius", "m", 0.005, positive(), "bead radius r"),
            number("density", "kg/m^3", 2600.0, positive(), "bead density"),
            number("drop_height", "m", 0.34, positive(),
                   "release height H of the centre above the base")
                .unless("impact_velocity"),
            number("impact_velocity", "m/s", std::nullopt, positive(),
                   "approach speed V at first touch (overrides drop_height)"),
            number("gravity", "m/s^2", 9.81, non_negative(), "gravitational acceleration g"),
            choice("model", {"linear", "hertz"}, "linear", "normal spring"),
            number("normal_stiffness", "N/m", std::nullopt, positive(),
                   "linear contact stiffness k_n (alternative to effective_modulus)")
                .when("model", {"linear"}),
            number("effective_modulus", "Pa", 1e7, positive(),
                   "linear: PFC deformability k_n = A E/L (A = pi r^2 or 2 r t, L = r)")
                .when("model", {"linear"})
                .unless("normal_stiffness"),
            number("shear_modulus", "Pa", 3e7, positive(), "hertz: shear modulus G")
                .when("model", {"hertz"}),
            number("poisson_ratio", "-", 0.5, Range{-1.0, 0.5, false, true},
                   "hertz: Poisson's ratio nu (0.5, incompressible, is valid)")
                .when("model", {"hertz"}),
            choice("dashpot", {"viscous", "stiffness_proportional"}, "viscous",
                   "viscous: c = 2 zeta sqrt(m k); stiffness_proportional: c = beta k"),
            number("damping_ratio", "-", 0.1, non_negative(), "viscous: critical damping ratio")
                .when("dashpot", {"viscous"}),
            number("stiffness_damping", "s", 0.0, non_negative(),
                   "stiffness_proportional: beta in c = beta k")
                .when("dashpot", {"stiffness_proportional"}),
            choice("dashpot_stiffness", {"tangent", "secant"}, "tangent",
                   "hertz: stiffness the viscous dashpot sees, 1.5 k_H d^0.5 or k_H d^0.5")
                .when("model", {"hertz"}),
            choice("tension", {"full", "no_tension"}, "full",
                   "full: dashpot may pull, contact ends at zero overlap; no_tension: F >= 0"),
            number("dt_fraction", "-", 0.01, Range{0.0, 1.0, false, true},
                   "time step as a fraction of the contact duration estimate"),
            number("max_steps", "-", 1e7, Range{1.0, 1e15, true, true},
                   "cap on the kernel's steps (the contact is followed for up to 100 contact "
                   "durations, 10 + 100 / dt_fraction steps); raise it to run finer steps"),
            number("thickness", "m", 1.0, positive(), "2D: disc thickness (mass per thickness)")
                .when("dimension", {"2"}),
        });
}

namespace {

// The largest damping ratio for which a `full` contact ends at zero overlap: linear
// zeta < 1 (Kawaguchi); Hertz with Tsuji alpha < sqrt(5) (Antypov & Elliott 2011), i.e.
// zeta < sqrt(5/6) (tangent, alpha = sqrt(6) zeta) or sqrt(5)/2 (secant, alpha = 2 zeta).
double full_tension_damping_limit(SpringModel spring, bool secant) {
    if (spring == SpringModel::linear) return 1.0;
    return secant ? std::sqrt(5.0) / 2.0 : std::sqrt(5.0 / 6.0);
}

// Tangent stiffness and damping coefficient at overlap delta, for the a-priori step limit.
void stiffness_and_damping(const RestitutionSetup& s, double overlap, double& k, double& c) {
    const double k_secant =
        s.spring == SpringModel::linear ? s.stiffness : s.stiffness * std::sqrt(overlap);
    k = s.spring == SpringModel::linear ? s.stiffness : 1.5 * k_secant;
    if (s.dashpot == DashpotModel::stiffness_proportional)
        c = s.stiffness_damping * k;
    else
        c = 2.0 * s.damping_ratio * std::sqrt(s.mass * (s.secant_dashpot ? k_secant : k));
}

} // namespace

RestitutionSetup restitution_setup(const Parameters& p) {
    RestitutionSetup s;
    s.dimension = p.choice("dimension") == "2" ? 2 : 3;
    s.radius = p.number("radius");
    s.density = p.number("density");
    s.thickness = p.number("thickness");
    s.gravity = p.number("gravity");
    s.mass = s.dimension == 3 ? dem::particle_mass<3>(s.density, s.radius)
                              : dem::particle_mass<2>(s.density, s.radius, s.thickness);
    require_positive(p, "the bead mass", s.mass, "kg",
                     s.dimension == 3 ? std::vector<std::string>{"radius", "density"}
                                      : std::vector<std::string>{"radius", "density", "thickness"});
    if (auto v = p.optional_number("impact_velocity")) {
        s.impact_speed = *v;
        s.fall_height = s.gravity > 0 ? s.impact_speed * s.impact_speed / (2.0 * s.gravity) : 0.0;
    } else {
        const double h = p.number("drop_height");
        if (!(h > s.radius))
            p.reject("drop_height", "(radius = " + format_number(s.radius) + ", inf) m",
                     "the centre must start above the base");
        if (!(s.gravity > 0))
            p.reject("gravity", "(0, inf) m/s^2", "a drop needs gravity; or set impact_velocity");
        s.fall_height = h - s.radius;
        s.impact_speed = std::sqrt(2.0 * s.gravity * s.fall_height);
        require_positive(p, "the impact speed sqrt(2 g (H - r))", s.impact_speed, "m/s",
                         {"drop_height", "radius", "gravity"});
    }

    s.spring = p.choice("model") == "hertz" ? SpringModel::hertz : SpringModel::linear;
    if (s.spring == SpringModel::linear) {
        if (auto k = p.optional_number("normal_stiffness"))
            s.stiffness = *k;
        else // PFC deformability against a wall: L = r, A = pi r^2 (3D) or 2 r t (2D).
            s.stiffness = s.dimension == 3
                              ? dem::linear_stiffness_from_modulus<3>(p.number("effective_modulus"),
                                                                      s.radius, s.radius)
                              : dem::linear_stiffness_from_modulus<2>(
                                    p.number("effective_modulus"), s.radius, s.radius, s.thickness);
    } else {
        s.shear_modulus = p.number("shear_modulus");
        s.poisson_ratio = p.number("poisson_ratio");
        s.stiffness = dem::hertz_stiffness_pfc(s.shear_modulus, s.poisson_ratio,
                                               dem::hertz_radius_pfc(s.radius, dem::rigid));
    }

    s.dashpot = p.choice("dashpot") == "stiffness_proportional"
                    ? DashpotModel::stiffness_proportional
                    : DashpotModel::viscous;
    s.damping_ratio = p.number("damping_ratio");
    s.stiffness_damping = p.number("stiffness_damping");
    s.secant_dashpot = p.choice("dashpot_stiffness") == "secant";
    s.no_tension = p.choice("tension") == "no_tension";
    if (s.dashpot == DashpotModel::viscous && !s.no_tension) {
        const double limit = full_tension_damping_limit(s.spring, s.secant_dashpot);
        if (!(s.damping_ratio < limit))
            p.reject("damping_ratio", "[0, " + format_number(limit) + ")",
                     "with tension=full the contact never separates above it; "
                     "use tension=no_tension");
    }
    if (s.dashpot == DashpotModel::stiffness_proportional && s.spring == SpringModel::linear &&
        !s.no_tension) {
        const double zeta = 0.5 * s.stiffness_damping * std::sqrt(s.stiffness / s.mass);
        if (!(zeta < 1.0))
            p.reject("stiffness_damping",
                     "[0, " + format_number(2.0 / std::sqrt(s.stiffness / s.mass)) + ") s",
                     "beta omega / 2 is the damping ratio; with tension=full it must be < 1");
    }

    // The elastic peak overlap (an upper bound of the damped one): beyond half the radius a
    // rigid-particle contact model no longer describes the impact, and the kernel would stop.
    const double elastic_peak = s.spring == SpringModel::linear
                                    ? s.impact_speed * std::sqrt(s.mass / s.stiffness)
                                    : dem::hertz_peak_overlap(s.stiffness, s.mass, s.impact_speed);
    // ... and below what positions of the bead's size resolve: an overlap of a few ulps of
    // the radius is round-off, not a contact. 1e6 ulps (1e-12 m at r = 5 mm) keeps e to
    // ~1e-6 of the peak.
    const double resolvable = 1e6 * (std::nextafter(s.radius, 2.0 * s.radius) - s.radius);
    if (!(elastic_peak >= resolvable)) {
        const std::string stiffness =
            s.spring == SpringModel::hertz
                ? "shear_modulus = " + p.text("shear_modulus")
                : (p.given("normal_stiffness")
                       ? "normal_stiffness = " + p.text("normal_stiffness")
                       : "effective_modulus = " + p.text("effective_modulus"));
        throw UsageError("parameters density = " + p.text("density") +
                         ", radius = " + p.text("radius") + ", " + stiffness +
                         " give an elastic peak overlap " + format_number(elastic_peak) +
                         " m, below the " + format_number(resolvable) +
                         " m that positions of this radius resolve: the bead is too light or the "
                         "contact too stiff for double precision");
    }
    if (elastic_peak > 0.5 * s.radius) {
        const std::string name =
            s.spring == SpringModel::hertz
                ? "shear_modulus"
                : (p.given("normal_stiffness") ? "normal_stiffness" : "effective_modulus");
        p.reject(name, "the stiffnesses that keep the peak overlap below radius/2",
                 "the elastic peak overlap " + format_number(elastic_peak) + " m exceeds " +
                     format_number(0.5 * s.radius) + " m; stiffen the contact or lower the drop");
    }

    s.contact_duration_estimate =
        s.spring == SpringModel::linear
            ? dem::linear_contact_duration(s.stiffness, s.mass)
            : dem::hertz_contact_duration(s.stiffness, s.mass, s.impact_speed);
    {
        const std::vector<std::string> from =
            s.spring == SpringModel::hertz
                ? std::vector<std::string>{"shear_modulus", "poisson_ratio", "radius", "density"}
                : (p.given("normal_stiffness")
                       ? std::vector<std::string>{"normal_stiffness", "radius", "density"}
                       : std::vector<std::string>{"effective_modulus", "radius", "density"});
        require_positive(p, "the contact stiffness", s.stiffness,
                         s.spring == SpringModel::hertz ? "N/m^1.5" : "N/m", from);
        require_positive(p, "the contact duration estimate", s.contact_duration_estimate, "s",
                         from);
    }
    s.dt = p.number("dt_fraction") * s.contact_duration_estimate;
    require_positive(p, "the time step dt_fraction * contact duration", s.dt, "s",
                     {"dt_fraction", "radius", "density"});
    // The cost, before any work: the kernel follows the contact for at most 100 contact
    // durations (beyond, the bead is taken to rest on the base).
    const double step_limit = 10.0 + 100.0 * s.contact_duration_estimate / s.dt;
    if (!(step_limit <= p.number("max_steps")))
        throw UsageError("parameter dt_fraction = " + p.text("dt_fraction") + " makes up to " +
                         fmt(step_limit) + " steps (100 contact durations), above max_steps = " +
                         p.text("max_steps") + ": raise max_steps to run it");
    s.step_limit = long(step_limit);

    // A-priori stable limit at the largest stiffness the contact reaches (the elastic peak
    // overlap bounds the damped one; the kernel checks every step as well).
    const double peak = s.spring == SpringModel::linear
                            ? 0.0
                            : dem::hertz_peak_overlap(s.stiffness, s.mass, s.impact_speed);
    double k = 0, c = 0;
    stiffness_and_damping(s, peak, k, c);
    s.stable_dt = dem::critical_time_step(k, c, s.mass);
    if (!(s.dt < s.stable_dt))
        p.reject("dt_fraction",
                 "(0, " + format_number(s.stable_dt / s.contact_duration_estimate) + ")",
                 "dt = " + format_number(s.dt) + " s is above the central-difference limit " +
                     format_number(s.stable_dt) + " s");
    return s;
}

oracle::ContactOdeInput restitution_ode_input(const RestitutionSetup& s, double relative_tolerance,
                                              oracle::OdeEndVariable variable) {
    using namespace oracle;
    ContactOdeInput in;
    in.spring = s.spring == SpringModel::linear ? OdeSpring::linear : OdeSpring::hertz;
    in.stiffness = s.stiffness;
    in.dashpot = s.dashpot == DashpotModel::viscous ? OdeDashpot::viscous
                                                    : OdeDashpot::stiffness_proportional;
    in.damping = s.dashpot == DashpotModel::viscous ? s.damping_ratio : s.stiffness_damping;
    in.dashpot_stiffness =
        s.secant_dashpot ? OdeDashpotStiffness::secant : OdeDashpotStiffness::tangent;
    in.tension = s.no_tension ? OdeTension::no_tension : OdeTension::full;
    in.mass = s.mass;
    in.impact_speed = s.impact_speed;
    in.gravity = s.gravity;
    in.relative_tolerance = relative_tolerance;
    in.end_variable = variable;
    return in;
}

RestitutionMeasurement run_restitution_oracle(const RestitutionSetup& s,
                                              double relative_tolerance) {
    using namespace oracle;
    const ContactOdeInput in = restitution_ode_input(s, relative_tolerance);
    const auto clock_start = std::chrono::steady_clock::now();
    const ContactOdeResult r = solve_contact_ode(in);
    RestitutionMeasurement m;
    m.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    m.restitution_coefficient = r.restitution_coefficient;
    m.contact_duration = r.contact_duration;
    m.max_overlap = r.max_overlap;
    m.max_normal_force = r.max_normal_force;
    m.rebound_height_ratio =
        s.gravity > 0
            ? (r.end_speed * r.end_speed / (2.0 * s.gravity) - r.end_overlap) / s.fall_height
            : r.restitution_coefficient * r.restitution_coefficient;
    m.steps = r.steps;
    return m;
}

std::optional<double> restitution_closed_form(const RestitutionSetup& s) {
    if (s.gravity != 0.0 || s.dashpot != DashpotModel::viscous) return std::nullopt;
    if (s.spring == SpringModel::linear)
        return s.no_tension ? oracle::linear_no_tension_restitution(s.damping_ratio)
                            : oracle::kawaguchi_restitution(s.damping_ratio);
    const double alpha = (s.secant_dashpot ? 2.0 : std::sqrt(6.0)) * s.damping_ratio;
    return s.no_tension ? oracle::hertz_no_tension_restitution(alpha)
                        : oracle::antypov_elliott_restitution(alpha);
}

namespace {

CaseResult to_case_result(const std::string& engine, const RestitutionMeasurement& m) {
    CaseResult r;
    r.engine = engine;
    r.outcome = "rebounds";
    r.output("restitution_coefficient", m.restitution_coefficient);
    r.output("rebound_height_ratio", m.rebound_height_ratio);
    r.output("contact_duration", m.contact_duration);
    r.output("max_overlap", m.max_overlap);
    r.output("max_normal_force", m.max_normal_force);
    r.output("energy_balance_error", m.energy_balance_error);
    r.wall_seconds = m.wall_seconds;
    return r;
}

// The run's own accuracy: the first-order error bound of e (viscous dashpot; the studies
// use the same bound as their acceptance band) and the ledger's energy balance, each
// reported, and warned about above restitution_warning_tolerance. The stability guard alone
// is no accuracy guard: dt_fraction 0.5 is stable and gives e = 0.547 for 0.729.
void warn_about_accuracy(const RestitutionSetup& s, const Parameters& p,
                         const RestitutionMeasurement& m, CaseResult& r) {
    if (s.dashpot == DashpotModel::viscous) {
        const double bound =
            restitution_error_bound(s.damping_ratio, m.restitution_coefficient,
                                    p.number("dt_fraction"), s.spring == SpringModel::hertz);
        r.output("restitution_error_bound", bound);
        if (bound > restitution_warning_tolerance)
            r.warnings.push_back("the error bound of restitution_coefficient at dt_fraction = " +
                                 p.text("dt_fraction") + " is " + fmt(bound) + ", above " +
                                 fmt(restitution_warning_tolerance) +
                                 ": lower dt_fraction for a number you can trust");
    }
    if (m.energy_balance_error && *m.energy_balance_error > restitution_warning_tolerance)
        r.warnings.push_back("the energy ledger is off by " + fmt(*m.energy_balance_error) +
                             " of the impact energy, above " + fmt(restitution_warning_tolerance) +
                             ": lower dt_fraction");
}

// A bead that cannot leave the base (its energy relative to the touch point is used up while
// gravity holds it in contact) is a physical outcome: e = 0 and rebound height 0, the
// contact never ends, so its duration and peaks are not given.
CaseResult at_rest(const std::string& engine, const std::string& why) {
    CaseResult r;
    r.engine = engine;
    r.outcome = "rests on the base";
    r.output("restitution_coefficient", 0.0);
    r.output("rebound_height_ratio", 0.0);
    r.notes.push_back(why);
    return r;
}

} // namespace

CaseInfo restitution_case_info() {
    CaseInfo info;
    info.writes_snapshots = true;
    info.parameters = restitution_parameters;
    info.export_lammps = restitution_lammps_export;
    info.run = [](const Parameters& p, const RunOptions& o) {
        const RestitutionSetup s = restitution_setup(p);
        DemControls controls;
        controls.record_history = true;
        controls.vtk_every = o.vtk_every;
        controls.vtk_dir = o.out_dir;
        Table history;
        RestitutionMeasurement m;
        try {
            m = run_restitution_dem(s, controls, &history);
        } catch (const BeadAtRest& e) {
            return at_rest("dem", e.what());
        }
        CaseResult r = to_case_result("dem", m);
        warn_about_accuracy(s, p, m, r);
        r.output("time_step", s.dt);
        r.output("stable_time_step", s.stable_dt);
        r.output("steps", double(m.steps));
        r.series.push_back(std::move(history));
        return r;
    };
    info.oracle = [](const Parameters& p) {
        const RestitutionSetup s = restitution_setup(p);
        RestitutionMeasurement m;
        try {
            m = run_restitution_oracle(s);
        } catch (const oracle::BodyAtRest& e) {
            CaseResult r = at_rest("oracle", e.what());
            r.output("closed_form_restitution", restitution_closed_form(s));
            return r;
        }
        CaseResult r = to_case_result("oracle", m);
        r.output("closed_form_restitution", restitution_closed_form(s));
        r.notes.push_back("one-contact ODE by CVODE (rtol 1e-12); energy_balance_error is not "
                          "defined for the oracle; closed_form_restitution is given for g = 0");
        return r;
    };
    return info;
}

} // namespace demefg::cases
