// Natural frequencies of a uniform cantilever (clamped at x = 0, free at x = L) by beam theory.
//
// Euler-Bernoulli: 1 + cos(bL) cosh(bL) = 0, omega = b^2 sqrt(E I / (rho A)) (the tip-mass
//   equation of DESIGN §9 with mu = 0); roots by GSL Brent on the brackets
//   ((2k-1) pi/2 - 0.5, (2k-1) pi/2 + 0.5).
// Timoshenko (shear deformation and rotary inertia):
//   kappa G A (w'' - psi') + rho A omega^2 w = 0,  E I psi'' + kappa G A (w' - psi) + rho I omega^2
//   psi = 0, w = psi = 0 at x = 0;  E I psi' = 0 and kappa G A (w' - psi) = 0 at x = L. Below the
//   cut-off omega_c = sqrt(kappa G A / (rho I)) the general solution is w = C1 cosh(a x) + C2
//   sinh(a x) + C3 cos(b x) + C4 sin(b x) with psi following from the first equation; the 4x4
//   determinant of the boundary conditions vanishes at the natural frequencies, found by scanning
//   for sign changes and GSL Brent refinement.
#pragma once

#include <vector>

namespace demefg::oracle {

struct BeamSection {
    double length = 1.0;                  ///< L [m]
    double youngs_modulus = 2.1e8;        ///< E [Pa]
    double shear_modulus = 0.0;           ///< G [Pa]
    double density = 2000.0;              ///< rho [kg/m^3]
    double area = 0.0;                    ///< A [m^2]
    double second_moment = 0.0;           ///< I [m^4]
    double shear_coefficient = 5.0 / 6.0; ///< kappa [-]
};

/// Cowper's (1966) shear coefficient of a rectangular section, 10 (1 + nu) / (12 + 11 nu).
double rectangular_shear_coefficient(double poisson_ratio);

/// The first `count` roots b_k L of 1 + cos(bL) cosh(bL) = 0 [-].
std::vector<double> euler_bernoulli_cantilever_eigenvalues(int count);

/// The first `count` angular frequencies [rad/s] of the Euler-Bernoulli cantilever
/// (uses L, E, rho, A, I). Throws std::invalid_argument for non-positive properties.
std::vector<double> euler_bernoulli_cantilever_frequencies(const BeamSection& beam, int count);

/// The first `count` angular frequencies [rad/s] of the Timoshenko cantilever.
/// Throws std::invalid_argument for non-positive properties, std::runtime_error if fewer
/// than `count` frequencies lie below the cut-off frequency.
std::vector<double> timoshenko_cantilever_frequencies(const BeamSection& beam, int count);

} // namespace demefg::oracle
