// Euler-Bernoulli cantilever (thesis eq. 6.63-6.64) clamped at x = 0, tip force P [N] along +y
// at x = L, bending stiffness E I:
//   u_y(x) = P x^2 (3L - x) / (6 E I),  tip: P L^3 / (3 E I),
//   sigma_xx(x, y) = -P (L - x) y / I.
// The thesis writes them for a downward load as magnitudes (sigma_11 = P (L - x) y / I,
// w = P x^2 (3L - x)/(6EI)); with P along +y the signs above follow (top fibre compressed).
#pragma once

namespace demefg::oracle {

struct EulerBernoulliBeam {
    double length = 1.0;           ///< L [m]
    double youngs_modulus = 2.1e8; ///< E [Pa]
    double second_moment = 0.0;    ///< I [m^4]
};

/// u_y(x) [m] for the tip force P [N] (along +y), 0 <= x <= L. Throws for L, E, I <= 0.
double euler_bernoulli_deflection(const EulerBernoulliBeam& beam, double load, double x);
/// P L^3 / (3 E I) [m].
double euler_bernoulli_tip_deflection(const EulerBernoulliBeam& beam, double load);
/// sigma_xx [Pa] at (x, y), y measured from the neutral axis.
double euler_bernoulli_bending_stress(const EulerBernoulliBeam& beam, double load, double x,
                                      double y);

} // namespace demefg::oracle
