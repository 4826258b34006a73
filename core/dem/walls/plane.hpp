// A plane wall (a line in 2D): the half-space behind it is solid.
#pragma once

#include "dem/walls/wall.hpp"

#include <stdexcept>

namespace demefg::dem {

/// The plane through `point` with unit `normal` pointing into the domain [m].
template <int D> class PlaneWall final : public Wall<D> {
  public:
    PlaneWall(const Vec<D>& point, const Vec<D>& normal) : point_(point), normal_(normal) {
        const double length = normal.norm();
        if (!point.allFinite() || !(std::abs(length - 1.0) <= 1e-12))
            throw std::invalid_argument("plane wall: the normal must have unit length (|n| = " +
                                        std::to_string(length) + ") and the point be finite");
    }
    void touch(const Vec<D>& centre, double radius,
               std::vector<WallContact<D>>& out) const override {
        const auto g = geometry::sphere_plane<D>(centre, radius, point_, normal_);
        if (g.overlap > 0.0) out.push_back({g, 0});
    }
    double distance(const Vec<D>& centre) const override { return (centre - point_).dot(normal_); }
    double extent_from(const Vec<D>&) const override {
        return std::numeric_limits<double>::infinity();
    }
    void transform(const Rotation<D>& rotation, const Vec<D>& centre,
                   const Vec<D>& translation) override {
        if (!rotation.isIdentity(0.0)) {
            point_ = centre + rotation * (point_ - centre);
            normal_ = rotation * normal_;
        }
        point_ += translation;
    }
    std::string kind() const override { return "plane"; }
    const Vec<D>& point() const { return point_; }
    const Vec<D>& normal() const { return normal_; }

  private:
    Vec<D> point_, normal_;
};

} // namespace demefg::dem
