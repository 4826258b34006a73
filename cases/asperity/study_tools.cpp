// Shared pieces of the asperity studies; see cases/asperity/study_tools.hpp.
#include "cases/asperity/study_tools.hpp"

#include "cases/framework/study.hpp"

#include <algorithm>
#include <cmath>

namespace demefg::cases {

namespace asperity_tools {

Parameters with(const Settings& settings) {
    return cases::with(asperity_parameters(), settings);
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

} // namespace demefg::cases
