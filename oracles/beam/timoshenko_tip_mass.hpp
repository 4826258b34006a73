// Timoshenko cantilever (shear deformation and rotary inertia; clamped at x = 0, free at x = L)
// carrying a point mass M at the tip, without the mass's rotary inertia: the beam of case
// cantilever-disc (L/D = 5), where Euler-Bernoulli misses a few per cent (DESIGN §6).
//
// rho A w'' = kappa G A (w'' - psi'),  rho I psi'' = E I psi'' + kappa G A (w' - psi) (time
// derivatives on the left). Harmonic solutions below the cut-off sqrt(kappa G A / (rho I)):
//   w = C1 cosh(a x) + C2 sinh(a x) + C3 cos(b x) + C4 sin(b x), psi from the first equation,
// a, b the two wavenumbers (cantilever_frequencies.cpp). Conditions: w(0) = psi(0) = 0,
// psi'(L) = 0 (no moment), and at the tip the shear force drives the mass:
//   kappa G A (w' - psi)(L) = M omega^2 w(L),
// so M = 0 is the bare Timoshenko cantilever. Modes from the null vector of the 4 x 4
// condition matrix; modal masses m_k = int_0^L (rho A w_k^2 + rho I psi_k^2) dx + M w_k(L)^2
// (Gauss-Legendre); the suddenly applied tip force P gives
//   w(L, t) = sum_k P w_k(L)^2 / (omega_k^2 m_k) (1 - cos omega_k t),
// whose static part tends to P (L^3 / (3 E I) + L / (kappa G A)) (a self-test), and the tip's
// acceleration sum_k P w_k(L)^2 / m_k cos omega_k t.
#pragma once

#include "oracles/beam/cantilever_frequencies.hpp"

#include <vector>

namespace demefg::oracle {

/// The first `count` angular frequencies [rad/s] of the Timoshenko cantilever with the tip
/// mass M [kg] >= 0. Throws std::invalid_argument for bad beam properties, M < 0 or
/// count < 1; std::runtime_error if fewer than `count` lie below the cut-off.
std::vector<double> timoshenko_tip_mass_frequencies(const BeamSection& beam, double tip_mass,
                                                    int count);

/// One mode's share of the tip response to a tip force: omega_k [rad/s] and
/// w_k(L)^2 / (omega_k^2 m_k) [m/N]; the first `count` modes, or all below the cut-off if
/// fewer (the theory's second spectrum above it is left out: a deep beam has only a few).
struct TipModalShare {
    double omega = 0.0;
    double flexibility = 0.0;
};
std::vector<TipModalShare> timoshenko_tip_mass_modes(const BeamSection& beam, double tip_mass,
                                                     int count);

/// The static tip flexibility P -> w(L) of the Timoshenko cantilever, L^3/(3 E I) + L/(kappa G A)
/// [m/N] (closed form, for the modal series' self-test and the case's error budget).
double timoshenko_static_tip_flexibility(const BeamSection& beam);

} // namespace demefg::oracle
