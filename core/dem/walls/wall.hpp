// Rigid walls behind one interface: the solver asks a wall for its contacts with a sphere
// (disc in 2D), for a distance the broad phase filters on, and for the velocity of its
// material points; it moves the wall by its prescribed translation and rotation. A new wall
// kind (and later the deformed EFG boundary) implements this class and touches no solver
// code. Walls have infinite mass and are never integrated. SI units.
// A deformable wall (the EFG boundary of core/coupling) moves its vertices itself: it
// overrides deform() (called by advance() after the rigid motion) and contact_velocity()
// (the velocity of the wall's material point under a contact, which its feature locates).
#pragma once

#include "dem/spin.hpp"
#include "geometry/narrow_phase.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace demefg::dem {

/// One contact of a sphere with a wall: its geometry and the wall feature touched (segment,
/// vertex or triangle index; the history of a contact is keyed by it).
template <int D> struct WallContact {
    geometry::ContactGeometry<D> geometry;
    int feature = 0;
};

/// A rotation in D dimensions [-].
template <int D> using Rotation = Eigen::Matrix<double, D, D>;

/// The rotation by the angle omega dt (2D) or the rotation vector omega dt (3D).
template <int D> Rotation<D> rotation_of(const Spin<D>& omega, double dt) {
    if constexpr (D == 2) {
        const double a = omega * dt;
        Rotation<2> r;
        r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
        return r;
    } else {
        const double angle = omega.norm() * dt;
        if (!(angle > 0.0)) return Rotation<3>::Identity();
        return Eigen::AngleAxisd(angle, omega.normalized()).toRotationMatrix();
    }
}

/// Largest distance [m] from `point` to any of `vertices` (a bounded wall's extent_from).
template <int D>
double farthest_vertex_distance(const std::vector<Vec<D>>& vertices, const Vec<D>& point) {
    double d2 = 0.0;
    for (const auto& v : vertices)
        d2 = std::max(d2, (v - point).squaredNorm());
    return std::sqrt(d2);
}

/// Apply x -> centre + R (x - centre) + translation to every vertex (R skipped when it is the
/// identity, so a translating wall moves by exactly one addition per step).
template <int D>
void transform_vertices(std::vector<Vec<D>>& vertices, const Rotation<D>& rotation,
                        const Vec<D>& centre, const Vec<D>& translation) {
    const bool turn = !rotation.isIdentity(0.0);
    for (auto& v : vertices) {
        if (turn) v = centre + rotation * (v - centre);
        v += translation;
    }
}

template <int D> class Wall {
  public:
    virtual ~Wall() = default;

    /// Append the contacts (overlap > 0) of the sphere (centre [m], radius [m]) to `out`, in
    /// a fixed feature order; a feature is touched at most once.
    virtual void touch(const Vec<D>& centre, double radius,
                       std::vector<WallContact<D>>& out) const = 0;
    /// Distance [m] from `centre` to the nearest point of the wall (signed for a plane:
    /// negative behind it); the broad phase lists the pair when distance - radius <= skin.
    virtual double distance(const Vec<D>& centre) const = 0;
    /// Largest distance of a wall point from `point` [m] (infinity for an unbounded wall):
    /// bounds how far a rotation about `point` moves the wall.
    virtual double extent_from(const Vec<D>& point) const = 0;
    /// Apply x -> centre + R (x - centre) + translation to the wall's geometry.
    virtual void transform(const Rotation<D>& rotation, const Vec<D>& centre,
                           const Vec<D>& translation) = 0;
    virtual std::string kind() const = 0;

    /// Velocity [m/s] of the wall's material point under a contact at x on `feature`: the
    /// rigid motion's velocity_at(x) unless the wall deforms.
    virtual Vec<D> contact_velocity(const Vec<D>& x, int feature) const {
        (void)feature;
        return velocity_at(x);
    }
    /// A deformable wall's own motion over dt, after the rigid one; returns a bound on how
    /// far any wall point moved [m]. Rigid walls: nothing, 0.
    virtual double deform(double dt) {
        (void)dt;
        return 0.0;
    }

    /// Velocity [m/s] of the rigid motion's material point at x.
    Vec<D> velocity_at(const Vec<D>& x) const {
        if (!rotating()) return velocity;
        return velocity + spin_cross<D>(angular_velocity, Vec<D>(x - rotation_centre));
    }
    bool rotating() const { return spin_squared_norm<D>(angular_velocity) > 0.0; }

    /// Move by the prescribed motion over dt: rotate by omega dt about the rotation centre,
    /// then translate by v dt (the centre moves with the wall). Returns a bound on how far
    /// any wall point that a particle can touch moved [m].
    double advance(double dt) {
        const Vec<D> translation = dt * velocity;
        double moved = translation.norm();
        if (rotating()) {
            transform(rotation_of<D>(angular_velocity, dt), rotation_centre, translation);
            moved += std::sqrt(spin_squared_norm<D>(angular_velocity)) * dt *
                     extent_from(rotation_centre);
        } else {
            transform(Rotation<D>::Identity(), rotation_centre, translation);
        }
        rotation_centre += translation;
        return moved + deform(dt);
    }

    Vec<D> velocity = Vec<D>::Zero();          ///< prescribed translation velocity [m/s]
    Spin<D> angular_velocity = zero_spin<D>(); ///< prescribed [rad/s], about rotation_centre
    Vec<D> rotation_centre = Vec<D>::Zero();   ///< [m]
    int material = 0;                          ///< index into the scene's materials
};

} // namespace demefg::dem
