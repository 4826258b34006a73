// The error model of the kernel's restitution coefficient, in one place for the case (its
// per-run error estimate and warning) and the studies (their acceptance bands): with the
// dashpot seeing the lagged half-step velocity the error of e is first order in omega dt,
// zeta omega dt on the approach and on the rebound, plus the second-order sampling of the
// spring at the touch and the end of contact.
#pragma once

#include <cmath>
#include <numbers>

namespace demefg::cases {

/// Hertz's elastic contact duration in units of delta_max / V: t_c = 2 integral_0^1 dx /
/// sqrt(1 - x^(5/2)) delta_max / V = 2 sqrt(pi) Gamma(7/5) / Gamma(9/10) delta_max / V
/// = 2.943275 delta_max / V, in closed form (oracles/contact/restitution_closed_form.cpp
/// computes the same integral by quadrature for the Hertz impact oracle).
inline double hertz_duration_factor() {
    return 2.0 * std::sqrt(std::numbers::pi) * std::tgamma(1.4) / std::tgamma(0.9);
}

/// omega dt per unit dt_fraction: pi for the linear spring (dt = f pi sqrt(m/k)); for Hertz
/// the tangent frequency at the elastic peak overlap, sqrt(1.5 k_H delta_max^(1/2) / m) =
/// sqrt(15/8) V / delta_max (from (1/2) m V^2 = (2/5) k_H delta_max^(5/2)), times the Hertz
/// duration hertz_duration_factor() delta_max / V: sqrt(15/8) * 2.943275 = 4.0302.
inline double omega_dt_per_fraction(bool hertz) {
    return hertz ? std::sqrt(15.0 / 8.0) * hertz_duration_factor() : std::numbers::pi;
}

/// Error bound of the restitution coefficient at dt_fraction f: the lagged dashpot (a
/// first-order term zeta omega dt on both the approach and the rebound, e + 1) and the
/// sampling of the spring at the touch and the end of contact ((omega dt)^2).
inline double restitution_error_bound(double zeta, double e, double f, bool hertz) {
    const double w = omega_dt_per_fraction(hertz) * f;
    return zeta * w * (1.0 + e) + w * w;
}

/// The tolerance above which a run warns: an error bound of e, or an energy-balance error of
/// the ledger (relative to the impact energy), above 0.01.
inline constexpr double restitution_warning_tolerance = 0.01;

} // namespace demefg::cases
