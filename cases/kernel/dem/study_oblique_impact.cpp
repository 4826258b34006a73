// Study — the frictional kernel against the contact ODE of the same law: oblique impacts of a
// sphere and a disc on a rigid wall (hooke + linear_history, spin), in stick-slip (v_t = 0.5 V,
// mu = 0.3: the contact sticks, slips and sticks again) and in gross sliding (v_t = 3 V), over
// dt = T_c/50 ... T_c/800; then the same for the other frictional laws (table
// dem_oblique_impact_laws): hertz + mindlin/force in stick-slip and sliding, and the
// tangential dashpot (xgammat 0.5) on hooke viscous + linear_history and on hertz viscous +
// mindlin/force in stick-slip. Oracle: oracles/contact/oblique_contact_ode.hpp with the
// kernel's lever arm R - delta/2. The error is the leapfrog's and that of the events inside a
// step (touch, separation, the stick/slip switches, where the tangential force has kinks):
// first order expected. The dashpot adds a term -eta_t v_t evaluated at the lagged velocity
// v^{n-1/2} (first order, as the normal dashpot's).
#include "cases/framework/study.hpp"
#include "cases/kernel/dem/oblique_impact.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demefg::cases {

namespace {

bool is_hertz_law(ObliqueLaw law) {
    return law == ObliqueLaw::hertz_mindlin || law == ObliqueLaw::hertz_viscous_mindlin_dashpot;
}

} // namespace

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

    // The other frictional laws, in their own table.
    Table laws;
    laws.name = "dem_oblique_impact_laws";
    laws.columns = {"series",        "law",          "dimension",     "v_t/V",
                    "T_c/dt",        "e_error",      "v_t_error [V]", "R_omega_error [V]",
                    "kernel_wall_s", "oracle_wall_s"};
    struct LawCase {
        ObliqueLaw law;
        double ratio; // v_t / V
    };
    const LawCase law_cases[] = {{ObliqueLaw::hertz_mindlin, 0.5},
                                 {ObliqueLaw::hertz_mindlin, 3.0},
                                 {ObliqueLaw::hooke_viscous_dashpot, 0.5},
                                 {ObliqueLaw::hertz_viscous_mindlin_dashpot, 0.5}};
    double worst_law_finest = 0.0;
    std::vector<std::string> law_series;
    for (int dimension : {3, 2}) {
        for (const LawCase& c : law_cases) {
            const ObliqueImpact impact{dimension, c.ratio * oblique_speed, c.law};
            const ObliqueRebound exact = oblique_rebound_oracle(impact);
            const std::string series =
                std::to_string(dimension) + "D " + oblique_law_name(c.law) +
                (c.ratio < 1 ? " stick-slip v_t = 0.5 V" : " sliding v_t = 3 V");
            std::vector<double> dt, e_err, v_err, w_err;
            for (double steps : resolutions) {
                const ObliqueRebound k = oblique_rebound_kernel(impact, steps);
                dt.push_back(1.0 / steps);
                e_err.push_back(std::abs(k.restitution - exact.restitution));
                v_err.push_back(std::abs(k.tangential_velocity - exact.tangential_velocity) /
                                oblique_speed);
                w_err.push_back(std::abs(k.spin - exact.spin) * oblique_radius / oblique_speed);
                laws.add_row({series, std::string(oblique_law_name(c.law)), (long long)dimension,
                              c.ratio, steps, e_err.back(), v_err.back(), w_err.back(),
                              k.wall_seconds, exact.wall_seconds});
            }
            // rtol 1e-11 on quantities of order 1; the Hertz law integrated in t to delta = 0,
            // where delta^{3/2} and mindlin's delta^{1/2} are not smooth, resolves ~ 1e3 rtol
            // (the oracle's self-test)
            const double oracle_tolerance = is_hertz_law(c.law) ? 1e-8 : 1e-10;
            s.convergence({series + ": e", dt, e_err, 1.0, oracle_tolerance, std::nullopt});
            s.convergence({series + ": v_t'", dt, v_err, 1.0, oracle_tolerance, std::nullopt});
            s.convergence({series + ": R omega'", dt, w_err, 1.0, oracle_tolerance, std::nullopt});
            const double finest = std::max({e_err.back(), v_err.back(), w_err.back()});
            worst_law_finest = std::max(worst_law_finest, finest);
            if (dimension == 3) law_series.push_back(series);
            notes << series << ": observed orders e " << observed_order(dt, e_err) << ", v_t' "
                  << observed_order(dt, v_err) << ", R omega' " << observed_order(dt, w_err)
                  << "; finest errors " << e_err.back() << ", " << v_err.back() << ", "
                  << w_err.back() << ". ";
        }
    }
    s.tables.push_back(laws);
    std::ostringstream dl;
    dl << "worst finest error " << worst_law_finest << " of V";
    s.check("for hertz + mindlin/force and the tangential dashpot laws the finest error of e, "
            "v_t' and R omega' is below 1e-3 of V",
            worst_law_finest <= 1e-3, dl.str());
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
    Figure fl;
    fl.name = "dem_oblique_impact_laws";
    fl.title = "Oblique impact, mindlin/force and the tangential dashpot: kernel error (3D)";
    fl.xlabel = "T_c / dt";
    fl.ylabel = "error of R omega' [V]";
    fl.log_x = fl.log_y = true;
    for (const std::string& series : law_series)
        fl.curves.push_back(
            {laws.name, "T_c/dt", "R_omega_error [V]", series, "linespoints", "series", series});
    s.figures.push_back(fl);
    s.discussion =
        notes.str() +
        "In stick-slip the kinks of the tangential force at the switches fall inside steps, "
        "and the error is first order; in gross sliding the force follows the normal force "
        "smoothly and the error falls faster. The normal restitution is unaffected by friction "
        "and falls to the oracle's tolerance when the normal law is undamped (hooke, hertz). "
        "For the Hertz laws T_c is the elastic Hertz contact duration. With a normal dashpot "
        "e does not reach the oracle's tolerance: its error is the dashpot's, which acts on "
        "the lagged velocity (the restitution studies measure it); the tangential dashpot "
        "(eta_t = 0.5 eta_n) acts on the lagged velocity too, and v_t' and R omega' stay "
        "first order.";
    return s;
}

} // namespace demefg::cases
