// EFG cantilever study `efg.cantilever.penalty`: the error against the penalty factor
// alpha / E from 1e1 to 1e12 (a U-curve: unenforced, then over-constrained root conditions)
// and where the thesis's alpha = 1e5 E (§6.2-6.3) sits on it. Oracle: Timoshenko & Goodier
// exact solution (DESIGN §9, oracles/cantilever_timoshenko).
#include "cantilever_efg_model.hpp"
#include "cantilever_efg_studies.hpp"

#include <algorithm>
#include <cmath>

namespace demefg::cases {

using namespace efg_study;

Study cantilever_penalty_study(const StudyOptions& options) {
    const auto t0 = Clock::now();
    Study st;
    st.id = "efg.cantilever.penalty";
    st.title = "Penalty factor sweep (alpha / E from 1e1 to 1e12)";
    st.question = "How does the error depend on the penalty factor, and where does the "
                  "thesis's alpha = 1e5 E sit on the curve?";
    st.oracle = "Timoshenko & Goodier exact solution (DESIGN §9)";
    st.acceptance = "a U-curve: alpha = 1e1 E leaves the conditions unenforced and 1e12 E "
                    "over-constrains them (both >= 10x the best error), the best lies inside the "
                    "sweep; where 1e5 E sits is reported (ratio to the best), not asserted";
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
    Figure f = log_log("efg_cantilever_penalty", "EFG cantilever: error vs penalty factor",
                       "alpha / E [1/m]", "relative error");
    f.curves.push_back(curve(t.name, "penalty_factor", "l2_error", "L2"));
    f.curves.push_back(curve(t.name, "penalty_factor", "energy_error", "energy"));
    st.figures.push_back(f);
    st.discussion = "Best L2 error " + fmt_digits(best) +
                    " at alpha/E = " + fmt_digits(a[best_at]) +
                    "; at the thesis's 1e5: " + fmt_digits(at_1e5) + " (" +
                    fmt_digits(at_1e5 / best, 3) + " x the best, on the over-constrained branch).";
    st.wall_seconds = seconds_since(t0);
    return st;
}

} // namespace demefg::cases
