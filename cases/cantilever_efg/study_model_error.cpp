// EFG cantilever study `efg.cantilever.model_error`: model error against discretisation
// error on the thesis beam (§6.4.1, 1 x 0.2 m): the EFG tip deflection against
// Euler-Bernoulli (thesis eq. 6.64) and against the 2D exact solution. Oracles: Timoshenko &
// Goodier (2D, plane stress; oracles/cantilever_timoshenko) and Euler-Bernoulli P L^3/(3EI)
// (oracles/cantilever_euler_bernoulli).
#include "cases/cantilever_efg/cantilever.hpp"
#include "cases/cantilever_efg/model.hpp"

#include "oracles/beam/cantilever_euler_bernoulli.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace demefg::cases {

using namespace efg_study;

Study efg_cantilever_model_error(const StudyOptions& options) {
    Study st;
    st.title = "Model error vs discretisation error on the thesis beam (1 x 0.2 m)";
    st.question = "How far is the EFG tip deflection from Euler-Bernoulli (thesis eq. 6.64) and "
                  "from the 2D exact solution, and which part does no refinement remove?";
    st.oracle = "Timoshenko & Goodier (2D, plane stress) and Euler-Bernoulli P L^3/(3EI)";
    st.acceptance = "EFG -> 2D exact within 0.5 % on the finest grid and decreasing; EFG vs "
                    "Euler-Bernoulli tends to the shear term (4 + 5 nu) D^2 / (8 L^2) = 2.75 % "
                    "(within 0.5 percentage points on the finest grid)";
    const CantileverEfgParameters base = thesis_beam();
    const oracle::EulerBernoulliBeam eb{base.length, base.youngs_modulus,
                                        oracle_beam(base).second_moment()};
    const double w_eb = oracle::euler_bernoulli_tip_deflection(eb, base.load);
    const double model = (4.0 + 5.0 * base.poisson_ratio) * base.depth * base.depth /
                         (8.0 * base.length * base.length);
    Table t{"efg_cantilever_model_error",
            {"nodes_x", "nodes_y", "tip_efg [m]", "tip_2d_exact [m]", "tip_euler_bernoulli [m]",
             "efg_vs_2d", "efg_vs_eb", "wall_time [s]"},
            {}};
    std::vector<std::pair<int, int>> grids = {{11, 3}, {21, 5}, {41, 9}, {81, 17}};
    if (options.quick) grids.pop_back();
    for (auto [nx, ny] : grids) {
        CantileverEfgParameters p = base;
        p.nodes_x = nx;
        p.nodes_y = ny;
        const CantileverEfgResult r = solve_timoshenko_cantilever(p);
        t.add_row({(long long)nx, (long long)ny, r.tip_deflection, r.exact_tip_deflection, w_eb,
                   r.tip_deflection / r.exact_tip_deflection - 1.0, r.tip_deflection / w_eb - 1.0,
                   r.wall_seconds});
    }
    const auto d2 = t.column("efg_vs_2d"), deb = t.column("efg_vs_eb");
    bool decreasing = true;
    for (std::size_t i = 1; i < d2.size(); ++i)
        decreasing = decreasing && std::abs(d2[i]) < std::abs(d2[i - 1]);
    st.check("EFG converges to the 2D exact tip deflection (decreasing, finest within 0.5 %)",
             decreasing && std::abs(d2.back()) < 5e-3,
             "finest |EFG/2D - 1| = " + fmt_digits(std::abs(d2.back())));
    st.check("EFG vs Euler-Bernoulli tends to the shear-deformation model error 2.75 %",
             std::abs(deb.back() - model) < 5e-3,
             "finest EFG/EB - 1 = " + fmt_digits(deb.back()) + ", model term " + fmt_digits(model));
    st.tables.push_back(t);
    st.discussion = "Model error (2D exact vs Euler-Bernoulli) " + fmt_digits(100 * model, 3) +
                    " %; the finest EFG grid is " + fmt_digits(100 * d2.back(), 3) +
                    " % from the 2D solution.";
    return st;
}

} // namespace demefg::cases
