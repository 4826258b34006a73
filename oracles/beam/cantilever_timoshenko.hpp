// Timoshenko & Goodier (1970, §21) exact plane-stress solution of a cantilever of length L,
// depth D, thickness t, loaded at the free end x = L by a total shear force P [N] (along +y)
// distributed parabolically, the displacement fixed at x = 0 in the sense of the exact
// solution (the x = 0 edge takes these displacements as essential conditions; it is not a
// clamp). Coordinates: 0 <= x <= L, -D/2 <= y <= D/2; I = t D^3 / 12.
//   u_x = -P y / (6 E I) [(6L - 3x) x + (2 + nu)(y^2 - D^2/4)]
//   u_y =  P / (6 E I) [3 nu y^2 (L - x) + (4 + 5 nu) D^2 x / 4 + (3L - x) x^2]
//   sigma_xx = -P (L - x) y / I,  sigma_yy = 0,  tau_xy = P / (2 I) (D^2/4 - y^2)
// (with thickness t the stresses are per the full section; for t = 1 they reduce to the
// textbook per-unit-thickness form). The end traction is t_y = tau_xy(L, y) on x = L, and
// it integrates to P over the section.
//
// Plane strain (eps_zz = 0): the stresses are statically determinate and unchanged; the
// displacements follow from the plane-stress ones with E' = E / (1 - nu^2) and
// nu' = nu / (1 - nu) (Timoshenko & Goodier §17), -1 < nu < 0.5.
#pragma once

#include <array>

namespace demefg::oracle {

struct CantileverBeam {
    double length = 48.0;        ///< L [m]
    double depth = 12.0;         ///< D [m]
    double thickness = 1.0;      ///< t [m]
    double youngs_modulus = 3e7; ///< E [Pa]
    double poisson_ratio = 0.3;  ///< nu [-]
    double load = 1000.0;        ///< P [N], total end shear along +y
    bool plane_strain = false;   ///< false: plane stress (the textbook case)
    double second_moment() const { return thickness * depth * depth * depth / 12.0; } ///< I [m^4]
};

/// Throws std::invalid_argument unless L, D, t, E > 0 and -1 < nu <= 0.5 (plane stress) or
/// -1 < nu < 0.5 (plane strain).
void validate(const CantileverBeam& beam);

/// [u_x, u_y] [m] at (x, y).
std::array<double, 2> timoshenko_goodier_displacement(const CantileverBeam& beam, double x,
                                                      double y);
/// [du_x/dx, du_x/dy, du_y/dx, du_y/dy] [-] at (x, y) (for strain-energy errors and checks).
std::array<double, 4> timoshenko_goodier_displacement_gradient(const CantileverBeam& beam, double x,
                                                               double y);
/// [sigma_xx, sigma_yy, tau_xy] [Pa] at (x, y).
std::array<double, 3> timoshenko_goodier_stress(const CantileverBeam& beam, double x, double y);

} // namespace demefg::oracle
