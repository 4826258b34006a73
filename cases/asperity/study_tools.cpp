// Shared pieces of the asperity studies; see cases/asperity/study_tools.hpp. Also the list of the
// asperity studies in the order the report runs them (asperity_studies()).
#include "cases/asperity/study_tools.hpp"

#include "cases/asperity/studies.hpp"

#include <algorithm>
#include <cmath>

namespace demefg::cases {

namespace asperity_tools {

Parameters with(const Settings& settings) {
    Parameters p = asperity_parameters();
    for (const auto& [name, value] : settings)
        p.set(name, value);
    return p;
}

double sample_interval_for(double dt) {
    return dt * double(std::max(1L, std::lround(nominal_sample_interval / dt)));
}

TrajectoryError trajectory_error(const std::vector<oracle::AsperitySample>& a,
                                 const std::vector<oracle::AsperitySample>& b, double window) {
    TrajectoryError e;
    double sum = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        if (a[i].time > window * (1.0 + 1e-9)) break;
        sum += (a[i].vx - b[i].vx) * (a[i].vx - b[i].vx);
        e.max_dx = std::max(e.max_dx, std::abs(a[i].x - b[i].x));
        ++e.samples;
    }
    e.rms_vx = e.samples ? std::sqrt(sum / e.samples) : 0.0;
    return e;
}

AsperityMeasurement dem(const AsperitySetup& s, double end_time) {
    AsperityDemControls ctl;
    ctl.sample_interval = sample_interval_for(s.dt);
    ctl.end_time = end_time;
    return run_asperity_dem(s, ctl);
}

AsperityMeasurement oracle_for(const AsperitySetup& s, double chatter, double rtol) {
    return run_asperity_oracle(s, sample_interval_for(s.dt), chatter, rtol);
}

} // namespace asperity_tools

std::vector<StudyInfo> asperity_studies() {
    // Fast ones first (wall times on one core, Release: 0.3 to 1.1 s each).
    return {
        {"asperity.fig_5_7", "v_x against distance, DEM vs hard disc (Fig. 5-7)", asperity_fig_5_7},
        {"asperity.energy", "energy transformation and ledger balance (Fig. 5-10)",
         asperity_energy},
        {"asperity.reference_numerics", "oracle tolerance, chatter threshold, stepped algorithm",
         asperity_reference_numerics},
        {"asperity.thesis_comparison", "the thesis's statements beside ours",
         asperity_thesis_comparison},
        {"asperity.damping", "collisions and losses per base disc vs beta_n (Fig. 5-8, 5-9)",
         asperity_damping},
        {"asperity.restitution_mapping", "Kawaguchi or Hertz e for the hard disc",
         asperity_restitution_mapping},
        {"asperity.overlap_convergence", "DEM -> hard disc as G grows; dt convergence",
         asperity_overlap_convergence},
    };
}

} // namespace demefg::cases
