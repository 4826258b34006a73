// EFG study `efg.patch_test`: is a linear displacement field reproduced, how closely, and
// why not exactly (Gauss quadrature of the rational MLS functions, the variationally
// inconsistent penalty)? Thesis: the 4 x 4 Gauss rule of §6.2-6.3 and the penalty
// alpha = 1e5 E; Nitsche's method beside it. Oracle: the linear field u = a + B x itself (constant
// stress, no body force).
#include "cases/cantilever_efg/cantilever.hpp"
#include "cases/cantilever_efg/model.hpp"

#include "efg/assembly.hpp"
#include "efg/field.hpp"
#include "efg/material.hpp"
#include "efg/nitsche.hpp"
#include "efg/penalty.hpp"
#include "efg/static_solver.hpp"

#include <algorithm>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace demefg::cases {

using namespace efg_study;

Study efg_patch_test(const StudyOptions&) {
    Study st;
    st.title = "EFG patch test: a linear displacement field";
    st.question = "Is a linear displacement field reproduced, how closely, and why not exactly?";
    st.oracle = "the linear field u = a + B x itself (constant stress, no body force)";
    st.acceptance = "max |u^h - u| / max |u| below 1e-4 with the 4 x 4 rule, falling with the "
                    "quadrature order and (once quadrature is accurate) with the penalty; never "
                    "zero: the penalty method is variationally inconsistent (boundary error ~ "
                    "traction / alpha) and Gauss quadrature does not integrate the rational MLS "
                    "functions exactly. Nitsche (consistent) leaves the quadrature error alone: "
                    "it must fall with the order";
    // u_x = 1e-3 (1 + 2x + y), u_y = 1e-3 (-1 + 0.5x - 0.6y) on [0, 2] x [0, 1] [m];
    // fixed (penalty, exact values) at x = 0, exact tractions sigma n on the other edges.
    const auto exact = [](const Eigen::Vector2d& x) {
        return Eigen::Vector2d(1e-3 * (1.0 + 2.0 * x.x() + x.y()),
                               1e-3 * (-1.0 + 0.5 * x.x() - 0.6 * x.y()));
    };
    const Eigen::Vector3d strain(2e-3, -0.6e-3, 1e-3 + 0.5e-3);
    Table t{"efg_patch_test",
            {"nodes", "gauss_order", "enforcement", "factor", "max_error", "wall_time [s]"},
            {}};
    // Penalty alpha = factor E [Pa/m]; Nitsche beta = factor E / h [Pa/m], h = 0.25 m.
    const std::pair<std::string, double> methods[] = {
        {"penalty", 1e5}, {"penalty", 1e8}, {"nitsche", 100.0}};
    for (bool perturbed : {false, true})
        for (int g : {2, 4, 8})
            for (const auto& [method, factor] : methods) {
                const auto t1 = Clock::now();
                const efg::Rectangle domain{0.0, 2.0, 0.0, 1.0};
                std::vector<Eigen::Vector2d> pos;
                std::mt19937 rng(7);
                std::uniform_real_distribution<double> shift(-0.05, 0.05); // 0.2 of the spacing
                for (int j = 0; j <= 4; ++j)
                    for (int i = 0; i <= 8; ++i) {
                        Eigen::Vector2d x(0.25 * i, 0.25 * j);
                        if (perturbed && i > 0 && i < 8 && j > 0 && j < 4)
                            x += Eigen::Vector2d(shift(rng), shift(rng));
                        pos.push_back(x);
                    }
                const std::size_t n = pos.size();
                const efg::NodeSet nodes(std::move(pos), std::vector<double>(n, 0.5),
                                         std::vector<double>(n, 0.5));
                const efg::MlsApproximation mls(nodes);
                const efg::BlockPattern pattern(nodes);
                const efg::Elasticity mat{1e7, 0.3, 1.0, efg::PlaneCondition::plane_stress};
                const Eigen::Matrix3d D = efg::elasticity_matrix(mat);
                const Eigen::Vector3d sigma = D * strain;
                const auto cells = efg::cell_quadrature(domain, 8, 4, g);
                const auto left = efg::segment_quadrature({0, 1}, {0, 0}, 4, g);
                efg::SparseMatrix k = efg::stiffness_matrix(mls, pattern, cells, D, 1.0);
                Eigen::VectorXd f;
                if (method == "penalty") {
                    const double alpha = factor * mat.youngs_modulus;
                    k += efg::penalty_matrix(mls, pattern, left, alpha, {}, 1.0);
                    f = efg::penalty_force_vector(mls, left, alpha, {}, exact, 1.0);
                } else {
                    const double beta = factor * mat.youngs_modulus / 0.25;
                    k += efg::nitsche_matrix(mls, pattern, left, D, beta, {}, 1.0);
                    f = efg::nitsche_force_vector(mls, left, D, beta, {}, exact, 1.0);
                }
                const auto traction = [&](const Eigen::Vector2d&, const Eigen::Vector2d& nrm) {
                    return Eigen::Vector2d(sigma(0) * nrm.x() + sigma(2) * nrm.y(),
                                           sigma(2) * nrm.x() + sigma(1) * nrm.y());
                };
                f += efg::traction_force_vector(mls, efg::segment_quadrature({0, 0}, {2, 0}, 8, g),
                                                traction, 1.0);
                f += efg::traction_force_vector(mls, efg::segment_quadrature({2, 0}, {2, 1}, 4, g),
                                                traction, 1.0);
                f += efg::traction_force_vector(mls, efg::segment_quadrature({2, 1}, {0, 1}, 8, g),
                                                traction, 1.0);
                const Eigen::VectorXd u = efg::StaticSolver(k).solve(f);
                double err = 0.0, scale = 0.0;
                for (const auto& q : efg::cell_quadrature(domain, 8, 4, 3)) {
                    err = std::max(
                        err,
                        (efg::displacement_at(mls, u, q.x) - exact(q.x)).cwiseAbs().maxCoeff());
                    scale = std::max(scale, exact(q.x).cwiseAbs().maxCoeff());
                }
                t.add_row({std::string(perturbed ? "perturbed" : "regular"), (long long)g, method,
                           factor, err / scale, seconds_since(t1)});
            }
    // Rows: for each layout, gauss 2, 4, 8, each with penalty 1e5, penalty 1e8, Nitsche.
    const auto e = t.column("max_error");
    const auto at = [&](std::size_t layout, std::size_t gauss, std::size_t method) {
        return e[9 * layout + 3 * gauss + method];
    };
    bool falls_with_order = true, falls_with_penalty = true, thesis_rule = true;
    bool nitsche_falls = true;
    for (std::size_t layout = 0; layout < 2; ++layout) {
        for (std::size_t m = 0; m < 2; ++m)
            falls_with_order = falls_with_order && at(layout, 1, m) < at(layout, 0, m) &&
                               at(layout, 2, m) < at(layout, 1, m);
        falls_with_penalty = falls_with_penalty && at(layout, 2, 1) <= at(layout, 2, 0);
        thesis_rule = thesis_rule && at(layout, 1, 0) < 1e-4 && at(layout, 1, 1) < 1e-4;
        nitsche_falls = nitsche_falls && at(layout, 1, 2) < at(layout, 0, 2) &&
                        at(layout, 2, 2) < at(layout, 1, 2);
    }
    st.check("the penalty patch error falls with the quadrature order (2 -> 4 -> 8 points per "
             "axis)",
             falls_with_order, "quadrature of the rational MLS functions is never exact");
    st.check("with 8 points the patch error falls as the penalty grows (1e5 E -> 1e8 E)",
             falls_with_penalty,
             "the penalty method is variationally inconsistent: error ~ 1/alpha");
    st.check("with the thesis's 4 x 4 rule the linear field is reproduced to 1e-4 relative",
             thesis_rule,
             "max relative error with 4 points: " +
                 fmt_digits(std::max({at(0, 1, 0), at(0, 1, 1), at(1, 1, 0), at(1, 1, 1)})));
    st.check("Nitsche (consistent: no 1/beta term) leaves only the quadrature error, which falls "
             "with the order",
             nitsche_falls,
             "errors with 2, 4, 8 points (perturbed): " + fmt_digits(at(1, 0, 2)) + ", " +
                 fmt_digits(at(1, 1, 2)) + ", " + fmt_digits(at(1, 2, 2)));
    st.tables.push_back(t);
    return st;
}

} // namespace demefg::cases
