// EFG study `efg.point_load`: point loads by Dirac delta, f = Phi(x0)^T F, on the thesis
// beam's nodes (§6.4.1; the thesis loads the upper right corner), on and off the nodes.
// Oracle: statics: sum f_I = F and sum x_I x f_I = x0 x F (partition of unity and linear
// reproduction).
#include "cases/cantilever_efg/cantilever.hpp"
#include "cases/cantilever_efg/model.hpp"

#include "efg/point_load.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace demefg::cases {

using namespace efg_study;

Study efg_point_load(const StudyOptions&) {
    Study st;
    st.title = "Point loads by Dirac delta: Phi(x0)^T F";
    st.question = "Does the nodal force vector of a point load sum to F and reproduce its moment, "
                  "on and off the nodes?";
    st.oracle = "statics: sum f_I = F, sum x_I x f_I = x0 x F (partition of unity, linear "
                "reproduction)";
    st.acceptance = "force and moment residuals below 1e-12 relative (round-off of a sum of "
                    "O(10) terms after a well-conditioned 3 x 3 solve)";
    const CantileverEfgParameters p = thesis_beam();
    const efg::Rectangle domain{0.0, p.length, -p.depth / 2, p.depth / 2};
    const efg::NodeSet nodes = efg::regular_node_grid(domain, p.nodes_x, p.nodes_y, p.d_max);
    const efg::MlsApproximation mls(nodes);
    const Eigen::Vector2d force(30.0, -77.0); // [N]
    Table t{"efg_point_load",
            {"x0 [m]", "y0 [m]", "on_node", "nodes_loaded", "largest_share", "force_residual",
             "moment_residual"},
            {}};
    const std::vector<Eigen::Vector2d> points = {
        nodes.position(nodes.size() - 1), // upper right corner (the thesis's load point)
        nodes.position(p.nodes_x + 7),    // an interior node
        {0.5, p.depth / 2},               // upper edge, between nodes
        {0.731, -0.0377},                 // interior, off the nodes
        {p.length, 0.0}};                 // free end, mid-depth
    double worst = 0.0;
    for (const Eigen::Vector2d& x0 : points) {
        const Eigen::VectorXd f = efg::point_load_vector(mls, x0, force);
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        double moment = 0.0;
        int loaded = 0;
        double largest = 0.0;
        bool on_node = false;
        for (int I = 0; I < nodes.size(); ++I) {
            const Eigen::Vector2d fi = f.segment<2>(2 * I);
            sum += fi;
            moment += nodes.position(I).x() * fi.y() - nodes.position(I).y() * fi.x();
            if (fi.norm() > 0.0) ++loaded;
            largest = std::max(largest, fi.norm() / force.norm());
            on_node = on_node || (nodes.position(I) - x0).norm() < 1e-12;
        }
        const double m0 = x0.x() * force.y() - x0.y() * force.x();
        const double fr = (sum - force).norm() / force.norm();
        const double mr = std::abs(moment - m0) / (force.norm() * p.length);
        worst = std::max({worst, fr, mr});
        t.add_row({x0.x(), x0.y(), std::string(on_node ? "yes" : "no"), (long long)loaded, largest,
                   fr, mr});
    }
    st.check("Phi(x0)^T F sums to F and reproduces its moment at every point", worst < 1e-12,
             "worst relative residual " + fmt_digits(worst));
    st.tables.push_back(t);
    return st;
}

} // namespace demefg::cases
