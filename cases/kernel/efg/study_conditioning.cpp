// EFG study `efg.conditioning`: moment-matrix conditioning against the distance of the model
// from the origin, for the moment-matrix and orthogonal bases in raw and shifted-scaled
// coordinates: does the orthogonal basis prevent the ill-conditioning the thesis attributes to
// the moment matrix (§6.2.1)? Oracle: consistency itself (|sum phi - 1| and
// |sum phi_I (x_I - x)| / h vanish) and the (X / h)^4 growth of cond(A_raw).
#include "cases/cantilever_efg/cantilever.hpp"
#include "cases/cantilever_efg/model.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace demefg::cases {

using namespace efg_study;

Study efg_conditioning(const StudyOptions&) {
    Study st;
    st.title = "Moment-matrix conditioning vs distance of the model from the origin";
    st.question = "Does the orthogonal basis prevent the ill-conditioning the thesis attributes "
                  "to the moment matrix (§6.2.1), and what does the shifted-scaled basis do?";
    st.oracle = "consistency itself: |sum phi - 1| and |sum phi_I (x_I - x)| / h must vanish; "
                "cond(A_raw) grows as (X / h)^4 for a model at distance X (A = M A_s M^T with "
                "cond(M) ~ X^2 / h^2 ... / h)";
    st.acceptance = "shifted-scaled basis: condition number independent of X (spread < 1e-6) "
                    "and consistency error < 1e-9 at every X; raw moment matrix: condition "
                    "growth order in X within [3.5, 4.5]";
    Table t{
        "efg_conditioning", {"offset [m]", "basis", "condition_number", "consistency_error"}, {}};
    const double h = 0.25;
    std::vector<double> offsets;
    for (int e = 0; e <= 6; ++e)
        offsets.push_back(std::pow(10.0, e));
    struct Variant {
        std::string name;
        efg::MlsOptions options;
    };
    const std::vector<Variant> variants = {
        {"moment_raw", {efg::MlsFormulation::moment_matrix, efg::BasisCoordinates::raw}},
        {"moment_shifted_scaled",
         {efg::MlsFormulation::moment_matrix, efg::BasisCoordinates::shifted_scaled}},
        {"orthogonal_raw", {efg::MlsFormulation::orthogonal_basis, efg::BasisCoordinates::raw}},
        {"orthogonal_shifted_scaled",
         {efg::MlsFormulation::orthogonal_basis, efg::BasisCoordinates::shifted_scaled}}};
    std::vector<double> cond_raw, cond_scaled, err_scaled;
    for (double X : offsets) {
        std::vector<Eigen::Vector2d> pos;
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i)
                pos.emplace_back(X + i * h, X + j * h);
        const efg::NodeSet nodes(pos, std::vector<double>(25, 2.0 * h),
                                 std::vector<double>(25, 2.0 * h));
        for (const Variant& v : variants) {
            const efg::MlsApproximation mls(nodes, v.options);
            double cond = 0.0, err = 0.0;
            for (double fx : {0.13, 0.5, 0.91})
                for (double fy : {0.07, 0.44, 0.83}) {
                    const Eigen::Vector2d x(X + 4 * h * fx, X + 4 * h * fy);
                    const efg::ShapeValues s = mls.evaluate(x);
                    double sum = 0.0;
                    Eigen::Vector2d lin = Eigen::Vector2d::Zero();
                    for (int a = 0; a < s.size(); ++a) {
                        sum += s.phi[a];
                        lin += s.phi[a] * (nodes.position(s.nodes[a]) - x); // exact differences
                    }
                    cond = std::max(cond, s.condition_number);
                    err = std::max({err, std::abs(sum - 1.0), lin.cwiseAbs().maxCoeff() / h});
                }
            t.add_row({X, v.name, cond, err});
            if (v.name == "moment_raw") cond_raw.push_back(cond);
            if (v.name == "moment_shifted_scaled") {
                cond_scaled.push_back(cond);
                err_scaled.push_back(err);
            }
        }
    }
    const double spread = *std::max_element(cond_scaled.begin(), cond_scaled.end()) /
                              *std::min_element(cond_scaled.begin(), cond_scaled.end()) -
                          1.0;
    const double worst = *std::max_element(err_scaled.begin(), err_scaled.end());
    // Fit the growth over the far offsets (X >= 100 h), where (X/h)^4 dominates.
    const std::vector<double> far_x(offsets.begin() + 2, offsets.end()),
        far_c(cond_raw.begin() + 2, cond_raw.end());
    const double growth = observed_order(far_x, far_c);
    st.check("shifted-scaled condition number does not depend on the offset", spread < 1e-6,
             "relative spread " + fmt_digits(spread));
    st.check("shifted-scaled basis stays consistent to 1e-9 at every offset", worst < 1e-9,
             "worst consistency error " + fmt_digits(worst));
    st.check("raw moment-matrix condition number grows as X^4 (order in [3.5, 4.5])",
             growth >= 3.5 && growth <= 4.5, "observed order " + fmt_digits(growth));
    st.tables.push_back(t);
    Figure f = log_log("efg_conditioning", "Moment-matrix condition number vs model offset",
                       "offset [m]", "condition number");
    for (const Variant& v : variants)
        f.curves.push_back(
            curve(t.name, "offset [m]", "condition_number", v.name, "basis", v.name));
    st.figures.push_back(f);
    Figure g = log_log("efg_conditioning_consistency", "Consistency error vs model offset",
                       "offset [m]", "consistency error");
    for (const Variant& v : variants)
        g.curves.push_back(
            curve(t.name, "offset [m]", "consistency_error", v.name, "basis", v.name));
    st.figures.push_back(g);
    return st;
}

} // namespace demefg::cases
