// Study — the frictional kernel against the contact ODE of the same law: oblique impacts of a
// sphere and a disc on a rigid wall (hooke + linear_history, spin), in stick-slip (v_t = 0.5 V,
// mu = 0.3: the contact sticks, slips and sticks again) and in gross sliding (v_t = 3 V), over
// dt = T_c/50 ... T_c/800. Oracle: oracles/contact/oblique_contact_ode.hpp with the kernel's
// lever arm R - delta/2. The error is the leapfrog's and that of the events inside a step
// (touch, separation, the stick/slip switches, where the tangential force has kinks): first
// order expected.
#include "cases/framework/study.hpp"
#include "cases/kernel/dem/oblique_impact.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demefg::cases {

Study dem_oblique_impact(const StudyOptions& options) {
    Study s;
    s.title = "Oblique impacts with friction and spin: kernel against the contact ODE";
    s.question = "Does the frictional kernel (hooke + linear_history with spins) converge to "
                 "the exact motion of its own contact law in an oblique impact, in stick-slip "
                 "and in gross sliding, for spheres and discs, and at what order in dt?";
    s.oracle = "The oblique one-contact ODE (oracles/contact/oblique_contact_ode.hpp): the same "
               "normal spring and incremental Coulomb-capped shear spring, with spin, on CVODE "
               "at rtol 1e-11, the stick/slip switches as root functions; the tangential force "
               "acts at R - delta/2 as in the kernel (LeverArm::mid_overlap).";
    s.acceptance = "e, v_t' and R omega' converge at order >= 1/2 of the expected 1 on the "
                   "three finest steps, or reach 10 x the oracle's 1e-10; the finest error below "
                   "1e-3 of V.";
    Table t;
    t.name = "dem_oblique_impact";
    t.columns = {"series",        "dimension",         "v_t/V",         "T_c/dt",       "e_error",
                 "v_t_error [V]", "R_omega_error [V]", "kernel_wall_s", "oracle_wall_s"};
    const std::vector<double> resolutions = options.quick
                                                ? std::vector<double>{50, 100, 200, 400}
                                                : std::vector<double>{50, 100, 200, 400, 800};
    double worst_finest = 0.0;
    std::ostringstream notes;
    for (int dimension : {3, 2}) {
        for (double ratio : {0.5, 3.0}) {
            const ObliqueImpact impact{dimension, ratio * oblique_speed};
            const ObliqueRebound exact = oblique_rebound_oracle(impact);
            const std::string series = std::to_string(dimension) + "D " +
                                       (ratio < 1 ? "stick-slip v_t = 0.5 V" : "sliding v_t = 3 V");
            std::vector<double> dt, e_err, v_err, w_err;
            for (double steps : resolutions) {
                const ObliqueRebound k = oblique_rebound_kernel(impact, steps);
                dt.push_back(1.0 / steps);
                e_err.push_back(std::abs(k.restitution - exact.restitution));
                v_err.push_back(std::abs(k.tangential_velocity - exact.tangential_velocity) /
                                oblique_speed);
                w_err.push_back(std::abs(k.spin - exact.spin) * oblique_radius / oblique_speed);
                t.add_row({series, (long long)dimension, ratio, steps, e_err.back(), v_err.back(),
                           w_err.back(), k.wall_seconds, exact.wall_seconds});
            }
            const double oracle_tolerance = 1e-10; // rtol 1e-11 on quantities of order 1
            s.convergence({series + ": e", dt, e_err, 1.0, oracle_tolerance, std::nullopt});
            s.convergence({series + ": v_t'", dt, v_err, 1.0, oracle_tolerance, std::nullopt});
            s.convergence({series + ": R omega'", dt, w_err, 1.0, oracle_tolerance, std::nullopt});
            const double finest = std::max({e_err.back(), v_err.back(), w_err.back()});
            worst_finest = std::max(worst_finest, finest);
            notes << series << ": observed orders e " << observed_order(dt, e_err) << ", v_t' "
                  << observed_order(dt, v_err) << ", R omega' " << observed_order(dt, w_err)
                  << "; finest errors " << e_err.back() << ", " << v_err.back() << ", "
                  << w_err.back() << ". ";
        }
    }
    s.tables.push_back(t);
    std::ostringstream d;
    d << "worst finest error " << worst_finest << " of V";
    s.check("the finest error of e, v_t' and R omega' is below 1e-3 of V", worst_finest <= 1e-3,
            d.str());
    Figure f;
    f.name = "dem_oblique_impact";
    f.title = "Oblique impact: kernel error against the contact ODE";
    f.xlabel = "T_c / dt";
    f.ylabel = "error of R omega' [V]";
    f.log_x = f.log_y = true;
    for (const char* series : {"3D stick-slip v_t = 0.5 V", "3D sliding v_t = 3 V",
                               "2D stick-slip v_t = 0.5 V", "2D sliding v_t = 3 V"})
        f.curves.push_back(
            {t.name, "T_c/dt", "R_omega_error [V]", series, "linespoints", "series", series});
    s.figures.push_back(f);
    s.discussion =
        notes.str() +
        "In stick-slip the kinks of the tangential force at the switches fall inside steps, "
        "and the error is first order; in gross sliding the force follows the normal force "
        "smoothly and the error falls faster. The normal restitution is unaffected by friction "
        "and falls to the oracle's tolerance.";
    return s;
}

} // namespace demefg::cases
