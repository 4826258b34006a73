// EFG cantilever study `efg.cantilever.h_convergence`: L2 and energy-norm errors under
// uniform node refinement (observed orders, theory 2 and 1 for the linear basis), their
// sensitivity to d_max and to the quadrature order, and the work-precision of the solve.
// Thesis: the EFG kernel of §6.2-6.3 on the standard EFG benchmark (L = 48, D = 12).
// Oracle: Timoshenko & Goodier (1970) plane-stress cantilever with parabolic end shear
// (DESIGN §9, oracles/cantilever_timoshenko), exact displacements imposed by penalty at x = 0.
#include "cantilever_efg_model.hpp"
#include "cantilever_efg_studies.hpp"

#include <cmath>
#include <vector>

namespace demefg::cases {

using namespace efg_study;

Study cantilever_h_convergence_study(const StudyOptions& options) {
    const auto t0 = Clock::now();
    Study st;
    st.id = "efg.cantilever.h_convergence";
    st.title = "EFG h-convergence on the Timoshenko & Goodier cantilever";
    st.question = "Do the L2 displacement and energy-norm errors fall as h^2 and h^1 under "
                  "uniform node refinement, and how sensitive are they to d_max and the "
                  "quadrature order?";
    st.oracle = "Timoshenko & Goodier (1970) plane-stress cantilever with parabolic end shear "
                "(DESIGN §9), exact displacements imposed by penalty at x = 0";
    st.acceptance = "least-squares observed order of the L2 error >= 1.7 and of the energy error "
                    ">= 0.8 (asymptotic 2 and 1 for a linear basis, less 0.3 / 0.2 for the "
                    "pre-asymptotic coarse grids). Faster rates are reported, not asserted: at the "
                    "thesis penalty 1e5 E the error is dominated by the over-constrained penalty "
                    "at the root (see the penalty study), which decays faster than h^2 / h";
    Table t{"efg_cantilever_h_convergence",
            {"nodes_x", "nodes_y", "h [m]", "dofs", "l2_error", "energy_error", "max_stress_error",
             "tip_deflection_error", "condition_number", "wall_time [s]"},
            {}};
    std::vector<int> k_list = {2, 3, 4, 6, 8, 12};
    if (options.quick) k_list.pop_back();
    for (int k : k_list) {
        CantileverEfgParameters p;
        p.nodes_x = 4 * k + 1;
        p.nodes_y = k + 1;
        const CantileverEfgResult r = solve_timoshenko_cantilever(p);
        t.add_row({(long long)p.nodes_x, (long long)p.nodes_y, p.length / (p.nodes_x - 1), r.dofs,
                   r.displacement_l2_error, r.energy_norm_error, r.max_stress_error,
                   std::abs(r.tip_deflection / r.exact_tip_deflection - 1.0), r.condition_number,
                   r.wall_seconds});
    }
    const double order_l2 = observed_order(t.column("h [m]"), t.column("l2_error"));
    const double order_e = observed_order(t.column("h [m]"), t.column("energy_error"));
    st.check("L2 displacement error converges at order >= 1.7 (theory 2)", order_l2 >= 1.7,
             "observed order " + fmt_digits(order_l2));
    st.check("energy-norm error converges at order >= 0.8 (theory 1)", order_e >= 0.8,
             "observed order " + fmt_digits(order_e));
    const auto l2 = t.column("l2_error");
    st.check("the finest grid's L2 error is below 1e-3 (h = 1 m on a 48 m beam: C h^2/L^2 with "
             "C = O(1))",
             l2.back() < 1e-3, "l2 error " + fmt_digits(l2.back()));
    st.tables.push_back(t);

    // Sensitivity to d_max and to the quadrature order on the 33 x 9 grid.
    Table s{"efg_cantilever_sensitivity",
            {"d_max", "gauss_order", "l2_error", "energy_error", "wall_time [s]"},
            {}};
    for (double d : {1.5, 2.0, 2.5, 3.0}) {
        CantileverEfgParameters p;
        p.d_max = d;
        const CantileverEfgResult r = solve_timoshenko_cantilever(p);
        s.add_row({d, (long long)p.gauss_order, r.displacement_l2_error, r.energy_norm_error,
                   r.wall_seconds});
    }
    for (int g : {2, 3, 6, 8}) {
        CantileverEfgParameters p;
        p.gauss_order = g;
        const CantileverEfgResult r = solve_timoshenko_cantilever(p);
        s.add_row(
            {p.d_max, (long long)g, r.displacement_l2_error, r.energy_norm_error, r.wall_seconds});
    }
    st.tables.push_back(s);

    Figure f = log_log("efg_cantilever_h_convergence", "EFG cantilever: error vs node spacing",
                       "h [m]", "relative error");
    f.curves.push_back(curve(t.name, "h [m]", "l2_error", "L2, slope " + fmt_digits(order_l2, 3)));
    f.curves.push_back(
        curve(t.name, "h [m]", "energy_error", "energy, slope " + fmt_digits(order_e, 3)));
    st.figures.push_back(f);
    Figure w = log_log("efg_cantilever_work_precision", "EFG cantilever: work-precision",
                       "wall time [s]", "relative error");
    w.curves.push_back(curve(t.name, "wall_time [s]", "l2_error", "L2"));
    w.curves.push_back(curve(t.name, "wall_time [s]", "energy_error", "energy"));
    st.figures.push_back(w);
    st.discussion = "Observed orders: L2 " + fmt_digits(order_l2, 3) + ", energy " +
                    fmt_digits(order_e, 3) + ".";
    st.wall_seconds = seconds_since(t0);
    return st;
}

} // namespace demefg::cases
