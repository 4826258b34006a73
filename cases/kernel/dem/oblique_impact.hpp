// One frictional impact, kernel and oracle: a sphere (D = 3) or disc (D = 2) strikes a rigid
// wall with normal speed V and tangential speed v_t (mu = 0.3, no gravity); what leaves the
// contact: normal restitution, tangential velocity and spin. The contact laws (ObliqueLaw):
//   hooke_linear_history: hooke k_n, linear_history k_t = (2/7) k_n, no damping;
//   hooke_viscous_dashpot: the same with a viscous normal dashpot (zeta = 0.2) and LAMMPS's
//     tangential dashpot eta_t = xgammat eta_n, xgammat = 0.5;
//   hertz_mindlin: hertz (PFC k_H from G = 50 MPa, nu = 0.3) with mindlin/force, no damping;
//   hertz_viscous_mindlin_dashpot: the same with a viscous normal dashpot (zeta = 0.1, on the
//     tangent stiffness) and the tangential dashpot xgammat = 0.5.
// The kernel (core/dem, touch at phase 1/2 of a step) and the oblique contact ODE of the same
// law (oracles/contact/oblique_contact_ode.hpp, the lever arm R - delta/2 the kernel uses).
// Used by the study dem.oblique_impact.
#pragma once

namespace demefg::cases {

struct ObliqueRebound {
    double restitution = 0;         ///< e = v_n' / V
    double tangential_velocity = 0; ///< v_t' [m/s]
    double spin = 0;                ///< omega' [rad/s] about n x t (the oracle's sense)
    double wall_seconds = 0;
};

enum class ObliqueLaw {
    hooke_linear_history,
    hooke_viscous_dashpot,
    hertz_mindlin,
    hertz_viscous_mindlin_dashpot
};

/// The law's name as the kernel spells its contact model (normal/damping/tangential).
const char* oblique_law_name(ObliqueLaw law);

/// The set-up: R = 5 mm, 2600 kg/m^3, V = 2.5 m/s; k_n = 1e5 N/m for the sphere (delta_max/R =
/// 0.058), G = 50 MPa for hertz (0.069), both scaled with the mass for the disc (per unit
/// thickness), so that discs and spheres have the same delta_max/R.
struct ObliqueImpact {
    int dimension = 3;
    double tangential_speed = 0; ///< v_t [m/s]
    ObliqueLaw law = ObliqueLaw::hooke_linear_history;
};
constexpr double oblique_radius = 5e-3;  ///< R [m]
constexpr double oblique_speed = 2.5;    ///< V [m/s]
constexpr double oblique_friction = 0.3; ///< mu [-]

/// The oracle's rebound (CVODE at rtol 1e-11).
ObliqueRebound oblique_rebound_oracle(const ObliqueImpact& impact);
/// The kernel's rebound at dt = T_c / steps_per_contact: T_c = pi sqrt(m/k_n) for hooke (with or
/// without the dashpot), the elastic Hertz contact duration 2.9432 delta_max / V for hertz.
ObliqueRebound oblique_rebound_kernel(const ObliqueImpact& impact, double steps_per_contact);

} // namespace demefg::cases
