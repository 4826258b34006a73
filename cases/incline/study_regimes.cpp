// Study — one body on a rigid plane with friction (case `incline`): released from rest over
// incline angles across the rolling/sliding boundary, and rolling to rest under rolling
// resistance, sphere and disc, against the rigid-body closed forms with the case's error
// model (cases/incline/case.cpp).
#include "cases/framework/study.hpp"
#include "cases/incline/case.hpp"

#include "dem/contact_parameters.hpp"
#include "dem/particles.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace demefg::cases {

namespace {

std::string dimension_name(int d) {
    return d == 3 ? "sphere" : "disc";
}

// The stiffnesses of the study: the static overlap on a level plane 1e-6 r (hooke) or 4e-6 r
// (hertz, k_H from G), so that the shear spring's bounds are below 1e-3 of the motion.
void set_stiffness(Parameters& p, int d, const std::string& normal) {
    const double r = p.number("radius"), g = p.number("gravity"), rho = p.number("density");
    const double weight =
        g * (d == 3 ? dem::particle_mass<3>(rho, r) : dem::particle_mass<2>(rho, r));
    if (normal == "hooke") {
        p.set("normal_stiffness", weight / (1e-6 * r));
    } else {
        const double k_hertz = weight / std::pow(4e-6 * r, 1.5);
        const double per_modulus = dem::hertz_stiffness_pfc(1.0, p.number("poisson_ratio"),
                                                            dem::hertz_radius_pfc(r, dem::rigid));
        p.set("shear_modulus", k_hertz / per_modulus);
    }
}

} // namespace

