// Closed-form restitution results for a single normal contact without gravity.
//
// Independent reference solutions: this header sees no kernel code. Every function takes
// SI quantities and validates its arguments (std::invalid_argument naming the argument,
// its value and the allowed range).
#pragma once

namespace demefg::oracle {

/// Linear spring-dashpot, `full` tension (the contact ends when the overlap returns to
/// zero): e = exp(-zeta*pi/sqrt(1-zeta^2)) (Kawaguchi et al. 1992; thesis eq. 4.1, whose
/// eq. 5.21/5.22 drop the minus sign). zeta in [0, 1); e is a velocity ratio.
double kawaguchi_restitution(double damping_ratio);

/// Inverse of kawaguchi_restitution in closed form: zeta = -ln e / sqrt(pi^2 + ln^2 e),
/// e in (0, 1].
double kawaguchi_damping_ratio(double restitution);

/// Contact duration of the linear `full` contact: t_c = pi / (omega0 sqrt(1 - zeta^2)),
/// omega0 = sqrt(k/m) [rad/s]. zeta in [0, 1).
double linear_full_contact_duration(double damping_ratio, double natural_frequency);

/// Linear spring-dashpot, `no_tension` (the contact ends when the total force
/// k*delta + c*delta_dot reaches zero): Schwager & Poeschel (2007),
/// e = exp(-zeta (pi - 2 asin zeta) / sqrt(1 - zeta^2)) for zeta < 1; the critical and
/// overdamped cases (zeta >= 1) from the same condition delta_ddot = 0, derived in the .cpp.
/// zeta >= 0.
double linear_no_tension_restitution(double damping_ratio);

/// Contact duration of the linear `no_tension` contact (time from touch to zero force).
double linear_no_tension_contact_duration(double damping_ratio, double natural_frequency);

/// Hertz impact theory (3D), elastic: effective modulus E* [Pa], effective radius R* [m],
/// effective mass m* [kg], approach speed V [m/s] (all > 0).
struct HertzImpact {
    double max_overlap;      ///< delta_max = (15 m* V^2 / (16 E* sqrt(R*)))^(2/5) [m]
    double max_force;        ///< F_max = (4/3) E* sqrt(R*) delta_max^(3/2) [N]
    double contact_duration; ///< t_c = 2.9432 delta_max / V [s] (computed by quadrature)
};
HertzImpact hertz_impact(double effective_modulus, double effective_radius, double effective_mass,
                         double impact_speed);

/// PFC Hertz stiffness k_H = 2 G sqrt(2 R~) / (3 (1 - nu)) [N/m^1.5], R~ the PFC radius
/// (2 R1 R2/(R1+R2) for two balls, the ball radius against a wall). nu in (-1, 0.5].
/// Written twice on purpose: the kernel has its own (core/dem/contact_parameters.hpp,
/// hertz_stiffness_pfc), and the oracles include nothing from core/.
double pfc_hertz_stiffness(double shear_modulus, double poisson_ratio, double pfc_radius);

/// Tsuji dashpot F_d = alpha sqrt(m k_H) delta^(1/4) delta_dot on a Hertz spring, contact
/// ending at delta = 0: Antypov & Elliott (2011), alpha = sqrt(5) (-ln e)/sqrt(pi^2 + ln^2 e).
double antypov_elliott_alpha(double restitution);
/// Inverse of antypov_elliott_alpha (closed form), alpha in [0, sqrt(5)).
double antypov_elliott_restitution(double tsuji_alpha);

/// Hertz spring + Tsuji dashpot with the `no_tension` policy (contact ends at zero force).
/// The substitution delta = A x^(4/5) of Antypov & Elliott (2011) maps the phase-plane
/// equation of Hertz + Tsuji exactly onto a linear oscillator with damping ratio
/// alpha/sqrt(5), and the zero-force condition onto the linear one's, so
/// e = linear_no_tension_restitution(alpha / sqrt(5)). alpha >= 0.
double hertz_no_tension_restitution(double tsuji_alpha);

} // namespace demefg::oracle
