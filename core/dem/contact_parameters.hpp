// Contact parameters from material parameters: the mixing rules and PFC's stiffness forms,
// as named functions (never pasted constants). SI units throughout.
#pragma once

#include <cmath>
#include <limits>

namespace demefg::dem {

/// A rigid body's stiffness or mass: the series rule and the effective mass treat it as
/// infinite.
inline constexpr double rigid = std::numeric_limits<double>::infinity();

/// Series stiffness of two springs, 1/k = 1/k1 + 1/k2 (thesis eq. 2.5-2.7; PFC linear model
/// with per-body stiffnesses); a rigid partner leaves the other spring alone [N/m].
inline double series_stiffness(double k1, double k2) {
    if (std::isinf(k1)) return k2;
    if (std::isinf(k2)) return k1;
    return k1 * k2 / (k1 + k2);
}

/// Effective mass m_c = m1 m2/(m1 + m2) (thesis eq. 5.3); a fixed partner (infinite mass)
/// gives m_c = the other mass [kg].
inline double effective_mass(double m1, double m2) {
    if (std::isinf(m1)) return m2;
    if (std::isinf(m2)) return m1;
    return m1 * m2 / (m1 + m2);
}

/// PFC Hertz radius R~ = 2 R1 R2/(R1 + R2) for two balls; against a wall (infinite radius)
/// it is the ball radius [m].
inline double hertz_radius_pfc(double r1, double r2) {
    if (std::isinf(r1)) return r2;
    if (std::isinf(r2)) return r1;
    return 2.0 * r1 * r2 / (r1 + r2);
}

/// PFC Hertz stiffness k_H = 2 G sqrt(2 R~) / (3 (1 - nu)) [N/m^1.5] (Itasca PFC manual;
/// equal to (4/3) E* sqrt(R*) for two like spheres). shear_modulus G [Pa], nu in (-1, 0.5].
/// Written twice on purpose: oracles/contact/restitution_closed_form.hpp has its own
/// pfc_hertz_stiffness for the oracle side of the wall; a unit test (dem_unit) compares them.
inline double hertz_stiffness_pfc(double shear_modulus, double poisson_ratio, double radius_pfc) {
    return 2.0 * shear_modulus * std::sqrt(2.0 * radius_pfc) / (3.0 * (1.0 - poisson_ratio));
}

/// Mindlin's tangent shear stiffness per sqrt(overlap) in PFC's convention, k_M = 8 G* sqrt(R*)
/// with G* = G/(2 (2 - nu)) and R* = R~/2, i.e. k_M = 2 G sqrt(2 R~) / (2 - nu) [N/m^1.5]: the
/// contact's k_t = k_M delta^{1/2} (dem/material.hpp, mix_elastic_constants, derives it and
/// states what it is for two bodies and against a wall). shear_modulus G [Pa], nu in (-1, 0.5].
inline double mindlin_stiffness_pfc(double shear_modulus, double poisson_ratio, double radius_pfc) {
    return 2.0 * shear_modulus * std::sqrt(2.0 * radius_pfc) / (2.0 - poisson_ratio);
}

/// PFC linear "deformability" stiffness k_n = A E* / L [N/m]: A = pi r^2 (3D) or 2 r t (2D,
/// thickness t), r the smaller radius (the ball radius against a wall), L = R1 + R2 for two
/// balls and the ball radius against a wall.
template <int D>
double linear_stiffness_from_modulus(double effective_modulus, double contact_radius,
                                     double contact_length, double thickness = 1.0) {
    const double area =
        D == 3 ? M_PI * contact_radius * contact_radius : 2.0 * contact_radius * thickness;
    return area * effective_modulus / contact_length;
}

} // namespace demefg::dem