Study incline_regimes(const StudyOptions&) {
    Study s;
    s.title = "A sphere and a disc on an incline, and rolling to rest (case incline)";
    s.question = "Does the frictional kernel (linear_history, spins) roll a body without slip "
                 "where the rigid body rolls and slide it where it slides, at the rigid body's "
                 "accelerations, on both sides of tan(theta) = mu (1 + kappa)/kappa? Does the "
                 "rolling-resistance torque (epsd) stop it where the rigid body stops?";
    s.oracle = "Rigid-body closed forms: oracles/granular/incline_release.hpp (a = g sin(theta)"
               "/(1 + kappa) rolling, g (sin(theta) - mu cos(theta)) sliding, kappa = 2/5 sphere, "
               "1/2 disc) and rolling_resistance.hpp (Ai et al. 2011 model C fully mobilised: "
               "|a| = mu_r g/(1 + kappa), t_stop = v0/|a|).";
    s.acceptance = "The kernel's outcome (its contact sliding or sticking at the end) is the "
                   "oracle's at every angle. Distance, velocity and spin (stop time and distance) "
                   "within the case's error-model bounds (the undamped shear spring's "
                   "oscillation about the rolling friction force, its loading time when "
                   "sliding, the rolling spring's elastic phase), which are themselves below "
                   "1e-3 of the motion; where 2 F_r > mu N (tan(theta) above half the rolling "
                   "limit) the spring's first peak slips, the bound does not apply, and only "
                   "the outcome and a 1 % velocity band are checked.";
    Table t;
    t.name = "incline_release";
    t.columns = {"body",        "normal",         "tan_ratio",    "angle_deg",
                 "outcome_dem", "outcome_oracle", "a_dem",        "a_oracle",
                 "dv",          "dv_bound",       "r_domega",     "r_domega_bound",
                 "dx",          "dx_bound",       "ledger_error", "kernel_wall_s"};
    Table stop;
    stop.name = "incline_roll_to_rest";
    stop.columns = {"body",     "mu_r",         "eta_r",        "t_stop_dem",    "t_stop_oracle",
                    "dt_stop",  "dt_bound",     "s_stop_dem",   "s_stop_oracle", "ds",
                    "ds_bound", "ledger_error", "kernel_wall_s"};
    const double mu = 0.3;
    std::ostringstream notes;
    for (int d : {3, 2}) {
        const double kappa = d == 3 ? 0.4 : 0.5;
        const double tan_limit = mu * (1.0 + kappa) / kappa;
        for (const char* normal : {"hooke", "hertz"}) {
            for (double ratio : {0.25, 0.45, 0.7, 0.95, 1.05, 1.3, 2.0, 4.0}) {
                if (std::string(normal) == "hertz" && ratio != 0.45 && ratio != 1.3) continue;
                Parameters p = incline_parameters();
                p.set("dimension", std::to_string(d));
                p.set("friction", mu);
                p.set("normal", normal);
                set_stiffness(p, d, normal);
                const double angle = std::atan(ratio * tan_limit) * 180.0 / M_PI;
                p.set("incline_angle", angle);
                const InclineSetup setup = incline_setup(p);
                const InclineMeasurement k = run_incline_dem(setup);
                const InclineMeasurement o = run_incline_oracle(setup);
                const InclineErrorBounds b = incline_error_bounds(setup);
                const double dv = k.velocity - o.velocity;
                const double dw = setup.radius * (k.spin - o.spin);
                const double dx = k.distance - o.distance;
                t.add_row({dimension_name(d), std::string(normal), ratio, angle, k.outcome,
                           o.outcome, k.acceleration, o.acceleration, dv, b.velocity, dw,
                           setup.radius * b.spin, dx, b.distance, *k.energy_balance_error,
                           k.wall_seconds});
                std::ostringstream label;
                label << dimension_name(d) << ", " << normal << ", tan(theta) = " << ratio
                      << " x the rolling limit";
                std::ostringstream got;
                got << "kernel " << k.outcome << ", oracle " << o.outcome;
                s.check(label.str() + ": the kernel's outcome is the oracle's",
                        k.outcome == o.outcome, got.str());
                const bool bounded = o.outcome == "slides" || 2.0 * ratio <= 1.0;
                std::ostringstream e;
                e << "dv " << dv << " (bound " << b.velocity << "), r d omega " << dw << " ("
                  << setup.radius * b.spin << "), dx " << dx << " (" << b.distance << ")";
                if (bounded) {
                    s.check(label.str() + ": velocity, spin and distance within the error model",
                            std::abs(dv) <= b.velocity && std::abs(dw) <= setup.radius * b.spin &&
                                std::abs(dx) <= b.distance && b.velocity <= 1e-3 * o.velocity,
                            e.str());
                } else {
                    s.check(label.str() +
                                ": velocity within 1 % (the spring's first peak slips: no bound)",
                            std::abs(dv) <= 1e-2 * o.velocity, e.str());
                }
                // The ledger is second order in dt (dem_contact_model); 1e-6 of the released
                // energy is far above its drift at these steps.
                s.check(label.str() + ": the energy ledger closes to 1e-6",
                        *k.energy_balance_error <= 1e-6, fmt(*k.energy_balance_error));
            }
        }
        for (auto [mu_r, rolling_damping] : {std::pair{0.05, 0.0}, {0.1, 0.0}, {0.2, 0.0}}) {
            Parameters p = incline_parameters();
            p.set("dimension", std::to_string(d));
            p.set("motion", "roll_to_rest");
            p.set("friction", mu);
            p.set("rolling_friction", mu_r);
            p.set("duration", 1.0);
            set_stiffness(p, d, "hooke");
            p.set("rolling_damping", rolling_damping);
            const InclineSetup setup = incline_setup(p);
            const InclineMeasurement k = run_incline_dem(setup);
            const InclineMeasurement o = run_incline_oracle(setup);
            const InclineErrorBounds b = incline_error_bounds(setup);
            std::ostringstream label;
            label << dimension_name(d) << " rolling to rest, mu_r = " << mu_r
                  << ", eta_r = " << rolling_damping;
            const bool stopped = k.stop_time.has_value() && o.stop_time.has_value();
            s.check(label.str() + ": both stop", stopped, k.outcome + " / " + o.outcome);
            if (!stopped) continue;
            const double dt_stop = *k.stop_time - *o.stop_time;
            const double ds = *k.stop_distance - *o.stop_distance;
            stop.add_row({dimension_name(d), mu_r, rolling_damping, *k.stop_time, *o.stop_time,
                          dt_stop, b.stop_time, *k.stop_distance, *o.stop_distance, ds, b.distance,
                          *k.energy_balance_error, k.wall_seconds});
            std::ostringstream e;
            e << "stop time " << *k.stop_time << " s vs " << *o.stop_time << " (bound "
              << b.stop_time << "), distance " << *k.stop_distance << " m vs " << *o.stop_distance
              << " (bound " << b.distance << ")";
            s.check(label.str() + ": stop time and distance within the error model, itself "
                                  "below 1e-3 of the stop",
                    std::abs(dt_stop) <= b.stop_time && std::abs(ds) <= b.distance &&
                        b.stop_time <= 1e-3 * *o.stop_time,
                    e.str());
            s.check(label.str() + ": the energy ledger closes to 1e-6",
                    *k.energy_balance_error <= 1e-6, fmt(*k.energy_balance_error));
            if (mu_r == 0.1 && rolling_damping == 0.0)
                notes << label.str() << ": " << e.str() << ". ";
        }
    }
    // The rolling dashpot on a soft contact (the case's default k_n = 1e6 N/m on a disc of
    // unit thickness: static overlap 4e-4 r): it acts through the elastic phase at the full
    // rolling rate, and its jolt makes the shear spring slip, outside the error model.
    std::ostringstream soft;
    for (double rolling_damping : {0.0, 0.3}) {
        Parameters p = incline_parameters();
        p.set("dimension", "2");
        p.set("motion", "roll_to_rest");
        p.set("friction", mu);
        p.set("rolling_friction", 0.05);
        p.set("rolling_damping", rolling_damping);
        p.set("duration", 1.0);
        const InclineSetup setup = incline_setup(p);
        const InclineMeasurement k = run_incline_dem(setup);
        const InclineMeasurement o = run_incline_oracle(setup);
        if (k.stop_time && o.stop_time)
            soft << "eta_r = " << rolling_damping << ": stop " << *k.stop_time << " s against "
                 << *o.stop_time << " s (" << 100.0 * (*k.stop_time / *o.stop_time - 1.0)
                 << " %, bound " << incline_error_bounds(setup).stop_time << " s); ";
    }
    notes << "A disc of unit thickness at the case's default k_n = 1e6 N/m (static overlap 4e-4 "
             "r), mu_r = 0.05: "
          << soft.str()
          << "the rolling dashpot, not capped by the limit while the spring builds up, jolts "
             "the spin at the start and the shear spring slips (its friction ratio reaches mu), "
             "so the body stops early; stiffer contacts shrink the jolt as k_n^(-1/2). ";
    s.tables.push_back(t);
    s.tables.push_back(stop);
    Figure f;
    f.name = "incline_release";
    f.title = "Mean acceleration down the slope against tan(theta) / rolling limit (hooke)";
    f.xlabel = "tan(theta) / (mu (1 + kappa) / kappa)";
    f.ylabel = "a [m/s^2]";
    for (const char* body : {"sphere", "disc"}) {
        f.curves.push_back(
            {t.name, "tan_ratio", "a_dem", std::string(body) + " kernel", "points", "body", body});
        f.curves.push_back({t.name, "tan_ratio", "a_oracle", std::string(body) + " rigid body",
                            "lines", "body", body});
    }
    s.figures.push_back(f);
    s.discussion =
        notes.str() +
        "Below the boundary the kernel rolls without slip at 5/7 (sphere) or 2/3 (disc) of g "
        "sin(theta); above it, it slides at g (sin - mu cos) and spins up at mu g cos/(kappa r). "
        "The differences are the shear spring's: linear_history has no tangential dashpot, so "
        "the spring oscillates undamped about the rolling friction force, and between half the "
        "rolling limit and the limit its first peak (twice the friction force) exceeds mu N: "
        "the contact slips once, then sticks, and the body rolls a little behind the rigid "
        "one (the rows at 0.7 and 0.95 of the limit).";
    return s;
}

} // namespace demefg::cases
