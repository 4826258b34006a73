// The geometry of an asperity surface (thesis §5.4.4-5.4.5): the height profile of a row of
// base discs, its mean and variance (the intent of eq. 5.42-5.43), and the collision angle
// (eq. 5.44).
//
// Profile: base disc j has its centre at (x_j, 0) and radius r_j on the substrate line y = 0
// (oracles/asperity/model.hpp); the surface height is
//   h(x) = sqrt(r_j^2 - (x - x_j)^2)  where |x - x_j| <= r_j,  0 in the gaps.
// Eq. 5.42-5.43 average "y dy" over [0, r (1 + 0.5 eta)], which is half a period of the even
// surface measured in x, with garbled integrands (eq. 5.43's upper limit is unreadable, and
// y dy integrates the height against itself). What they intend is the mean and variance of h
// over x: over a period p = (2 + eta) r of the even surface (a disc and a gap),
//   mean     = (1/p) int h dx   = pi r^2 / (2 p)      = pi r / (2 (2 + eta))
//   variance = (1/p) int h^2 dx - mean^2 = (4 r^3 / 3) / p - mean^2
//            = r^2 (4 / (3 (2 + eta)) - pi^2 / (4 (2 + eta)^2)).
// Half a period gives the same numbers (h is symmetric about a disc's centre). For any row
// the statistics are taken over [x_0, x_{N-1}], centre to centre: each inner disc adds its
// half-disc area pi r_j^2 / 2 and 4 r_j^3 / 3 to the two integrals, each end disc half of
// that; for the even surface the interval holds N - 1 whole periods.
//
// Collision angle: the contact angle gamma on base disc j (the angle of the normal from the
// base centre to the moving disc centre, from the +x axis; pi/2 on top) when the moving disc
// of radius r sits in the valley before it, touching discs j-1 and j. On the even surface
// the centre is then half a spacing, r_b (1 + eta/2), left of x_j, so
//   gamma^c = arccos(-r_b (1 + eta/2) / (r + r_b)) = pi - arccos(r_b (1 + eta/2) / (r + r_b)),
// in [pi/2, pi] as the thesis states. Eq. 5.44 prints the arccos of the positive ratio, which
// lies in [0, pi/2]: the supplement, the angle between the normal and the -x axis. The
// thesis's 100-105 degrees on its mixed surfaces (§5.4.7) are in the first reading; its
// "the smaller the collision angle, the shorter the distance" (§5.4.5) holds in the second
// (a wider valley makes gamma^c larger and the printed angle smaller). The report states
// which reading each of its claims needs.
//
// Independent reference: no kernel code. GSL quadrature (profile_statistics_by_quadrature)
// checks the closed forms.
#pragma once

#include "oracles/asperity/model.hpp"

namespace demefg::oracle {

struct ProfileStatistics {
    double mean = 0.0;     ///< mean height over [x_0, x_{N-1}] [m]
    double variance = 0.0; ///< variance of the height there [m^2]
    double length = 0.0;   ///< x_{N-1} - x_0 [m]
};

/// Closed form (per-disc integrals) over [x_0, x_{N-1}]. Throws std::invalid_argument for a
/// surface of fewer than 2 discs, not increasing, or with overlapping discs.
ProfileStatistics profile_statistics(const AsperitySurface& surface);

/// The same by adaptive GSL quadrature of h and h^2 (QAGP, breakpoints at every disc edge
/// and centre, where h' is singular or h has a kink), to absolute tolerance `tolerance` [m]
/// relative to the largest radius.
ProfileStatistics profile_statistics_by_quadrature(const AsperitySurface& surface,
                                                   double tolerance = 1e-12);

/// Mean height of the even surface, pi r_b / (2 (2 + eta)) [m].
double even_profile_mean(double base_radius, double gap_ratio);
/// Variance of the even surface's height, r_b^2 (4/(3(2+eta)) - pi^2/(4(2+eta)^2)) [m^2].
double even_profile_variance(double base_radius, double gap_ratio);

/// Collision angle gamma^c on the even surface [rad], in [pi/2, pi] (the reading above):
/// pi - arccos(r_b (1 + eta/2) / (r + r_b)). Throws if the moving disc cannot touch both
/// discs of a valley (r_b (1 + eta/2) >= r + r_b).
double even_collision_angle(double radius, double base_radius, double gap_ratio);

/// The same for base disc j (>= 1) of any row: the contact angle on disc j of a moving disc
/// of `radius` touching discs j-1 and j (the upper intersection of the circles of radii
/// r + r_{j-1} and r + r_j about their centres) [rad], in (0, pi). Below pi/2 the touching
/// centre lies beyond x_j: disc j is so much lower than disc j-1 that a disc resting on both
/// would sit over its far side (a shadowed disc, thesis §5.4.6). Throws if the circles do not
/// meet.
double valley_collision_angle(const AsperitySurface& surface, int j, double radius);

} // namespace demefg::oracle
