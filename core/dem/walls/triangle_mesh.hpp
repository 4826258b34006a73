// A 3D wall made of triangles (a mesh, both faces solid). Feature = triangle index.
//
// Neighbouring triangles see a sphere near their shared edge or vertex at (nearly) the same
// closest point, and coplanar neighbours see it at an edge point in the plane of the face it
// touches: counted naively, one physical contact becomes two or more. The rule here (a
// "shadow" rule): the touched triangles are taken nearest first, and a triangle's contact is
// dropped when its closest point does not lie strictly in front of the tangent plane of a
// contact already taken (|offset along that normal| <= 1e-9 r absorbs round-off). So a
// convex edge or vertex gives one contact, a sphere on a flat face near a diagonal one, and a
// sphere in a concave crease one contact per face.
#pragma once

#include "dem/walls/wall.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace demefg::dem {

class TriangleMeshWall final : public Wall<3> {
  public:
    /// vertices [m]; triangles as vertex index triples. Refuses an index out of range and a
    /// degenerate triangle (area below 1e-12 of its longest edge squared), naming it.
    TriangleMeshWall(std::vector<Vec<3>> vertices, std::vector<std::array<int, 3>> triangles)
        : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
        if (triangles_.empty()) throw std::invalid_argument("triangle mesh wall: no triangles");
        for (std::size_t k = 0; k < vertices_.size(); ++k)
            if (!vertices_[k].allFinite())
                throw std::invalid_argument("triangle mesh wall: vertex " + std::to_string(k) +
                                            " is not finite");
        for (std::size_t t = 0; t < triangles_.size(); ++t) {
            for (int v : triangles_[t])
                if (v < 0 || std::size_t(v) >= vertices_.size())
                    throw std::invalid_argument("triangle mesh wall: triangle " +
                                                std::to_string(t) + " has vertex index " +
                                                std::to_string(v) + " outside [0, " +
                                                std::to_string(vertices_.size()) + ")");
            const auto& [a, b, c] = corners(t);
            const double area2 = (b - a).cross(c - a).norm();
            const double edge2 =
                std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
            if (!(area2 > 1e-12 * edge2))
                throw std::invalid_argument("triangle mesh wall: triangle " + std::to_string(t) +
                                            " is degenerate (collinear or coincident vertices)");
        }
    }

    void touch(const Vec<3>& centre, double radius,
               std::vector<WallContact<3>>& out) const override {
        const std::size_t first = out.size();
        candidates_.clear();
        for (std::size_t t = 0; t < triangles_.size(); ++t) {
            const auto& [a, b, c] = corners(t);
            const auto g = geometry::sphere_triangle(centre, radius, a, b, c);
            if (g.overlap > 0.0) candidates_.push_back({g, int(t)});
        }
        // Nearest first (largest overlap), ties by triangle index: deterministic.
        std::sort(candidates_.begin(), candidates_.end(), [](const auto& x, const auto& y) {
            if (x.geometry.overlap != y.geometry.overlap)
                return x.geometry.overlap > y.geometry.overlap;
            return x.feature < y.feature;
        });
        const double tolerance = 1e-9 * radius;
        for (const auto& cand : candidates_) {
            const Vec<3> closest = closest_point(centre, radius, cand.geometry);
            bool shadowed = false;
            for (std::size_t k = first; k < out.size() && !shadowed; ++k) {
                const Vec<3> taken = closest_point(centre, radius, out[k].geometry);
                shadowed = (closest - taken).dot(out[k].geometry.normal) <= tolerance;
            }
            if (!shadowed) out.push_back(cand);
        }
    }
    double distance(const Vec<3>& centre) const override {
        double d2 = std::numeric_limits<double>::infinity();
        for (std::size_t t = 0; t < triangles_.size(); ++t) {
            const auto& [a, b, c] = corners(t);
            d2 = std::min(
                d2, (centre - geometry::closest_point_on_triangle(centre, a, b, c)).squaredNorm());
        }
        return std::sqrt(d2);
    }
    double extent_from(const Vec<3>& point) const override {
        return farthest_vertex_distance<3>(vertices_, point);
    }
    void transform(const Rotation<3>& rotation, const Vec<3>& centre,
                   const Vec<3>& translation) override {
        transform_vertices<3>(vertices_, rotation, centre, translation);
    }
    std::string kind() const override { return "triangle mesh"; }
    std::size_t triangle_count() const { return triangles_.size(); }

  private:
    std::array<Vec<3>, 3> corners(std::size_t t) const {
        return {vertices_[std::size_t(triangles_[t][0])], vertices_[std::size_t(triangles_[t][1])],
                vertices_[std::size_t(triangles_[t][2])]};
    }
    /// The wall point a contact geometry came from: centre - (radius - overlap) normal.
    static Vec<3> closest_point(const Vec<3>& centre, double radius,
                                const geometry::ContactGeometry<3>& g) {
        return centre - (radius - g.overlap) * g.normal;
    }

    std::vector<Vec<3>> vertices_;
    std::vector<std::array<int, 3>> triangles_;
    mutable std::vector<WallContact<3>> candidates_; ///< scratch, kept to avoid allocation
};

} // namespace demefg::dem
