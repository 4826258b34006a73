// Stability limit of the central-difference (leapfrog) scheme on one damped oscillator
// x'' + 2 zeta omega x' + omega^2 x = 0.
#pragma once

namespace demefg::oracle {

enum class DampingVelocity {
    lagged,      ///< the dashpot sees v^{n-1/2}: limit omega dt < 2 (sqrt(1+zeta^2) - zeta)
    time_centred ///< the dashpot sees (v^{n-1/2} + v^{n+1/2})/2: limit omega dt < 2
};

/// The largest stable step [s] for natural frequency omega [rad/s] > 0 and zeta >= 0,
/// derived from the Jury conditions on the characteristic polynomial of the recurrence.
/// Written twice on purpose: the kernel's guard has its own closed form
/// (core/dem/stability.hpp, critical_time_step); dem_unit tests they agree.
double central_difference_critical_step(double natural_frequency, double damping_ratio,
                                        DampingVelocity velocity);

/// Spectral radius of the recurrence's amplification for given omega dt and zeta
/// (> 1 means the discrete oscillation grows).
double central_difference_spectral_radius(double omega_dt, double damping_ratio,
                                          DampingVelocity velocity);

} // namespace demefg::oracle
