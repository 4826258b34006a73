// EFG cantilever study `efg.cantilever.modal`: the first three bending frequencies of the
// thesis beam (§6.4.1, clamped at x = 0, consistent mass) under refinement, against beam
// theory. Oracles: Euler-Bernoulli 1 + cos(bL) cosh(bL) = 0 and the Timoshenko beam frequency
// determinant with Cowper's kappa (oracles/cantilever_frequencies).
#include "cantilever_efg_model.hpp"
#include "cantilever_efg_studies.hpp"

#include "cantilever_frequencies.hpp"

#include "efg/field.hpp"
#include "efg/modal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace demefg::cases {

using namespace efg_study;

Study cantilever_modal_study(const StudyOptions& options) {
    const auto t0 = Clock::now();
    Study st;
    st.id = "efg.cantilever.modal";
    st.title = "Natural frequencies of the thesis beam vs beam theory";
    st.question = "Do the first three bending frequencies converge with the nodes, and how do "
                  "they compare with Euler-Bernoulli and Timoshenko beam theory?";
    st.oracle = "Euler-Bernoulli 1 + cos(bL) cosh(bL) = 0; Timoshenko beam frequency "
                "determinant with Cowper's kappa (oracles/cantilever_frequencies)";
    st.acceptance = "monotone decrease with refinement and shrinking distance to the finest grid; "
                    "finest grid within 3 % of "
                    "Timoshenko for modes 1-3 (2D plane stress vs a beam model at L/D = 5: the "
                    "residual is model error, not discretisation); Euler-Bernoulli over-predicts "
                    "by more than Timoshenko for every mode";
    const CantileverEfgParameters base = thesis_beam();
    const oracle::BeamSection section = beam_section(base);
    const auto eb = oracle::euler_bernoulli_cantilever_frequencies(section, 3);
    const auto tim = oracle::timoshenko_cantilever_frequencies(section, 3);
    Table t{"efg_cantilever_modal",
            {"nodes_x", "nodes_y", "dofs", "mode", "omega_efg [rad/s]", "omega_timoshenko [rad/s]",
             "omega_euler_bernoulli [rad/s]", "efg_vs_timoshenko", "efg_vs_eb", "wall_time [s]"},
            {}};
    std::vector<std::pair<int, int>> grids = {{11, 3}, {16, 4},  {21, 5}, {31, 7},
                                              {41, 9}, {61, 13}, {81, 17}};
    if (options.quick) grids.pop_back();
    std::vector<std::array<double, 3>> found;
    for (auto [nx, ny] : grids) {
        const auto t1 = Clock::now();
        CantileverEfgParameters p = base;
        p.nodes_x = nx;
        p.nodes_y = ny;
        const ClampedBeam beam(p);
        const efg::ModalResult modes = efg::modal_analysis(beam.model.stiffness, beam.mass, 8);
        const double wall = seconds_since(t1);
        // Bending modes move the beam axis transversely: |u_y| > |u_x| at the tip centre. The
        // first axial mode (omega = pi/(2L) sqrt(E/rho) ~ 509 rad/s) falls between bending
        // modes 2 and 3 and is skipped.
        std::array<double, 3> bending{};
        int m = 0;
        for (int i = 0; i < modes.angular_frequencies.size() && m < 3; ++i) {
            const Eigen::Vector2d tip =
                efg::displacement_at(beam.model.mls, modes.mode_shapes.col(i), {p.length, 0.0});
            if (std::abs(tip.y()) > std::abs(tip.x())) bending[m++] = modes.angular_frequencies(i);
        }
        if (m < 3) throw std::runtime_error("modal study: fewer than 3 bending modes among 8");
        found.push_back(bending);
        for (int k = 0; k < 3; ++k)
            t.add_row({(long long)nx, (long long)ny, (long long)(2 * nx * ny), (long long)(k + 1),
                       bending[k], tim[k], eb[k], bending[k] / tim[k] - 1.0,
                       bending[k] / eb[k] - 1.0, wall});
    }
    // The grids are not nested (EFG spaces never are) and the refinement ratios alternate
    // between 1.5 and 1.33, so successive differences are not comparable; the checks are
    // monotone decrease (Rayleigh-Ritz behaviour of a Galerkin method with consistent mass)
    // and a shrinking distance to the finest grid.
    bool converging = true;
    for (int k = 0; k < 3; ++k)
        for (std::size_t g = 1; g < found.size(); ++g) {
            converging = converging && found[g][k] < found[g - 1][k];
            if (g + 1 < found.size())
                converging = converging && std::abs(found[g][k] - found.back()[k]) <
                                               std::abs(found[g - 1][k] - found.back()[k]);
        }
    st.check("frequencies decrease monotonically with refinement towards a limit (modes 1-3)",
             converging, "see table efg_cantilever_modal");
    double worst = 0.0;
    bool eb_further = true;
    for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, std::abs(found.back()[k] / tim[k] - 1.0));
        eb_further = eb_further && std::abs(found.back()[k] / eb[k] - 1.0) >
                                       std::abs(found.back()[k] / tim[k] - 1.0);
    }
    st.check("finest-grid frequencies within 3 % of Timoshenko beam theory", worst < 0.03,
             "worst |omega_efg / omega_T - 1| = " + fmt_digits(worst));
    st.check("Euler-Bernoulli is further from the 2D model than Timoshenko for every mode",
             eb_further, "EB omits shear and rotary inertia (L/D = 5)");
    st.tables.push_back(t);
    st.wall_seconds = seconds_since(t0);
    return st;
}

} // namespace demefg::cases
