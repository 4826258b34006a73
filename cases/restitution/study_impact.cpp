// Study 6 — the other outputs of a contact: duration, peak overlap and peak force, kernel
// against the one-contact ODE, and the elastic Hertz impact against Hertz theory.
#include "cases/framework/study.hpp"
#include "cases/restitution/study_tools.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include <algorithm>
#include <cmath>

namespace demefg::cases {

using namespace restitution_tools;

Study restitution_impact_quantities(const StudyOptions&) {
    Study s;
    s.title = "Contact duration, peak overlap and peak force";
    s.question = "Besides e, does the kernel give the contact duration, the largest overlap "
                 "and the largest normal force of one impact, and does the elastic Hertz impact "
                 "match Hertz theory?";
    s.oracle = "One-contact ODE by CVODE (rtol 1e-12) with root functions for the peak overlap "
               "and the peak force; Hertz impact theory (Johnson 1985, §11.4): delta_max = "
               "(15 m V^2 / (16 E* sqrt(R*)))^(2/5), F_max = (4/3) E* sqrt(R*) delta_max^(3/2), "
               "t_c = 2.9433 delta_max / V, with (4/3) E* sqrt(R*) = k_H.";
    s.acceptance = "At dt_fraction 0.01 (w = omega dt as in the e(zeta) study): duration within "
                   "dt + zeta w t_c (the ends are interpolated inside a step; the lagged dashpot "
                   "shifts the trajectory at first order); peaks within w^2/8 + zeta w "
                   "relative (a peak sampled at the levels misses by at most half a step, a "
                   "relative (w/2)^2/2; plus the first-order dashpot lag). The ODE agrees with "
                   "Hertz theory to 1e-8 relative (its tolerance).";
    Table t;
    t.name = "restitution_impact_quantities";
    t.columns = {"law",
                 "damping_ratio",
                 "duration_rel_error",
                 "duration_bound",
                 "overlap_rel_error",
                 "force_rel_error",
                 "peak_bound",
                 "dem_wall_s",
                 "oracle_wall_s"};
    bool duration_ok = true, peaks_ok = true;
    double worst_duration = 0, worst_overlap = 0, worst_force = 0;
    const double f = 0.01;
    for (const Law& law : laws())
        for (double z : {0.0, 0.3, 0.6}) {
            const RestitutionSetup setup =
                restitution_setup(with(join(law.settings, {{"damping_ratio", z}})));
            const RestitutionMeasurement dem = run_restitution_dem(setup);
            const RestitutionMeasurement orc = run_restitution_oracle(setup);
            const double w = omega_dt_per_fraction(law.hertz) * f;
            const double d_err = std::abs(dem.contact_duration - orc.contact_duration);
            const double d_bound = setup.dt + z * w * orc.contact_duration;
            const double o_err = std::abs(dem.max_overlap - orc.max_overlap) / orc.max_overlap;
            const double f_err =
                std::abs(dem.max_normal_force - orc.max_normal_force) / orc.max_normal_force;
            const double p_bound = w * w / 8.0 + z * w;
            duration_ok = duration_ok && d_err <= d_bound;
            peaks_ok = peaks_ok && o_err <= p_bound && f_err <= p_bound;
            worst_duration = std::max(worst_duration, d_err / d_bound);
            worst_overlap = std::max(worst_overlap, o_err / p_bound);
            worst_force = std::max(worst_force, f_err / p_bound);
            t.add_row({law.label, z, d_err / orc.contact_duration, d_bound / orc.contact_duration,
                       o_err, f_err, p_bound, dem.wall_seconds, orc.wall_seconds});
        }
    s.check("contact duration within its bound for every law and zeta", duration_ok,
            "max error/bound " + fmt(worst_duration));
    s.check("peak overlap and peak force within their bound for every law and zeta", peaks_ok,
            "max error/bound: overlap " + fmt(worst_overlap) + ", force " + fmt(worst_force));

    // Elastic Hertz impact without gravity: kernel and ODE against Hertz theory.
    Table h;
    h.name = "restitution_hertz_theory";
    h.columns = {"quantity", "hertz_theory",  "oracle_ode",
                 "kernel",   "ode_rel_error", "kernel_rel_error"};
    const RestitutionSetup setup =
        restitution_setup(with({{"model", "hertz"},
                                {"damping_ratio", 0},
                                {"gravity", 0},
                                {"impact_velocity", thesis_drop_impact_speed()},
                                {"dt_fraction", 0.001}}));
    // k_H = (4/3) E* sqrt(R*): any split of k_H into E* and R* gives the same impact.
    const double r_star = setup.radius, e_star = 0.75 * setup.stiffness / std::sqrt(r_star);
    const oracle::HertzImpact theory =
        oracle::hertz_impact(e_star, r_star, setup.mass, setup.impact_speed);
    const RestitutionMeasurement dem = run_restitution_dem(setup);
    const RestitutionMeasurement orc = run_restitution_oracle(setup);
    double worst_ode = 0, worst_kernel = 0;
    const struct {
        const char* name;
        double theory, ode, kernel;
    } rows[] = {
        {"contact_duration [s]", theory.contact_duration, orc.contact_duration,
         dem.contact_duration},
        {"max_overlap [m]", theory.max_overlap, orc.max_overlap, dem.max_overlap},
        {"max_normal_force [N]", theory.max_force, orc.max_normal_force, dem.max_normal_force}};
    for (const auto& r : rows) {
        const double eo = std::abs(r.ode - r.theory) / r.theory;
        const double ek = std::abs(r.kernel - r.theory) / r.theory;
        worst_ode = std::max(worst_ode, eo);
        worst_kernel = std::max(worst_kernel, ek);
        h.add_row({r.name, r.theory, r.ode, r.kernel, eo, ek});
    }
    const double w = omega_dt_per_fraction(true) * 0.001;
    s.check("the ODE oracle reproduces Hertz impact theory to 1e-8", worst_ode <= 1e-8,
            "largest relative difference " + fmt(worst_ode));
    s.check("the kernel (dt_fraction 0.001) reproduces Hertz impact theory within dt/t_c + w^2/8",
            worst_kernel <= 0.001 + w * w / 8.0,
            "largest relative difference " + fmt(worst_kernel));
    s.tables.push_back(std::move(t));
    s.tables.push_back(std::move(h));
    return s;
}

} // namespace demefg::cases
