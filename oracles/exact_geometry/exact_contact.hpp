// The exact oracle of contact detection, built on CGAL and MPFR only (the one translation
// unit of demefg that includes CGAL). It shares no code with core/geometry and includes nothing
// from core/: the candidate boxes come from CGAL::box_self_intersection_d, the touching decision
// from CGAL's Exact_predicates_exact_constructions_kernel (d^2 against (r_i + r_j)^2 with no
// round-off on the given doubles), overlap and normal from 256-bit MPFR constructions.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <utility>
#include <vector>

namespace demefg::oracle::exact {

/// A point in D dimensions [m]: plain Eigen, the same type the kernel uses, declared here so
/// that this oracle includes nothing from core/.
template <int D> using Vec = Eigen::Matrix<double, D, 1>;

/// Pairs (i < j) whose closed boxes [x - r - skin/2, x + r + skin/2] intersect, by
/// CGAL::box_self_intersection_d; the bounds are rounded outwards (two ulps, see the .cpp)
/// so every box contains its exact sphere with half the skin around it. Pairs of two fixed
/// particles are left out. Sorted by (i, j). Inputs in [m].
template <int D>
std::vector<std::pair<int, int>> box_pairs(const std::vector<Vec<D>>& centres,
                                           const std::vector<double>& radii,
                                           const std::vector<unsigned char>& fixed, double skin);

/// Exact sign of d^2 - (r_i + r_j)^2 on the given doubles: -1 overlapping, 0 touching
/// exactly, +1 apart. CGAL Epeck (lazy exact rationals behind interval filters).
template <int D> int gap_sign(const Vec<D>& xi, double ri, const Vec<D>& xj, double rj);

/// Overlap r_i + r_j - |x_i - x_j| [m] and unit normal (x_i - x_j)/|x_i - x_j| from 256-bit
/// MPFR arithmetic on the given doubles, rounded to double at the end: relative error of
/// the construction below 2^-190 even after the cancellation of a near-touching pair (at
/// most 64 bits lost for overlaps down to 2^-64 of the radii), i.e. exact at double
/// precision. Coincident centres give the normal 0.
template <int D>
void overlap_and_normal(const Vec<D>& xi, double ri, const Vec<D>& xj, double rj, double& overlap,
                        Vec<D>& normal);

/// Exact squared distance from x to the closest point of the segment [a, b] (2D) compared
/// with r^2: -1 the disc overlaps the segment, 0 touches, +1 apart (Epeck).
int disc_segment_gap_sign(const Vec<2>& x, double r, const Vec<2>& a, const Vec<2>& b);

/// Same for a sphere and the triangle (a, b, c) (3D), Epeck squared_distance.
int sphere_triangle_gap_sign(const Vec<3>& x, double r, const Vec<3>& a, const Vec<3>& b,
                             const Vec<3>& c);

} // namespace demefg::oracle::exact
