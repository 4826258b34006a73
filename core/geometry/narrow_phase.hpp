// Narrow phase: the overlap, unit normal and contact point of one pair of shapes.
// Convention: `normal` points from the partner towards the particle, so the force on the
// particle is +F_n * normal; overlap > 0 means the shapes interpenetrate [m].
#pragma once

#include "geometry/vec.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace demefg::geometry {

template <int D> struct ContactGeometry {
    double overlap = 0.0; ///< r_i + r_j - distance [m]
    Vec<D> normal = Vec<D>::Zero();
    Vec<D> point = Vec<D>::Zero(); ///< midpoint of the overlap, on the line of centres
};

/// Sphere (disc in 2D) of centre `centre`, radius `radius` against the half-space
/// { y : (y - plane_point) . plane_normal <= 0 } bounded by a plane (line in 2D) with unit
/// normal `plane_normal` pointing into the domain.
template <int D>
ContactGeometry<D> sphere_plane(const Vec<D>& centre, double radius, const Vec<D>& plane_point,
                                const Vec<D>& plane_normal) {
    ContactGeometry<D> g;
    const double distance = (centre - plane_point).dot(plane_normal);
    g.overlap = radius - distance;
    g.normal = plane_normal;
    g.point = centre - (radius - 0.5 * g.overlap) * plane_normal;
    return g;
}

/// Parameter s in [0, 1] of the point a + s (b - a) of the segment [a, b] closest to `x`
/// (0 for a zero-length segment). Works on differences only, so coordinates far from the
/// origin lose nothing but the round-off of x - a and b - a.
template <int D>
double closest_segment_parameter(const Vec<D>& x, const Vec<D>& a, const Vec<D>& b) {
    const Vec<D> ab = b - a;
    const double length2 = ab.squaredNorm();
    if (!(length2 > 0.0)) return 0.0;
    const double s = (x - a).dot(ab) / length2;
    return s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
}

/// Contact of a sphere (disc in 2D) of centre `centre` and radius `radius` with a feature
/// whose closest point is centre - offset: overlap radius - |offset|, normal offset/|offset|
/// (`fallback_normal`, unit, when the offset is zero). Taking the offset rather than the
/// closest point keeps full precision far from the origin: callers form it from coordinate
/// differences only. Inputs and outputs in [m].
template <int D>
ContactGeometry<D> sphere_offset(const Vec<D>& centre, double radius, const Vec<D>& offset,
                                 const Vec<D>& fallback_normal) {
    const double distance = offset.norm();
    ContactGeometry<D> g;
    g.overlap = radius - distance;
    g.normal = distance > 0.0 ? Vec<D>(offset / distance) : fallback_normal;
    g.point = centre - (radius - 0.5 * g.overlap) * g.normal;
    return g;
}

/// Sphere (disc in 2D) of centre `centre`, radius `radius` against the single point `point`
/// (a polyline vertex, thesis Fig. 6-4 "disc-point" contact). Normal from the point to the
/// centre; a centre on the point gets `fallback_normal` (unit; +x by default, fixed for
/// determinism). Inputs and outputs in [m].
template <int D>
ContactGeometry<D> sphere_point(const Vec<D>& centre, double radius, const Vec<D>& point,
                                const Vec<D>& fallback_normal = Vec<D>::UnitX()) {
    return sphere_offset<D>(centre, radius, Vec<D>(centre - point), fallback_normal);
}

/// Disc against a point (2D name of sphere_point).
inline ContactGeometry<2> disc_point(const Vec<2>& centre, double radius, const Vec<2>& point) {
    return sphere_point<2>(centre, radius, point);
}

/// Disc against the segment [a, b] (2D): the closest point of the segment decides, so a disc
/// at a segment end point touches the end point, not the infinite line. A zero-length
/// segment is a point. If the centre lies on the segment the normal is the segment's
/// left-hand normal (+y for a zero-length segment).
inline ContactGeometry<2> disc_segment(const Vec<2>& centre, double radius, const Vec<2>& a,
                                       const Vec<2>& b) {
    const Vec<2> ab = b - a;
    const double length2 = ab.squaredNorm();
    const double s = closest_segment_parameter<2>(centre, a, b);
    const Vec<2> fallback =
        length2 > 0.0 ? Vec<2>(Vec<2>(-ab.y(), ab.x()) / std::sqrt(length2)) : Vec<2>(0.0, 1.0);
    return sphere_offset<2>(centre, radius, Vec<2>((centre - a) - s * ab), fallback);
}

/// Which feature of a polyline a contact touches: the interior of segment `index`
/// [v_index, v_index+1], or vertex `index`.
struct PolylineFeature {
    enum class Kind : unsigned char { segment, vertex } kind = Kind::segment;
    int index = 0;
};

