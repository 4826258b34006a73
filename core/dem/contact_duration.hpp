// Estimates of the duration of one elastic contact, from which a run chooses its time step
// (dt = dt_fraction * duration). They are estimates for the kernel, written independently
// of the oracles, which compute the exact durations: the Hertz peak overlap and duration are
// written twice on purpose (oracles/contact/restitution_closed_form.hpp, hertz_impact, by
// quadrature), since the oracles include nothing from core/.
#pragma once

#include <cmath>

namespace demefg::dem {

/// Linear spring: half the undamped period, pi sqrt(m/k) [s].
inline double linear_contact_duration(double stiffness, double mass) {
    return M_PI * std::sqrt(mass / stiffness);
}

/// Peak overlap of an elastic Hertz impact at speed V: energy balance
/// (1/2) m V^2 = (2/5) k_H delta^(5/2) gives delta_max = (5 m V^2 / (4 k_H))^(2/5) [m].
inline double hertz_peak_overlap(double hertz_stiffness, double mass, double impact_speed) {
    return std::pow(5.0 * mass * impact_speed * impact_speed / (4.0 * hertz_stiffness), 0.4);
}

/// Elastic Hertz contact duration t_c = 2.9432 delta_max / V (Johnson 1985, §11.4: twice the
/// integral of d delta / sqrt(V^2 - (4 k_H / 5m) delta^(5/2)) from 0 to delta_max) [s].
inline double hertz_contact_duration(double hertz_stiffness, double mass, double impact_speed) {
    constexpr double duration_factor = 2.9432; // 2 * integral_0^1 dx / sqrt(1 - x^(5/2))
    return duration_factor * hertz_peak_overlap(hertz_stiffness, mass, impact_speed) / impact_speed;
}

} // namespace demefg::dem
