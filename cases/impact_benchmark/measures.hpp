// The tangential measures of Chung & Ooi's tests 4-8 from the rebound state, one definition
// for the kernel, the ODE oracle and the rigid-body map (the frame of ImpactBenchmarkSetup:
// n = +z, t = +x, spins about +y; slip u = v1_t - v2_t - R1 omega1 - R2 omega2).
#pragma once

#include "cases/impact_benchmark/case.hpp"

#include <cmath>

namespace demefg::cases {

/// Fill m's tangential outputs from body 1's (v_t', omega') and body 2's (zero on a wall);
/// m.restitution must be set (the local rebound angle takes the normal separation speed).
inline void fill_tangential_measures(const ImpactBenchmarkSetup& s, ImpactBenchmarkMeasurement& m,
                                     double v1_t, double omega1, double v2_t, double omega2) {
    const double R2 = s.on_wall ? 0.0 : s.second.radius;
    const double slip = v1_t - v2_t - s.first.radius * omega1 - R2 * omega2;
    m.tangential_velocity = v1_t;
    m.spin = omega1;
    if (!s.on_wall) {
        m.second_tangential_velocity = v2_t;
        m.second_spin = omega2;
    }
    m.rebound_slip = slip;
    if (s.first.tangential_velocity != 0.0)
        m.tangential_restitution = v1_t / s.first.tangential_velocity;
    if (s.incident_slip != 0.0) m.contact_tangential_restitution = -slip / s.incident_slip;
    m.local_rebound_angle = std::atan2(slip, m.restitution * s.approach_speed);
}

} // namespace demefg::cases
