// EFG cantilever study `efg.cantilever.modal`: the first three bending frequencies of the
// thesis beam (§6.4.1, clamped at x = 0, consistent mass) under refinement, against beam
// theory; and the first frequency of a slender beam with a tip mass. Oracles: Euler-Bernoulli
// 1 + cos(bL) cosh(bL) = 0 and the Timoshenko beam frequency determinant with Cowper's kappa
// (oracles/cantilever_frequencies); the Euler-Bernoulli tip-mass frequency equation and
// Rayleigh's one-degree model (oracles/cantilever_tip_mass).
#include "cases/cantilever_efg/cantilever.hpp"
#include "cases/cantilever_efg/model.hpp"

#include "oracles/beam/cantilever_frequencies.hpp"
#include "oracles/beam/cantilever_tip_mass.hpp"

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

Study efg_cantilever_modal(const StudyOptions& options) {
    Study st;
    st.title = "Natural frequencies of the thesis beam vs beam theory";
    st.question = "Do the first three bending frequencies converge with the nodes, and how do "
                  "they compare with Euler-Bernoulli and Timoshenko beam theory?";
    st.oracle = "Euler-Bernoulli 1 + cos(bL) cosh(bL) = 0; Timoshenko beam frequency "
                "determinant with Cowper's kappa (oracles/cantilever_frequencies)";
    st.acceptance =
        "monotone decrease with refinement and shrinking distance to the finest grid; "
        "finest grid within 3 % of "
        "Timoshenko for modes 1-3 (2D plane stress vs a beam model at L/D = 5: the "
        "residual is model error, not discretisation); Euler-Bernoulli over-predicts "
        "by more than Timoshenko for every mode. Tip mass (L/D = 20, mu = M / (rho A L) "
        "= 0 ... 4): first frequency within 0.5 % of the Euler-Bernoulli tip-mass "
        "equation, and its drop omega(mu) / omega(0) within 0.3 %";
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

    // Tip mass M = mu rho A L at (L, 0), added to M as m Phi(x0)^T Phi(x0), on a slender beam
    // (L/D = 20) where Euler-Bernoulli's missing shear and rotary inertia cost ~0.1 % in mode 1.
    CantileverEfgParameters slender = base;
    slender.depth = 0.05;
    slender.nodes_x = 81;
    slender.nodes_y = 5;
    const oracle::BeamSection slender_section = beam_section(slender);
    const double beam_mass = slender.density * slender_section.area * slender.length; // [kg]
    Table tm{"efg_cantilever_tip_mass",
             {"mass_ratio", "tip_mass [kg]", "omega_1_efg [rad/s]", "omega_1_euler_bernoulli",
              "omega_1_rayleigh", "efg_vs_eb", "rayleigh_vs_eb", "drop_efg", "drop_eb",
              "wall_time [s]"},
             {}};
    double worst_tip = 0.0, worst_drop = 0.0, omega0_efg = 0.0, omega0_eb = 0.0;
    for (double mu : {0.0, 0.25, 1.0, 4.0}) {
        const auto t1 = Clock::now();
        CantileverEfgParameters p = slender;
        p.tip_mass = mu * beam_mass;
        const ClampedBeam beam(p);
        const efg::ModalResult modes = efg::modal_analysis(beam.model.stiffness, beam.mass, 4);
        double omega_efg = 0.0;
        for (int i = 0; i < modes.angular_frequencies.size(); ++i) {
            const Eigen::Vector2d tip =
                efg::displacement_at(beam.model.mls, modes.mode_shapes.col(i), {p.length, 0.0});
            if (std::abs(tip.y()) > std::abs(tip.x())) {
                omega_efg = modes.angular_frequencies(i);
                break;
            }
        }
        const double wall = seconds_since(t1);
        const double omega_eb =
            oracle::tip_mass_cantilever_frequencies(slender_section, p.tip_mass, 1)[0];
        const double omega_r = oracle::rayleigh_tip_mass_frequency(slender_section, p.tip_mass);
        if (mu == 0.0) {
            omega0_efg = omega_efg;
            omega0_eb = omega_eb;
        }
        const double drop_efg = omega_efg / omega0_efg, drop_eb = omega_eb / omega0_eb;
        worst_tip = std::max(worst_tip, std::abs(omega_efg / omega_eb - 1.0));
        worst_drop = std::max(worst_drop, std::abs(drop_efg / drop_eb - 1.0));
        tm.add_row({mu, p.tip_mass, omega_efg, omega_eb, omega_r, omega_efg / omega_eb - 1.0,
                    omega_r / omega_eb - 1.0, drop_efg, drop_eb, wall});
    }
    // Euler-Bernoulli omits shear and rotary inertia: for mode 1 of a bare cantilever the
    // frequency falls by ~(b_1 L)^2 (I / (A L^2)) (1 + E / (kappa G)) / 2 = 0.15 % at L/D = 20;
    // the 81 x 5 discretisation adds a few 0.1 % (the rows above): 0.5 % bounds both.
    st.check("with a tip mass (mu = 0 ... 4, L/D = 20) the first EFG frequency is within 0.5 % "
             "of the Euler-Bernoulli tip-mass frequency equation",
             worst_tip < 0.005, "worst |omega_efg / omega_eb - 1| = " + fmt_digits(worst_tip));
    // In the drop omega(mu) / omega(0) the discretisation error largely cancels, and Euler-
    // Bernoulli's model error shrinks from its bare-beam 0.15 % towards 0 as the tip mass takes
    // over the kinetic energy: the ratio carries <= 0.15 % of each, 0.3 % bounds them.
    st.check("the frequency drop omega(mu) / omega(0) caused by the tip mass matches Euler-"
             "Bernoulli within 0.3 %",
             worst_drop < 0.003, "worst relative difference " + fmt_digits(worst_drop));
    st.tables.push_back(tm);
    return st;
}

} // namespace demefg::cases
