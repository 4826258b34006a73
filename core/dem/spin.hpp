// Rotation of discs and spheres: the angular velocity and torque types and the cross
// products the contact kinematics need. A disc (D = 2) turns about the out-of-plane axis,
// so its angular velocity and torque are scalars (the z components); a sphere's are vectors.
#pragma once

#include "geometry/vec.hpp"

#include <cmath>
#include <type_traits>

namespace demefg::dem {

/// Angular velocity [rad/s], torque [N m] or angle [rad]: the z component in 2D, a vector in 3D.
template <int D> using Spin = std::conditional_t<D == 2, double, Vec<3>>;

template <int D> Spin<D> zero_spin() {
    if constexpr (D == 2)
        return 0.0;
    else
        return Vec<3>::Zero();
}

/// omega x r: the velocity [m/s] of a point at offset r [m] from the centre of a body turning
/// at omega [rad/s].
template <int D> Vec<D> spin_cross(const Spin<D>& omega, const Vec<D>& r) {
    if constexpr (D == 2)
        return Vec<2>(-omega * r.y(), omega * r.x());
    else
        return omega.cross(r);
}

/// r x F: the torque [N m] of a force F [N] acting at offset r [m] from the centre.
template <int D> Spin<D> moment_of(const Vec<D>& r, const Vec<D>& force) {
    if constexpr (D == 2)
        return r.x() * force.y() - r.y() * force.x();
    else
        return r.cross(force);
}

/// |omega|^2 [rad^2/s^2].
template <int D> double spin_squared_norm(const Spin<D>& omega) {
    if constexpr (D == 2)
        return omega * omega;
    else
        return omega.squaredNorm();
}

/// a . b of two spins (power of a torque: torque . omega [W]).
template <int D> double spin_dot(const Spin<D>& a, const Spin<D>& b) {
    if constexpr (D == 2)
        return a * b;
    else
        return a.dot(b);
}

/// Moment of inertia about the centre [kg m^2] of a solid sphere, 2/5 m r^2 (D = 3), or of a
/// solid disc about its axis, 1/2 m r^2 (D = 2; m per thickness, so the inertia is too).
template <int D> double solid_moment_of_inertia(double mass, double radius) {
    return (D == 3 ? 0.4 : 0.5) * mass * radius * radius;
}

} // namespace demefg::dem
