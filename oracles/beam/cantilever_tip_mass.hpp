// Euler-Bernoulli cantilever (clamped at x = 0, free at x = L) carrying a point mass M at the
// tip, without rotary inertia (DESIGN §9; Blevins, Formulas for Natural Frequency and Mode
// Shape, ch. 8; Laura, Pombo & Susemihl, J. Sound Vib. 37 (1974) 161).
//
// With b^4 = rho A omega^2 / (E I), z = b L and the mass ratio mu = M / (rho A L), the boundary
// conditions w(0) = w'(0) = 0, E I w''(L) = 0, E I w'''(L) = -M omega^2 w(L) give the frequency
// equation
//   1 + cos z cosh z + mu z (cos z sinh z - sin z cosh z) = 0,
// whose roots are found by scanning (cos z + 1/cosh z + mu z (cos z tanh z - sin z)), the same
// function divided by cosh z, and refining each sign change with GSL Brent. The mode shapes are
//   phi(x) = cosh bx - cos bx - s (sinh bx - sin bx),  s = (cosh z + cos z) / (sinh z + sin z)
// (from w''(L) = 0), the modal masses m_k = int_0^L rho A phi_k^2 dx + M phi_k(L)^2 (GSL QAG).
// Limits: mu = 0 is the bare cantilever (z_1 = 1.8751); for mu -> inf the first root tends to
// (3 / mu)^(1/4) (a massless spring 3 E I / L^3 under M) and the others to the roots of
// tan z = tanh z (3.9266, 7.0686, ...), the pinned-at-the-tip beam.
#pragma once

#include "oracles/beam/cantilever_frequencies.hpp"

#include <vector>

namespace demefg::oracle {

/// The first `count` roots z_k = b_k L [-] of the tip-mass frequency equation above, ascending,
/// for the mass ratio mu = M / (rho A L) in [0, inf). Throws std::invalid_argument for mu < 0,
/// non-finite mu or count < 1.
std::vector<double> tip_mass_cantilever_eigenvalues(double mass_ratio, int count);

/// The first `count` angular frequencies omega_k = z_k^2 sqrt(E I / (rho A L^4)) [rad/s] of the
/// cantilever `beam` (uses L, E, rho, A, I) with a tip mass `tip_mass` = M [kg] >= 0.
/// Throws std::invalid_argument for non-positive beam properties, M < 0 or count < 1.
std::vector<double> tip_mass_cantilever_frequencies(const BeamSection& beam, double tip_mass,
                                                    int count);

/// Rayleigh's one-degree model: the static tip-load deflection shape as the only mode, with
/// stiffness 3 E I / L^3 and mass M + (33/140) rho A L, so
///   omega_R = sqrt(3 E I / (L^3 (M + 33/140 rho A L))) [rad/s].
/// An upper bound of the first frequency (Rayleigh's principle), exact as mu -> inf.
double rayleigh_tip_mass_frequency(const BeamSection& beam, double tip_mass);

/// The modal series of the static tip deflection under a tip force `load` = P [N]:
///   sum_{k <= modes} P phi_k(L)^2 / (omega_k^2 m_k) [m],
/// the long-time mean of tip_mass_step_response. It tends to P L^3 / (3 E I) as modes -> inf,
/// monotonically (every term has the sign of P) and whatever M (the modes are complete and
/// mass-orthogonal; the tip mass changes the modes, not the static flexibility). Throws as
/// tip_mass_step_response.
double tip_mass_static_tip_deflection(const BeamSection& beam, double tip_mass, double load,
                                      int modes);

/// Tip deflection w(L, t) [m] of the undamped cantilever with tip mass M [kg], at rest for
/// t < 0, under a tip force `load` = P [N] applied suddenly at t = 0, by superposition of the
/// first `modes` Euler-Bernoulli modes:
///   w(L, t) = sum_k P phi_k(L)^2 / (omega_k^2 m_k) (1 - cos omega_k t),   time = t [s] >= 0.
/// The sum of the static parts tends to P L^3 / (3 E I) as modes -> inf (terms ~ k^-4).
/// Throws std::invalid_argument for bad beam properties, M < 0, non-finite P, t < 0 or
/// modes < 1; std::runtime_error if a modal-mass quadrature fails.
double tip_mass_step_response(const BeamSection& beam, double tip_mass, double load, double time,
                              int modes);

} // namespace demefg::oracle
