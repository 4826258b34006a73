// The one-contact ordinary differential equation, integrated with SUNDIALS CVODE to tight
// tolerance with root functions for the end of contact, the peak overlap and the peak force.
//
// Coordinates: delta = overlap [m] (> 0 in contact), delta_dot its rate (> 0 approaching).
//   m delta_ddot = m g - F(delta, delta_dot),  delta(0) = 0, delta_dot(0) = V,
// F = spring + dashpot, spring linear k delta or Hertz k_H delta^(3/2); dashpot
//   viscous (critical damping ratio): 2 zeta sqrt(m k_d) delta_dot, k_d = k (linear),
//     1.5 k_H delta^(1/2) (Hertz, tangent) or k_H delta^(1/2) (Hertz, secant);
//   stiffness-proportional (Cundall & Strack 1979): beta k_d delta_dot, beta in seconds.
// Tension policy: `full` ends the contact at delta = 0; `no_tension` clips F >= 0 and ends
// the contact where F reaches zero.
// gravity g [m/s^2] pushes the body into the contact (0 for the closed forms).
//
// The variable of integration (OdeEndVariable). The linear law is smooth in t and is
// integrated in t. The Hertz law is not smooth in t at the ends of contact, where
// delta ~ V t: delta^{3/2}, delta^{1/4} and delta^{1/2} have unbounded higher derivatives
// there, so CVODE's steps shrink toward the touch and the end. `smooth` integrates the ends in
// s = (delta/delta_0)^{1/4} (delta_0 the undamped, gravity-free peak overlap), in which every
// power of the law is an integer one and the solution a power series, by Taylor steps, and the
// peak, where delta_dot (and so ds/dt) vanishes, in t by CVODE (contact_ode_smooth.cpp).
// `time` keeps t throughout.
#pragma once

#include <stdexcept>

namespace demefg::oracle {

enum class OdeSpring { linear, hertz };
/// viscous: c = 2 zeta sqrt(m k_d) (delta^{1/4} on Hertz); stiffness_proportional: c = beta k_d;
/// constant: c [N s/m] given, the same at every overlap (LAMMPS's `velocity` damping on a Hertz
/// spring), integrated in t (the smooth variable's series assume a delta^{1/4} or delta^{1/2}
/// dashpot).
enum class OdeDashpot { none, viscous, stiffness_proportional, constant };
enum class OdeDashpotStiffness { tangent, secant };
enum class OdeTension { full, no_tension };
/// What the Hertz contact is integrated in: t throughout, or s = (delta/delta_0)^{1/4} near the
/// ends and t around the peak (see the header comment). The linear law always uses t.
enum class OdeEndVariable { time, smooth };

struct ContactOdeInput {
    OdeSpring spring = OdeSpring::linear;
    double stiffness = 0.0; ///< k [N/m] (linear) or k_H [N/m^1.5] (Hertz), > 0
    OdeDashpot dashpot = OdeDashpot::viscous;
    double damping = 0.0; ///< zeta (viscous, >= 0), beta [s] (stiffness-proportional), c [N s/m]
    OdeDashpotStiffness dashpot_stiffness = OdeDashpotStiffness::tangent;
    OdeTension tension = OdeTension::full;
    double mass = 0.0;         ///< m [kg] (effective mass m_c), > 0
    double impact_speed = 0.0; ///< V [m/s], > 0
    double gravity = 0.0;      ///< g [m/s^2], >= 0
    double relative_tolerance = 1e-12;
    OdeEndVariable end_variable = OdeEndVariable::smooth; ///< Hertz only
};

struct ContactOdeResult {
    double restitution_coefficient; ///< |delta_dot at end| / V
    double contact_duration;        ///< [s]
    double max_overlap;             ///< [m]
    double max_normal_force;        ///< [N], total (spring + dashpot, clipped if no_tension)
    double end_overlap;             ///< overlap at the end of contact [m] (0 for `full`)
    double end_speed;               ///< |delta_dot| at the end of contact [m/s]
    long steps;                     ///< CVODE internal steps taken (over all its runs)
    long series_steps;              ///< Taylor steps in s (OdeEndVariable::smooth, Hertz)
};

/// The body never leaves the base: it comes to rest in contact under gravity (a physical
/// outcome, not a failure of the integration).
class BodyAtRest : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Integrate one contact from touch to its end. Throws std::invalid_argument for bad input
/// and std::runtime_error naming the CVODE function that failed. If the body never leaves
/// (it comes to rest in contact under gravity) it throws BodyAtRest, saying why.
ContactOdeResult solve_contact_ode(const ContactOdeInput& input);

} // namespace demefg::oracle
