// Mass properties of a 2D clump: the area, centroid and polar second moment of area of the
// UNION of its member discs (overlaps counted once). A clump of density rho and thickness t
// has mass rho t A and moment of inertia rho t J about its centre of mass (2D discs carry
// mass per thickness as dem/particles.hpp does, so t = 1 by default).
//
// Method (exact up to round-off; clump_mass.cpp): the boundary of the union is made of the
// arcs of each member circle that lie inside no other member. Each arc, traversed
// counter-clockwise about its own centre, has the union on its left; the region swept by the
// segment from a fixed pole P to the arc point is the sector of the arc's circle plus the two
// triangles (P, start, centre) and (P, centre, end), all signed. Summed over the closed
// boundary these fans give the union (holes included), so the area, first moment and polar
// moment are sums of closed-form sector and triangle moments.
//
// Written here for the kernel; the oracle side (oracles/exact_geometry/clump_area.hpp)
// integrates the same boundary with Green's theorem and its own arc selection, on purpose
// (DESIGN.md §1: a formula needed on both sides is written twice). The study dem.clump_mass
// (cases/kernel/dem/study_clump_mass.cpp) compares the two.
#pragma once

#include "geometry/vec.hpp"

#include <vector>

namespace demefg::dem {

/// One member disc: centre [m], radius [m].
struct ClumpMember {
    Vec<2> centre;
    double radius;
};

/// Area A [m^2], centroid [m] and polar second moment J = integral of |x - centroid|^2 dA
/// about the centroid [m^4] of a union of discs.
struct UnionMoments {
    double area = 0.0;
    Vec<2> centroid = Vec<2>::Zero();
    double polar_moment = 0.0;
};

/// Largest max/min member radius ratio a clump may have. Beyond it the small members are
/// below the Verlet skin's scale (a fraction of the smallest radius of the scene) by more
/// than the skin is below the large ones, and a member that small adds nothing to the mass
/// properties at double precision anyway (its area is < 1e-6 of the large one's).
inline constexpr double max_member_radius_ratio = 1e3;

/// The union's moments. Requires at least one member, radii finite and > 0, centres finite
/// (throws std::invalid_argument naming the member, its value and the allowed range). Members
/// inside another (internally tangent included) add nothing; of identical members only the
/// first counts; externally tangent members touch in a point and keep their full circles.
UnionMoments union_moments(const std::vector<ClumpMember>& members);

/// Checks a clump's members for the scene (throws std::invalid_argument naming the parameter,
/// its value and the allowed range): at least one; radii finite and > 0; centres finite;
/// max/min radius <= max_member_radius_ratio; connected -- every member reachable from the
/// first through members that overlap or touch (centre distance <= (r_i + r_j)(1 + 1e-12):
/// round-off of a touching layout built from its centres, a few ulps, is far below 1e-12).
void validate_clump_members(const std::vector<ClumpMember>& members);

} // namespace demefg::dem
