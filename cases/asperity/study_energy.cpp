// Asperity study 4, `asperity.energy`: energy transformation along the travel (thesis
// Fig. 5-10, eq. 5.39-5.41) for beta_n = 0.9, v0 = 1.0 m/s, and the ledger's balance error
// against dt. Oracle: conservation of energy (E_t = E_m + E_beta = const); the hard disc's
// dissipated energy beside the DEM's.
#include "cases/asperity/study_tools.hpp"
#include "cases/framework/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace demefg::cases {

using namespace asperity_tools;

Study asperity_energy(const StudyOptions&) {
    Study s;
    s.title = "Energy transformation along the travel (thesis Fig. 5-10)";
    s.question = "For beta_n = 0.9, v0 = 1.0 m/s: how do kinetic, potential, strain and dashpot "
                 "energy exchange along the travel (thesis eq. 5.39-5.41), and does the ledger "
                 "balance, E_t = E_m + E_beta = const?";
    s.oracle = "Conservation of energy: max |E_t(t) - E_t(0)| / E_k(0) over the run; the "
               "oracle's dissipated energy E_m(0) - E_m(rest) beside the DEM's.";
    s.acceptance = "Balance error <= 1e-3 at the default dt and falling with dt (order >= 0.8: "
                   "the ledger's kinetic energy and trapezoidal dashpot work are second order "
                   "between contacts, a contact switching on inside a step is first order).";
    Table t;
    t.name = "asperity_energy_balance";
    t.columns = {"dt [s]",
                 "energy_balance_error",
                 "energy_dissipated_dem [J/m]",
                 "energy_dissipated_oracle [J/m]",
                 "max_strain [J/m]",
                 "max_strain_after_0.5m [J/m]",
                 "dem_wall_s"};
    Table series;
    series.name = "asperity_energy_vs_distance";
    series.columns = {"distance [m]",     "kinetic [J/m]", "potential [J/m]", "strain [J/m]",
                      "mechanical [J/m]", "dashpot [J/m]", "total [J/m]"};
    const Settings fig_settings = {{"damping_ratio", 0.9}, {"initial_velocity", 1.0}};
    const AsperitySetup setup = asperity_setup(with(fig_settings));
    const AsperityMeasurement o = oracle_for(setup);
    std::vector<double> dts, errs;
    for (int k = 0; k < 2; ++k) {
        Settings st = fig_settings;
        st.push_back({"dt", setup.dt / double(1 << k)});
        const AsperitySetup sk = asperity_setup(with(st));
        const AsperityMeasurement d = dem(sk);
        double max_strain = 0, max_after = 0;
        const double x0 = d.samples.front().x;
        for (std::size_t i = 0; i < d.samples.size(); ++i) {
            max_strain = std::max(max_strain, d.strain[i]);
            if (d.samples[i].x - x0 > 0.5) max_after = std::max(max_after, d.strain[i]);
            if (k == 0 && i % 5 == 0) {
                const auto& smp = d.samples[i];
                const double e_m = smp.kinetic + smp.potential + d.strain[i];
                series.add_row({smp.x - x0, smp.kinetic, smp.potential, d.strain[i], e_m,
                                smp.dissipated, e_m + smp.dissipated});
            }
        }
        dts.push_back(sk.dt);
        errs.push_back(d.energy_balance_error);
        t.add_row({sk.dt, d.energy_balance_error, d.energy_dissipated, o.energy_dissipated,
                   max_strain, max_after, d.wall_seconds});
    }
    s.check("ledger balance error <= 1e-3 at the default dt", errs[0] <= 1e-3, fmt(errs[0]));
    const double order = std::log(errs[0] / errs[1]) / std::log(dts[0] / dts[1]);
    s.check("balance error falls with dt at order >= 0.8", order >= 0.8, "order " + fmt(order));
    Figure fig;
    fig.name = "asperity_energy_vs_distance";
    fig.title = "Energy transformation, beta_n = 0.9, v0 = 1.0 m/s (DEM)";
    fig.xlabel = "distance [m]";
    fig.ylabel = "energy [J/m]";
    for (const char* c : {"kinetic [J/m]", "potential [J/m]", "strain [J/m]", "mechanical [J/m]",
                          "dashpot [J/m]", "total [J/m]"})
        fig.curves.push_back({series.name, "distance [m]", c, c, "lines", "", ""});
    s.discussion = "Kinetic and potential energy exchange along each base disc; the dashpot "
                   "energy rises in steps at the base discs; the total stays constant to the "
                   "ledger's error. Strain energy: see max_strain_after_0.5m against max_strain "
                   "(the thesis: nearly zero after 0.5 m).";
    s.tables = {std::move(t), std::move(series)};
    s.figures = {fig};
    return s;
}

} // namespace demefg::cases
