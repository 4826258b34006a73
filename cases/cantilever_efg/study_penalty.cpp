// EFG cantilever study `efg.cantilever.penalty`: the error against the penalty factor
// alpha / E from 1e1 to 1e12 (a U-curve: unenforced, then over-constrained root conditions)
// and where the thesis's alpha = 1e5 E (§6.2-6.3) sits on it; beside it the consistent
// alternative, Nitsche's method, against its stabilisation beta h / E from 1e-2 to 1e10
// (indefinite below a threshold, flat above it, penalty-like when beta dominates). Oracle:
// Timoshenko & Goodier exact solution (DESIGN §9, oracles/cantilever_timoshenko).
#include "cases/cantilever_efg/cantilever.hpp"
#include "cases/cantilever_efg/model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace demefg::cases {

using namespace efg_study;

Study efg_cantilever_penalty(const StudyOptions& options) {
    Study st;
    st.title = "Penalty factor sweep (alpha / E from 1e1 to 1e12) and Nitsche's method";
    st.question = "How does the error depend on the penalty factor, where does the thesis's "
                  "alpha = 1e5 E sit on the curve, and does the consistent Nitsche method remove "
                  "the dependence on the parameter?";
    st.oracle = "Timoshenko & Goodier exact solution (DESIGN §9)";
    st.acceptance = "a U-curve: alpha = 1e1 E leaves the conditions unenforced and 1e12 E "
                    "over-constrains them (both >= 10x the best error), the best lies inside the "
                    "sweep; where 1e5 E sits is reported (ratio to the best), not asserted. "
                    "Nitsche (25 x 7 grid, h = 2 m): indefinite and refused at beta h / E = "
                    "1e-2, energy error flat within 10 % from 10 to 1e3, L2 at 100 no worse "
                    "than the thesis's penalty";
    Table t{"efg_cantilever_penalty",
            {"penalty_factor", "l2_error", "energy_error", "tip_deflection_error", "wall_time [s]"},
            {}};
    for (int e = 1; e <= 12; e += (options.quick ? 2 : 1)) {
        CantileverEfgParameters p;
        p.nodes_x = 25;
        p.nodes_y = 7;
        p.penalty_factor = std::pow(10.0, e);
        const CantileverEfgResult r = solve_timoshenko_cantilever(p);
        t.add_row({p.penalty_factor, r.displacement_l2_error, r.energy_norm_error,
                   std::abs(r.tip_deflection / r.exact_tip_deflection - 1.0), r.wall_seconds});
    }
    const auto a = t.column("penalty_factor"), l2 = t.column("l2_error");
    const double best = *std::min_element(l2.begin(), l2.end());
    const std::size_t best_at = std::min_element(l2.begin(), l2.end()) - l2.begin();
    double at_1e5 = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - 1e5) < 1.0) at_1e5 = l2[i];
    st.check("alpha = 1e1 E leaves the root conditions unenforced (error >= 10x the best)",
             l2.front() >= 10.0 * best,
             "error " + fmt_digits(l2.front()) + " vs best " + fmt_digits(best));
    st.check("alpha = 1e12 E over-constrains the root (error >= 10x the best): with no "
             "Kronecker delta, interior nodes also see Gamma_u and the 4 points per segment "
             "outnumber the parameters they can fix",
             l2.back() >= 10.0 * best,
             "error " + fmt_digits(l2.back()) + " vs best " + fmt_digits(best));
    st.check("the best penalty lies strictly inside the sweep",
             best_at > 0 && best_at + 1 < l2.size(), "best at alpha/E = " + fmt_digits(a[best_at]));
    st.tables.push_back(t);

    // Nitsche on the same grid: beta = nitsche_factor E / h, h = 2 m.
    Table nt{"efg_cantilever_nitsche",
             {"nitsche_factor", "positive_definite", "l2_error", "energy_error", "max_stress_error",
              "wall_time [s]"},
             {}};
    std::vector<double> plateau; // energy errors for beta h / E in [10, 1e3]
    bool refused_below = false;  // beta h / E = 1e-2 detected as indefinite
    double nitsche_l2_at_100 = 0.0;
    for (double factor :
         {1e-2, 1e-1, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1e3, 1e4, 1e6, 1e8, 1e10}) {
        CantileverEfgParameters p;
        p.nodes_x = 25;
        p.nodes_y = 7;
        p.enforcement = "nitsche";
        p.nitsche_factor = factor;
        const auto t1 = Clock::now();
        try {
            const CantileverEfgResult r = solve_timoshenko_cantilever(p);
            nt.add_row({factor, std::string("yes"), r.displacement_l2_error, r.energy_norm_error,
                        r.max_stress_error, r.wall_seconds});
            if (factor >= 10.0 && factor <= 1e3) plateau.push_back(r.energy_norm_error);
            if (factor == 100.0) nitsche_l2_at_100 = r.displacement_l2_error;
        } catch (const std::runtime_error& e) {
            // The static solver's pivot check: K + K^N has a negative pivot.
            nt.add_row({factor, std::string("no"), std::string("-"), std::string("-"),
                        std::string("-"), seconds_since(t1)});
            if (factor == 1e-2) refused_below = true;
        }
    }
    st.check("Nitsche below its coercivity threshold (beta h / E = 1e-2) is detected as "
             "indefinite and refused, not solved",
             refused_below, "the static solver's pivot check");
    const double lo = plateau.empty() ? 0.0 : *std::min_element(plateau.begin(), plateau.end());
    const double hi = plateau.empty() ? 0.0 : *std::max_element(plateau.begin(), plateau.end());
    st.check("Nitsche is consistent: the energy error varies by < 10 % for beta h / E from 10 "
             "to 1e3 (a penalty moves it by orders of magnitude over such a range)",
             plateau.size() == 5 && hi <= 1.1 * lo,
             "energy error " + fmt_digits(lo) + " .. " + fmt_digits(hi));
    st.check("Nitsche at beta h / E = 100 is at least as accurate in L2 as the thesis's "
             "penalty 1e5 E",
             nitsche_l2_at_100 > 0.0 && nitsche_l2_at_100 <= at_1e5,
             "L2 " + fmt_digits(nitsche_l2_at_100) + " vs " + fmt_digits(at_1e5));
    st.tables.push_back(nt);

    Figure f = log_log("efg_cantilever_penalty", "EFG cantilever: error vs penalty factor",
                       "alpha / E [1/m]", "relative error");
    f.curves.push_back(curve(t.name, "penalty_factor", "l2_error", "L2"));
    f.curves.push_back(curve(t.name, "penalty_factor", "energy_error", "energy"));
    st.figures.push_back(f);
    Figure g = log_log("efg_cantilever_nitsche", "EFG cantilever: error vs Nitsche stabilisation",
                       "beta h / E [-]", "relative error");
    g.curves.push_back(
        curve(nt.name, "nitsche_factor", "l2_error", "L2", "positive_definite", "yes"));
    g.curves.push_back(
        curve(nt.name, "nitsche_factor", "energy_error", "energy", "positive_definite", "yes"));
    st.figures.push_back(g);
    st.discussion = "Best L2 error " + fmt_digits(best) +
                    " at alpha/E = " + fmt_digits(a[best_at]) +
                    "; at the thesis's 1e5: " + fmt_digits(at_1e5) + " (" +
                    fmt_digits(at_1e5 / best, 3) + " x the best, on the over-constrained branch).";
    return st;
}

} // namespace demefg::cases
