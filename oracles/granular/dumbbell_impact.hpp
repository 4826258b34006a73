// Hard-contact (impulse) impact of a rigid 2D dumbbell on a rigid frictionless plane with
// Newton restitution. SI units, 2D (masses and inertia per unit thickness): m [kg], I [kg m^2],
// lengths [m], v [m/s], omega [rad/s], J [N s].
//
// The body: two discs of radius r whose centres are 2d apart, joined rigidly (d < r: the
// discs overlap). Its centre of mass X is the midpoint (the body is symmetric); its mass m and
// moment of inertia I about X are inputs (those of the union of the two discs, computed by
// whatever the caller trusts), so this oracle depends on no mass-property code. The axis from
// X to disc 1 makes the angle theta with the x axis: disc k's centre is X + s_k d a,
// a = (cos theta, sin theta), s_1 = +1, s_2 = -1. The plane has unit normal n (into the body's
// side) and is at rest; the disc whose centre lies lower along n touches it first (the other
// must be clear, which the caller checks through `other_disc_gap`).
//
// Derivation. The contact point P is the touching disc's lowest point: r_c = P - X
// = s d a - r n. The plane can only push along n (frictionless), so the impact is an impulse
// J n at P (J >= 0). Momentum and angular momentum about X change by
//     m (v' - v) = J n,        I (omega' - omega) = r_c x (J n) = J (r_c x n),
// with (a x b) = a_x b_y - a_y b_x the z component. The normal velocity of the body's point
// at P is u_n = (v + omega z x r_c) . n, and (z x r_c) . n = (-r_cy, r_cx) . n = r_c x n, so
//     u_n' = u_n + J (1/m + (r_c x n)^2 / I).
// Newton's law u_n' = -e u_n with the approach speed v_n = -u_n > 0 gives
//     J = (1 + e) v_n / (1/m + (r_c x n)^2 / I),
//     v' = v + (J/m) n,   omega' = omega + (J/I) (r_c x n).
// Consequences (the self-tests): the tangential momentum m v . t is unchanged (the impulse
// is normal); the angular momentum about the fixed point P, L_P = I omega + m (X - P) x v,
// is unchanged for any e (the impulse acts at P); the kinetic energy changes by
// -(1 - e^2) v_n^2 / (2 (1/m + (r_c x n)^2 / I)), so e = 1 conserves it.
//
// A compliant contact (a spring of stiffness k along n) reaches this limit as k grows: the
// contact lasts T_c ~ pi sqrt(m_eff / k) with m_eff = 1/(1/m + (r_c x n)^2/I), during which
// the body turns by O(omega T_c), changing the lever arm r_c x n by O(T_c); the post-impact
// state is then off by O(T_c) = O(k^{-1/2}).
#pragma once

#include <Eigen/Core>

namespace demefg::oracle {

struct Dumbbell {
    double mass = 0.0;                                  ///< m [kg] > 0 (per unit thickness)
    double inertia = 0.0;                               ///< I about the centre of mass [kg m^2] > 0
    double disc_radius = 0.0;                           ///< r [m] > 0
    double half_distance = 0.0;                         ///< d [m] >= 0: centres 2d apart
    double angle = 0.0;                                 ///< theta [rad]: direction from X to disc 1
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero(); ///< v of the centre of mass [m/s]
    double angular_velocity = 0.0;                      ///< omega [rad/s]
};

struct DumbbellImpact {
    int touching_disc = 1;                                 ///< 1 or 2
    Eigen::Vector2d contact_arm = Eigen::Vector2d::Zero(); ///< r_c = P - X [m]
    double normal_speed = 0.0;                             ///< v_n > 0, approach speed at P [m/s]
    double impulse = 0.0;                                  ///< J [N s]
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();    ///< v' [m/s]
    double angular_velocity = 0.0;                         ///< omega' [rad/s]
    /// The other disc's gap to the plane at impact, (its centre - P) . n - r [m]: the single
    /// impact is the answer only if it is > 0 (and stays so after; the caller's check).
    double other_disc_gap = 0.0;
};

/// The impact of `body` on the plane with unit normal `normal` (normalised here) at the
/// instant the lower disc touches it, restitution e in [0, 1]. Throws std::invalid_argument
/// for m, I, r <= 0 or non-finite, d < 0, e outside [0, 1], a zero normal, non-finite
/// velocities, or v_n <= 0 (the contact point does not approach the plane).
DumbbellImpact dumbbell_impact(const Dumbbell& body, const Eigen::Vector2d& normal,
                               double restitution);

/// Kinetic energy (1/2) m v^2 + (1/2) I omega^2 [J].
double dumbbell_kinetic_energy(double mass, double inertia, const Eigen::Vector2d& velocity,
                               double angular_velocity);

} // namespace demefg::oracle
