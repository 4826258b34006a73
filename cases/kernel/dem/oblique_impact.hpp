// One frictional impact, kernel and oracle: a sphere (D = 3) or disc (D = 2) strikes a rigid
// wall with normal speed V and tangential speed v_t (hooke k_n, linear_history k_t = (2/7) k_n,
// mu = 0.3, no damping, no gravity); what leaves the contact: normal restitution, tangential
// velocity and spin. The kernel (core/dem, touch at phase 1/2 of a step) and the oblique
// contact ODE of the same law (oracles/contact/oblique_contact_ode.hpp, the lever arm
// R - delta/2 the kernel uses). Used by the study dem.oblique_impact.
#pragma once

namespace demefg::cases {

struct ObliqueRebound {
    double restitution = 0;         ///< e = v_n' / V
    double tangential_velocity = 0; ///< v_t' [m/s]
    double spin = 0;                ///< omega' [rad/s] about n x t (the oracle's sense)
    double wall_seconds = 0;
};

/// The set-up: R = 5 mm, 2600 kg/m^3, V = 2.5 m/s; k_n = 1e5 N/m for the sphere, scaled with
/// the mass for the disc (per unit thickness), so both have delta_max/R = 0.058.
struct ObliqueImpact {
    int dimension = 3;
    double tangential_speed = 0; ///< v_t [m/s]
};
constexpr double oblique_radius = 5e-3;  ///< R [m]
constexpr double oblique_speed = 2.5;    ///< V [m/s]
constexpr double oblique_friction = 0.3; ///< mu [-]

/// The oracle's rebound (CVODE at rtol 1e-11).
ObliqueRebound oblique_rebound_oracle(const ObliqueImpact& impact);
/// The kernel's rebound at dt = T_c / steps_per_contact, T_c = pi sqrt(m/k_n).
ObliqueRebound oblique_rebound_kernel(const ObliqueImpact& impact, double steps_per_contact);

} // namespace demefg::cases
