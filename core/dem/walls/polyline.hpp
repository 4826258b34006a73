// 2D walls made of segments: one segment, or an open polyline (thesis Fig. 6-4: a disc at a
// convex vertex is one disc-point contact, never two).
#pragma once

#include "dem/walls/wall.hpp"

#include <algorithm>
#include <stdexcept>

namespace demefg::dem {

/// A disc's contacts with the open polyline `vertices` (feature 2k: segment k's interior,
/// 2k + 1: vertex k), appended to `out`; and the distance from `centre` to the polyline [m].
inline void touch_polyline(const std::vector<Vec<2>>& vertices, const Vec<2>& centre, double radius,
                           std::vector<WallContact<2>>& out) {
    geometry::disc_polyline(
        centre, radius, vertices,
        [&](const geometry::ContactGeometry<2>& g, geometry::PolylineFeature f) {
            const int id =
                2 * f.index + (f.kind == geometry::PolylineFeature::Kind::vertex ? 1 : 0);
            out.push_back({g, id});
        });
}
inline double polyline_distance(const std::vector<Vec<2>>& vertices, const Vec<2>& centre) {
    double d2 = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < vertices.size(); ++k) {
        const Vec<2>& a = vertices[k];
        const Vec<2> ab = vertices[k + 1] - a;
        const double s = geometry::closest_segment_parameter<2>(centre, a, vertices[k + 1]);
        d2 = std::min(d2, ((centre - a) - s * ab).squaredNorm());
    }
    return std::sqrt(d2);
}

/// The open polyline v_0 ... v_{n-1}, n >= 2, both faces solid to a disc. Features: segment
/// k (its interior) is feature 2k, vertex k is feature 2k + 1.
class PolylineWall final : public Wall<2> {
  public:
    explicit PolylineWall(std::vector<Vec<2>> vertices) : vertices_(std::move(vertices)) {
        if (vertices_.size() < 2)
            throw std::invalid_argument("polyline wall: " + std::to_string(vertices_.size()) +
                                        " vertices; at least 2 are needed");
        for (std::size_t k = 0; k < vertices_.size(); ++k)
            if (!vertices_[k].allFinite())
                throw std::invalid_argument("polyline wall: vertex " + std::to_string(k) +
                                            " is not finite");
        bool distinct = false;
        for (std::size_t k = 1; k < vertices_.size(); ++k)
            distinct = distinct || vertices_[k] != vertices_[0];
        if (!distinct)
            throw std::invalid_argument("polyline wall: all vertices coincide (zero length)");
    }
    void touch(const Vec<2>& centre, double radius,
               std::vector<WallContact<2>>& out) const override {
        touch_polyline(vertices_, centre, radius, out);
    }
    double distance(const Vec<2>& centre) const override {
        return polyline_distance(vertices_, centre);
    }
    double extent_from(const Vec<2>& point) const override {
        return farthest_vertex_distance<2>(vertices_, point);
    }
    void transform(const Rotation<2>& rotation, const Vec<2>& centre,
                   const Vec<2>& translation) override {
        transform_vertices<2>(vertices_, rotation, centre, translation);
    }
    std::string kind() const override { return vertices_.size() == 2 ? "segment" : "polyline"; }
    const std::vector<Vec<2>>& vertices() const { return vertices_; }

  private:
    std::vector<Vec<2>> vertices_;
};

/// A single segment [a, b] (2D): the polyline of two vertices. A disc at an end point touches
/// the end point, not the infinite line.
class SegmentWall final : public Wall<2> {
  public:
    SegmentWall(const Vec<2>& a, const Vec<2>& b) : a_(a), b_(b) {
        if (!a.allFinite() || !b.allFinite())
            throw std::invalid_argument("segment wall: an end point is not finite");
    }
    void touch(const Vec<2>& centre, double radius,
               std::vector<WallContact<2>>& out) const override {
        const auto g = geometry::disc_segment(centre, radius, a_, b_);
        if (g.overlap > 0.0) out.push_back({g, 0});
    }
    double distance(const Vec<2>& centre) const override {
        const double s = geometry::closest_segment_parameter<2>(centre, a_, b_);
        return ((centre - a_) - s * (b_ - a_)).norm();
    }
    double extent_from(const Vec<2>& point) const override {
        return std::max((a_ - point).norm(), (b_ - point).norm());
    }
    void transform(const Rotation<2>& rotation, const Vec<2>& centre,
                   const Vec<2>& translation) override {
        if (!rotation.isIdentity(0.0)) {
            a_ = centre + rotation * (a_ - centre);
            b_ = centre + rotation * (b_ - centre);
        }
        a_ += translation;
        b_ += translation;
    }
    std::string kind() const override { return "segment"; }
    const Vec<2>& a() const { return a_; }
    const Vec<2>& b() const { return b_; }

  private:
    Vec<2> a_, b_;
};

} // namespace demefg::dem
