// Stability of the central-difference (leapfrog) recurrence on one damped oscillator.
//
// x'' + 2 zeta omega x' + omega^2 x = 0 advanced by
//   x^{n+1} - 2 x^n + x^{n-1} = dt^2 a^n,  a^n = -omega^2 x^n - 2 zeta omega v,
// with Omega = omega dt and the dashpot velocity v either
//   lagged:        v = v^{n-1/2} = (x^n - x^{n-1}) / dt, or
//   time-centred:  v = (x^{n+1} - x^{n-1}) / (2 dt).
// Putting x^n = z^n gives the characteristic polynomial a2 z^2 + a1 z + a0:
//   lagged:        z^2 + (Omega^2 + 2 zeta Omega - 2) z + (1 - 2 zeta Omega),
//   time-centred:  (1 + zeta Omega) z^2 + (Omega^2 - 2) z + (1 - zeta Omega).
// Jury conditions for a2 > 0 (both roots inside the unit circle): p(1) > 0, p(-1) > 0,
// |a0| < a2.
//   p(1) = Omega^2 > 0 for both schemes.
//   lagged: p(-1) = 4 - 4 zeta Omega - Omega^2 > 0  <=>  Omega < 2 (sqrt(1 + zeta^2) - zeta);
//     |1 - 2 zeta Omega| < 1  <=>  zeta Omega < 1, implied by the first since
//     2 zeta (sqrt(1 + zeta^2) - zeta) = 2 zeta / (sqrt(1 + zeta^2) + zeta) < 1.
//   time-centred: p(-1) = 4 - Omega^2 > 0  <=>  Omega < 2; |1 - zeta Omega| < 1 + zeta Omega
//     holds for every zeta Omega > 0.
// For zeta = 0 both reduce to z^2 + (Omega^2 - 2) z + 1 with |a0| = a2: the roots lie on the
// unit circle for Omega < 2 (neutral stability, spectral radius exactly 1).
#include "oracles/integrators/central_difference_stability.hpp"

#include "oracles/common/argument_checks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace demefg::oracle {
namespace {

using detail::require;
using detail::require_non_negative;
using detail::require_positive;

constexpr double undamped_limit = 2.0; // omega dt < 2 for the undamped leapfrog

struct Quadratic {
    double a2, a1, a0; ///< a2 z^2 + a1 z + a0
};

void require_velocity(DampingVelocity velocity) {
    require(velocity == DampingVelocity::lagged || velocity == DampingVelocity::time_centred,
            "velocity", static_cast<double>(velocity), "{lagged, time_centred}");
}

Quadratic characteristic_polynomial(double omega_dt, double zeta, DampingVelocity velocity) {
    const double damping = zeta * omega_dt;
    if (velocity == DampingVelocity::lagged) {
        return {1.0, omega_dt * omega_dt + 2.0 * damping - 2.0, 1.0 - 2.0 * damping};
    }
    return {1.0 + damping, omega_dt * omega_dt - 2.0, 1.0 - damping};
}

/// max |z| over the roots of a2 z^2 + a1 z + a0 (a2 > 0).
double largest_root_modulus(const Quadratic& p) {
    const double discriminant = p.a1 * p.a1 - 4.0 * p.a2 * p.a0;
    if (discriminant < 0.0) {
        return std::sqrt(p.a0 / p.a2); // complex pair: |z|^2 = z z* = a0 / a2
    }
    // real roots without cancellation: q = -(a1 + sign(a1) sqrt(D))/2, z = q/a2 and a0/q
    const double q = -0.5 * (p.a1 + std::copysign(std::sqrt(discriminant), p.a1));
    if (q == 0.0) return 0.0; // a1 = 0 and D = 0, so a0 = 0: a double root at zero
    return std::max(std::abs(q / p.a2), std::abs(p.a0 / q));
}

} // namespace

double central_difference_critical_step(double natural_frequency, double damping_ratio,
                                        DampingVelocity velocity) {
    require_positive("natural_frequency", natural_frequency);
    require_non_negative("damping_ratio", damping_ratio);
    require_velocity(velocity);
    if (velocity == DampingVelocity::time_centred) {
        return undamped_limit / natural_frequency; // p(-1) = 4 - Omega^2 > 0
    }
    // p(-1) = 4 - 4 zeta Omega - Omega^2 > 0: Omega < 2 (sqrt(1+zeta^2) - zeta), written as
    // 2 / (sqrt(1+zeta^2) + zeta) to avoid cancellation for large zeta
    return undamped_limit / (natural_frequency * (std::hypot(1.0, damping_ratio) + damping_ratio));
}

double central_difference_spectral_radius(double omega_dt, double damping_ratio,
                                          DampingVelocity velocity) {
    require_non_negative("omega_dt", omega_dt);
    require_non_negative("damping_ratio", damping_ratio);
    require_velocity(velocity);
    return largest_root_modulus(characteristic_polynomial(omega_dt, damping_ratio, velocity));
}

} // namespace demefg::oracle