/// Disc against the open polyline v_0 ... v_{n-1} (2D), thesis Fig. 6-4: each touching
/// segment interior is one disc-segment contact; a vertex is one disc-point contact, emitted
/// only when it is the closest point of every segment meeting there — so a disc at a convex
/// vertex gets one contact, not two, and a vertex beside a touching interior is not counted
/// again. At a concave vertex both segment interiors may touch: two contacts (a disc in a
/// corner), unless their contact points lie within one overlap patch, |p_1 - p_2| <
/// sqrt(2 r delta) with delta the larger overlap (the disc's half-chord at that depth): then
/// the polyline is locally straight to the disc (a deformed boundary's nearly collinear
/// points) and the deeper one is the contact — two would press the disc with twice a flat
/// wall's force. Consecutive coincident vertices (zero-length segments) are one vertex. Calls
/// emit(ContactGeometry<2>, PolylineFeature) for every feature with overlap > 0, in polyline
/// order. Inputs in [m].
template <class Emit>
void disc_polyline(const Vec<2>& centre, double radius, const std::vector<Vec<2>>& vertices,
                   Emit&& emit) {
    const std::size_t n = vertices.size();
    if (n == 0) return;
    // A segment contact waits for the next segment (it may merge with it); `pending_end` is
    // the vertex its segment (or the last segment merged into it) ends at.
    bool pending = false;
    ContactGeometry<2> pending_geometry;
    PolylineFeature pending_feature;
    std::size_t pending_end = n;
    auto flush = [&] {
        if (pending) emit(pending_geometry, pending_feature);
        pending = false;
    };
    // Parameter of the closest point on the segment from vertex `from` to the next distinct
    // vertex `to`; vertex k is "closest" for its outgoing segment when s == 0 and for its
    // incoming one when s == 1.
    std::size_t prev = n;       // previous distinct vertex (none yet)
    bool prev_at_vertex = true; // the incoming segment of vertex `prev` touches it at its end
    for (std::size_t k = 0; k < n; ++k) {
        if (prev != n && vertices[k] == vertices[prev]) continue; // zero-length segment
        if (prev == n) {
            prev = k;
            continue;
        }
        const double s = closest_segment_parameter<2>(centre, vertices[prev], vertices[k]);
        // Vertex prev: closest point of its incoming (prev_at_vertex) and outgoing (s == 0).
        if (prev_at_vertex && s == 0.0) {
            const auto g = disc_point(centre, radius, vertices[prev]);
            flush();
            if (g.overlap > 0.0) emit(g, PolylineFeature{PolylineFeature::Kind::vertex, int(prev)});
        }
        if (s > 0.0 && s < 1.0) {
            const auto g = disc_segment(centre, radius, vertices[prev], vertices[k]);
            if (g.overlap > 0.0) {
                const PolylineFeature f{PolylineFeature::Kind::segment, int(prev)};
                if (pending && pending_end == prev &&
                    (g.point - pending_geometry.point).squaredNorm() <
                        2.0 * radius * std::max(g.overlap, pending_geometry.overlap)) {
                    if (g.overlap > pending_geometry.overlap) {
                        pending_geometry = g;
                        pending_feature = f;
                    }
                } else {
                    flush();
                    pending = true;
                    pending_geometry = g;
                    pending_feature = f;
                }
                pending_end = k;
            }
        }
        prev_at_vertex = s == 1.0;
        prev = k;
    }
    flush();
    if (prev != n && prev_at_vertex) { // the last vertex (or the only one)
        const auto g = disc_point(centre, radius, vertices[prev]);
        if (g.overlap > 0.0) emit(g, PolylineFeature{PolylineFeature::Kind::vertex, int(prev)});
    }
}

/// Two spheres (discs in 2D). Coincident centres get the normal +x (any unit vector is as
/// right; the choice is fixed for determinism).
template <int D>
ContactGeometry<D> sphere_sphere(const Vec<D>& centre_i, double radius_i, const Vec<D>& centre_j,
                                 double radius_j) {
    const Vec<D> d = centre_i - centre_j;
    const double distance = d.norm();
    ContactGeometry<D> g;
    g.overlap = radius_i + radius_j - distance;
    if (distance > 0.0)
        g.normal = d / distance;
    else
        g.normal = Vec<D>::UnitX();
    g.point = centre_i - (radius_i - 0.5 * g.overlap) * g.normal;
    return g;
}

} // namespace demefg::geometry

namespace demefg::geometry {

/// Closest point of the triangle (a, b, c) to x (3D), by the Voronoi regions of its
/// vertices, edges and face (Ericson, Real-Time Collision Detection, 2005, §5.1.5), computed
/// in coordinates relative to a. A degenerate triangle (collinear or coincident vertices)
/// falls back to the closest point of its three edges.
Vec<3> closest_point_on_triangle(const Vec<3>& x, const Vec<3>& a, const Vec<3>& b,
                                 const Vec<3>& c);

/// Sphere against the triangle (a, b, c) (3D; a wall facet, both faces). Normal from the
/// closest point to the centre; a centre on the triangle gets the face normal
/// (b - a) x (c - a) normalised (+x for a degenerate triangle). Inputs and outputs in [m].
ContactGeometry<3> sphere_triangle(const Vec<3>& centre, double radius, const Vec<3>& a,
                                   const Vec<3>& b, const Vec<3>& c);

} // namespace demefg::geometry
