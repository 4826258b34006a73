// Shared pieces of the asperity studies (cases/asperity/study_*.cpp, registered in
// cases/studies.cmake): parameter sets in the user's own names, DEM and hard-disc oracle
// runs sampled at the same instants, and the sample-by-sample trajectory error. Every number a
// check asserts is computed from a kernel run and an independent reference (event-driven
// CVODE oracle, or the thesis's stepped algorithm); none is copied from a kernel output.
#pragma once

#include "cases/asperity/case.hpp"
#include "cases/framework/parameters.hpp"
#include "cases/framework/settings.hpp"
#include "cases/framework/study.hpp"

#include <string>
#include <utility>
#include <vector>

namespace demefg::cases::asperity_tools {

/// The case's parameters with the given NAME=VALUE settings applied (validated as from the
/// command line).
Parameters with(const Settings& settings);

/// The DEM sample interval: a whole number of steps close to 10 ms; the oracle samples at the
/// same instants, so trajectories are compared sample by sample.
constexpr double nominal_sample_interval = 0.01; // [s]

/// A whole number of steps dt close to nominal_sample_interval [s].
double sample_interval_for(double dt);

struct TrajectoryError {
    double rms_vx = 0; ///< RMS of vx_a - vx_b over the window [m/s]
    double max_dx = 0; ///< max |x_a - x_b| over the window [m]
    int samples = 0;
};

/// Sample-by-sample difference over t <= window (both sampled at the same instants).
TrajectoryError trajectory_error(const std::vector<oracle::AsperitySample>& a,
                                 const std::vector<oracle::AsperitySample>& b, double window);

/// The DEM run of a set-up, sampled at sample_interval_for(dt), up to end_time (0: to rest).
AsperityMeasurement dem(const AsperitySetup& s, double end_time = 0.0);

/// The hard-disc oracle of a set-up, sampled at the DEM's instants.
/// The studies' oracle tolerance (CVODE rtol). The oracle counts a support as touching within
/// 100 rtol R (oracles/asperity/event_driven.cpp): the position slack of its contacts.
constexpr double oracle_rtol = 1e-10;
constexpr double oracle_touch_slack = 100.0 * oracle_rtol; // [per unit R = r + r_j]

AsperityMeasurement oracle_for(const AsperitySetup& s, double chatter = 1e-5,
                               double rtol = oracle_rtol);

/// One surface of a sweep: its set-up and the two engines' travels on it.
struct SurfaceRun {
    AsperitySetup setup;
    AsperityMeasurement dem, oracle;
};

/// The window used for trajectory errors: 1 s covers the first five base discs at 0.5 m/s,
/// before the DEM's and the oracle's rest valleys part (study 1 shows where they do).
constexpr double trajectory_window = 1.0; // [s]

} // namespace demefg::cases::asperity_tools
