// Study 4 — single-contact stability: where a run blows up against the central-difference
// limit with damping, and that the kernel refuses or detects it.
#include "cases/framework/study.hpp"
#include "cases/restitution/study_tools.hpp"
#include "oracles/integrators/central_difference_stability.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"

#include <algorithm>
#include <cmath>

namespace demefg::cases {

using namespace restitution_tools;

namespace {

// A sphere resting on the base under gravity, released 1e-4 of its static overlap below its
// rest position: the contact stays closed, so the deviation d_n from rest follows a linear
// two-step recurrence d_{n+1} = b d_n + c d_{n-1}. The kernel's b and c are identified from
// the run by least squares (each equation scaled by its size) while |d| stays between 1e-6
// of the static overlap (round-off of the overlap, one ulp of the 5 mm radius, is then
// 1e-5 of |d|) and the static overlap (beyond it the contact would open). Returns the
// spectral radius of the identified recurrence: what the kernel actually does, to compare
// with the oracle's analysis of the scheme.
double measured_spectral_radius(double stiffness, double zeta, double mass, double dt,
                                double gravity, long steps) {
    using namespace dem;
    Scene<3> scene;
    const Vec<3> up = Vec<3>::UnitZ();
    scene.gravity = -gravity * up;
    const double radius = 0.005, static_overlap = mass * gravity / stiffness;
    const double release = 1e-4 * static_overlap;
    dem::Material bead, base; // the base rigid, so the contact's k and zeta are the bead's
    bead.normal_stiffness = stiffness;
    bead.damping_ratio = base.damping_ratio = zeta;
    scene.materials = {bead, base};
    scene.particles.add((radius - static_overlap - release) * up, Vec<3>::Zero(), radius, mass);
    scene.add_plane(Vec<3>::Zero(), up, Vec<3>::Zero(), 1);
    SolverOptions options;
    options.dt = dt;
    options.stability_guard = false; // measure the growth, do not stop it
    options.track_energy = false;
    using Model = ContactModel<normal::Hooke, damping::Viscous>;
    Solver<3, Model> solver(scene, Model{}, options);
    std::vector<double> d;
    for (long n = 0; n < steps; ++n) {
        const double deviation = (radius - scene.particles.position[0].z()) - static_overlap;
        if (std::abs(deviation) > static_overlap || std::abs(deviation) < 1e-6 * static_overlap)
            break;
        d.push_back(deviation);
        solver.step();
    }
    if (d.size() < 5) return std::nan("");
    // Normal equations of min sum ((d_{n+1} - b d_n - c d_{n-1}) / s_n)^2.
    double a11 = 0, a12 = 0, a22 = 0, r1 = 0, r2 = 0;
    for (std::size_t n = 1; n + 1 < d.size(); ++n) {
        const double scale = 1.0 / std::max(std::abs(d[n]), std::abs(d[n - 1]));
        const double x1 = d[n] * scale, x2 = d[n - 1] * scale, y = d[n + 1] * scale;
        a11 += x1 * x1;
        a12 += x1 * x2;
        a22 += x2 * x2;
        r1 += x1 * y;
        r2 += x2 * y;
    }
    const double det = a11 * a22 - a12 * a12;
    const double b = (r1 * a22 - r2 * a12) / det, c = (a11 * r2 - a12 * r1) / det;
    // Roots of z^2 - b z - c = 0.
    const double disc = b * b + 4.0 * c;
    if (disc < 0.0) return std::sqrt(-c); // complex pair, |z|^2 = -c
    const double sq = std::sqrt(disc);
    return std::max(std::abs(0.5 * (b + sq)), std::abs(0.5 * (b - sq)));
}

} // namespace

Study restitution_stability(const StudyOptions& options) {
    Study s;
    s.title = "Single-contact stability against the central-difference limit";
    s.question = "Where does a single contact go unstable as dt / dt_crit grows, does that "
                 "match the central-difference limit with a lagged dashpot, and does the kernel "
                 "refuse or detect every unstable run instead of returning a number?";
    s.oracle = "Jury conditions on the characteristic polynomial of the recurrence (oracles/"
               "oracles/integrators/central_difference_stability.hpp): dt_crit = (2/omega)(sqrt(1 "
               "+ zeta^2) - zeta); spectral radius "
               "of the amplification for each omega dt.";
    s.acceptance = "Resting contact: spectral radius of the recurrence identified from the "
                   "kernel's run <= 1 + 1e-6 below the limit and > 1 above it, within 1e-3 of "
                   "the oracle's (round-off of the overlaps is 1e-5 of the deviations fitted). "
                   "Drop: with the guard on, "
                   "every run above the limit throws an InstabilityError and every run below "
                   "it returns e within the dt error bound; the case refuses a dt_fraction "
                   "above the a-priori limit.";

    const double mass = 2600.0 * 4.0 / 3.0 * M_PI * std::pow(0.005, 3);
    const double stiffness = M_PI * 0.005 * 1e7; // PFC deformability, E = 1e7 Pa, r = 5 mm
    const double omega = std::sqrt(stiffness / mass);
    std::vector<double> ratios = {0.5, 0.8, 0.95, 0.99, 1.01, 1.05, 1.2, 1.5};
    if (options.quick) ratios = {0.5, 0.95, 1.05, 1.5};

    Table rest;
    rest.name = "restitution_stability_resting";
    rest.columns = {"damping_ratio",          "dt_over_dt_crit",        "omega_dt",
                    "spectral_radius_oracle", "spectral_radius_kernel", "wall_s"};
    bool growth_ok = true, growth_close = true;
    double worst_rel = 0;
    for (double zeta : {0.0, 0.3, 0.7}) {
        const double dt_crit =
            oracle::central_difference_critical_step(omega, zeta, oracle::DampingVelocity::lagged);
        for (double ratio : ratios) {
            const double dt = ratio * dt_crit;
            const double rho = oracle::central_difference_spectral_radius(
                omega * dt, zeta, oracle::DampingVelocity::lagged);
            const auto t0 = std::chrono::steady_clock::now();
            const double measured = measured_spectral_radius(stiffness, zeta, mass, dt, 9.81, 4000);
            rest.add_row({zeta, ratio, omega * dt, rho, measured, seconds_since(t0)});
            if (ratio < 1.0)
                growth_ok = growth_ok && measured <= 1.0 + 1e-6;
            else
                growth_ok = growth_ok && measured > 1.0;
            const double rel = std::abs(measured - rho) / rho;
            worst_rel = std::max(worst_rel, rel);
            growth_close = growth_close && rel <= 1e-3;
        }
    }
    s.check("a resting contact decays (or keeps its amplitude) below dt_crit and grows above it",
            growth_ok,
            "zeta in {0, 0.3, 0.7}, dt/dt_crit in [" + fmt(ratios.front()) + ", " +
                fmt(ratios.back()) + "]");
    s.check("spectral radius identified from the kernel within 1e-3 of the oracle's", growth_close,
            "largest relative difference " + fmt(worst_rel));

    // The drop with the guard on and off, dt set to ratio * the a-priori stable step.
    Table drop;
    drop.name = "restitution_stability_drop";
    drop.columns = {"law",   "damping_ratio",        "dt_over_dt_crit",  "guard", "outcome",
                    "e_dem", "energy_balance_error", "detected_at_step", "wall_s"};
    bool guard_ok = true, no_bad_number = true;
    int detected = 0, returned = 0;
    for (const auto& [law, hertz] : {std::pair<std::string, bool>{"linear", false},
                                     std::pair<std::string, bool>{"hertz", true}}) {
        for (double zeta : {0.0, 0.3}) {
            RestitutionSetup base = restitution_setup(
                with({{"model", law}, {"damping_ratio", zeta}, {"dt_fraction", 0.01}}));
            const double e_or = run_restitution_oracle(base).restitution_coefficient;
            for (double ratio : ratios) {
                for (bool guard : {true, false}) {
                    RestitutionSetup setup = base;
                    setup.dt = ratio * base.stable_dt;
                    DemControls ctl;
                    ctl.stability_guard = guard;
                    const auto t0 = std::chrono::steady_clock::now();
                    try {
                        const RestitutionMeasurement m = run_restitution_dem(setup, ctl);
                        drop.add_row({law, zeta, ratio, guard ? "on" : "off", "returned e",
                                      m.restitution_coefficient, *m.energy_balance_error,
                                      std::string("-"), seconds_since(t0)});
                        if (guard) {
                            ++returned;
                            // A linear contact above the limit must not pass the guard.
                            if (!hertz && ratio > 1.0) guard_ok = false;
                            const double f = setup.dt / setup.contact_duration_estimate;
                            const double bound = restitution_error_bound(zeta, e_or, f, hertz);
                            if (std::abs(m.restitution_coefficient - e_or) > bound)
                                no_bad_number = false;
                        }
                    } catch (const dem::InstabilityError& e) {
                        drop.add_row({law, zeta, ratio, guard ? "on" : "off", "InstabilityError",
                                      std::nan(""), std::nan(""), (long long)e.step,
                                      seconds_since(t0)});
                        if (guard) ++detected;
                        if (guard && ratio < 1.0) guard_ok = false;
                    } catch (const BeadAtRest&) {
                        drop.add_row({law, zeta, ratio, guard ? "on" : "off", "rests", std::nan(""),
                                      std::nan(""), std::string("-"), seconds_since(t0)});
                    }
                }
            }
        }
    }
    s.check("with the guard on, linear drops above dt_crit throw and drops below it run", guard_ok,
            std::to_string(detected) + " detected, " + std::to_string(returned) + " returned");
    s.check("every e the guarded kernel returns is within the dt error bound of the oracle",
            no_bad_number, "linear and Hertz, zeta in {0, 0.3}");

    // The a-priori refusal of the case.
    const RestitutionSetup def = restitution_setup(with({{"dt_fraction", 0.01}}));
    const double limit_fraction = def.stable_dt / def.contact_duration_estimate;
    bool refused = false, accepted = false;
    try {
        restitution_setup(with({{"dt_fraction", 1.01 * limit_fraction}}));
    } catch (const UsageError&) {
        refused = true;
    }
    try {
        restitution_setup(with({{"dt_fraction", 0.99 * limit_fraction}}));
        accepted = true;
    } catch (const UsageError&) {
    }
    s.check("the case refuses dt_fraction 1 % above the stable limit and accepts 1 % below",
            refused && accepted,
            "limit dt_fraction " + fmt(limit_fraction, "%.5f") + " (linear, zeta = 0.1)");

    s.discussion =
        "The guard compares every contact with k dt^2 + 2 c dt < 4 m (the lagged-dashpot limit) "
        "at each step, using the tangent stiffness of a Hertz contact at its current overlap, "
        "so a Hertz drop is stopped only when its stiffest instant violates the limit (the "
        "a-priori stable step of the case is taken at the elastic peak overlap, an upper bound "
        "of the damped one). With the guard off, the table shows what an unguarded code would "
        "print above the limit.";

    Figure fig;
    fig.name = "restitution_stability";
    fig.title = "Growth per step of a resting contact against dt / dt_crit";
    fig.xlabel = "dt / dt_crit";
    fig.ylabel = "spectral radius";
    for (double zeta : {0.0, 0.3, 0.7}) {
        fig.curves.push_back({rest.name, "dt_over_dt_crit", "spectral_radius_oracle",
                              "oracle zeta=" + fmt(zeta), "lines", "damping_ratio",
                              format_number(zeta)});
        fig.curves.push_back({rest.name, "dt_over_dt_crit", "spectral_radius_kernel",
                              "kernel zeta=" + fmt(zeta), "points", "damping_ratio",
                              format_number(zeta)});
    }
    s.figures.push_back(fig);
    s.tables.push_back(std::move(rest));
    s.tables.push_back(std::move(drop));
    return s;
}

} // namespace demefg::cases
