// Study 5 — the thesis's damping-ratio calibration (§4.2.2): beads dropped from H = 340 mm
// (centre), r = 5 mm, rebound to 170 mm (silica) and 31.9 mm (rubber).
#include "cases/framework/study.hpp"
#include "cases/restitution/study_tools.hpp"
#include "oracles/contact/inverse_restitution.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include <cmath>

namespace demefg::cases {

using namespace restitution_tools;

Study restitution_calibration(const StudyOptions&) {
    Study s;
    s.title = "The thesis calibration: damping ratio from rebound heights (§4.2.2)";
    s.question = "The thesis puts the rebound height ratio alpha = (h - r)/(H - r) into "
                 "Kawaguchi's eq. 4.1 and obtains zeta = 0.22 (silica) and 0.63 (rubber). "
                 "Eq. 4.1 gives a velocity ratio e, and the height ratio is e^2. Which reading "
                 "reproduces the measured rebound when the calibrated zeta is simulated?";
    s.oracle = "Inverse of eq. 4.1 in closed form (velocity reading: e = sqrt(alpha)); and the "
               "inverse by GSL Brent root finding of the one-contact ODE's rebound height "
               "ratio with gravity, for the linear and the Hertz law (oracles/"
               "oracles/contact/inverse_restitution.hpp).";
    s.acceptance = "The height reading reproduces the thesis's zeta to its printed two digits "
                   "(|zeta - printed| <= 0.005); the kernel run with the velocity-reading zeta "
                   "returns the measured rebound height within the dt error bound (2 e (H - r) "
                   "times the e bound); the height-reading zeta misses it by more than ten times "
                   "that bound.";

    const double H = 0.340, r = 0.005;
    struct Bead {
        const char* name;
        double h, alpha_printed, zeta_printed;
        Settings linear, hertz;
    };
    const Bead beads[] = {
        {"silica",
         0.170,
         0.49,
         0.22,
         {{"model", "linear"}, {"effective_modulus", 1e9}, {"density", 2600}},
         {{"model", "hertz"}, {"shear_modulus", 3e10}, {"poisson_ratio", 0.3}, {"density", 2600}}},
        {"rubber",
         0.0319,
         0.078,
         0.63,
         {{"model", "linear"}, {"effective_modulus", 1e7}, {"density", 1300}},
         {{"model", "hertz"}, {"shear_modulus", 3e7}, {"poisson_ratio", 0.5}, {"density", 1300}}},
    };
    const Settings drop = {{"radius", 0.005}, {"drop_height", 0.34}, {"dt_fraction", 0.01}};

    Table t;
    t.name = "restitution_calibration";
    t.columns = {
        "bead",       "reading",         "law",          "alpha_from_heights", "zeta",
        "h_dem [mm]", "h_measured [mm]", "h_error [mm]", "h_bound [mm]",       "dem_wall_s"};
    Table thesis;
    thesis.name = "restitution_thesis_comparison";
    thesis.columns = {"quantity", "thesis", "ours", "oracle"};

    for (const Bead& b : beads) {
        const double alpha = (b.h - r) / (H - r); // thesis eq. 4.2
        const double zeta_height = oracle::kawaguchi_damping_ratio(alpha);
        const double zeta_velocity = oracle::kawaguchi_damping_ratio(std::sqrt(alpha));
        s.check(std::string("eq. 4.1 with the height ratio reproduces the thesis's zeta, ") +
                    b.name,
                std::abs(zeta_height - b.zeta_printed) <= 0.005,
                "zeta = " + fmt(zeta_height, "%.4f") + " (printed " + fmt(b.zeta_printed) +
                    "), alpha = " + fmt(alpha, "%.4f") + " (printed " + fmt(b.alpha_printed) + ")");

        // The full-model calibration: zeta whose simulated rebound height ratio is alpha.
        auto height_ratio = [&](const Settings& law) {
            return [&, law](double zeta) {
                const RestitutionSetup setup =
                    restitution_setup(with(join(join(drop, law), {{"damping_ratio", zeta}})));
                return run_restitution_oracle(setup).rebound_height_ratio;
            };
        };
        const double zeta_linear_ode =
            oracle::damping_ratio_for_restitution(height_ratio(b.linear), alpha, 0.0, 0.7);
        const double zeta_hertz_ode =
            oracle::damping_ratio_for_restitution(height_ratio(b.hertz), alpha, 0.0, 0.7);

        const struct {
            const char* reading;
            const char* law;
            double zeta;
            Settings settings;
        } runs[] = {{"height ratio into eq. 4.1 (thesis)", "linear", zeta_height, b.linear},
                    {"velocity ratio into eq. 4.1", "linear", zeta_velocity, b.linear},
                    {"ODE inverse of the height ratio", "linear", zeta_linear_ode, b.linear},
                    {"ODE inverse of the height ratio", "hertz", zeta_hertz_ode, b.hertz}};
        for (const auto& run : runs) {
            const RestitutionSetup setup = restitution_setup(
                with(join(join(drop, run.settings), {{"damping_ratio", run.zeta}})));
            const RestitutionMeasurement m = run_restitution_dem(setup);
            const double h_dem = r + m.rebound_height_ratio * (H - r);
            const double e = m.restitution_coefficient;
            const bool hertz = std::string(run.law) == "hertz";
            const double h_bound =
                2.0 * e * (H - r) * restitution_error_bound(run.zeta, e, 0.01, hertz);
            t.add_row({b.name, run.reading, run.law, alpha, run.zeta, 1e3 * h_dem, 1e3 * b.h,
                       1e3 * (h_dem - b.h), 1e3 * h_bound, m.wall_seconds});
            if (std::string(run.reading) == "velocity ratio into eq. 4.1")
                s.check(std::string("the velocity-reading zeta reproduces the measured rebound, ") +
                            b.name,
                        std::abs(h_dem - b.h) <= h_bound,
                        "h = " + fmt(1e3 * h_dem, "%.2f") + " mm against " +
                            fmt(1e3 * b.h, "%.1f") + " mm (bound " + fmt(1e3 * h_bound, "%.2f") +
                            " mm)");
            if (std::string(run.reading) == "height ratio into eq. 4.1 (thesis)")
                s.check(std::string("the thesis's height-reading zeta misses the measured "
                                    "rebound by more than ten times the bound, ") +
                            b.name,
                        std::abs(h_dem - b.h) > 10.0 * h_bound,
                        "h = " + fmt(1e3 * h_dem, "%.2f") + " mm against " +
                            fmt(1e3 * b.h, "%.1f") + " mm");
        }
        thesis.add_row({std::string("alpha, ") + b.name, b.alpha_printed, alpha, alpha});
        thesis.add_row({std::string("zeta (thesis reading), ") + b.name, b.zeta_printed,
                        zeta_height, zeta_height});
        thesis.add_row({std::string("zeta (velocity reading, linear), ") + b.name, std::nan(""),
                        zeta_velocity, zeta_linear_ode});
        thesis.add_row({std::string("zeta (velocity reading, Hertz), ") + b.name, std::nan(""),
                        zeta_hertz_ode, zeta_hertz_ode});
    }
    s.discussion =
        "Kawaguchi's eq. 4.1 comes from the free vibration of a damped oscillator and gives the "
        "ratio of rebound to impact velocity. A rebound height ratio is the square of it (the "
        "bead leaves at zero overlap and flies ballistically: h - r = e^2 (H - r)). The thesis's "
        "zeta = 0.22 for silica therefore simulates a rebound to about half the measured height; "
        "the velocity reading zeta = 0.11 reproduces it. The rubber value printed as alpha = "
        "0.078 is (31.9 - 5)/(340 + 5); eq. 4.2 gives 0.0803. With a Hertz contact the same "
        "rebound needs a different zeta again (the last row of each bead): zeta is a property "
        "of the contact law, not of the material alone.";
    s.tables.push_back(std::move(t));
    s.tables.push_back(std::move(thesis));
    return s;
}

} // namespace demefg::cases
