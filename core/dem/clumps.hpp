// Clumps (thesis §5.4.8): rigid bodies made of member discs that may overlap. 2D only: clumps
// in 3D are not supported yet (they need an orientation quaternion, the full inertia tensor
// and the gyroscopic term); Scene::add_clump refuses them.
//
// A clump's mass and moment of inertia are those of the union of its member discs (overlaps
// counted once, dem/clump_mass.hpp) times density (and the scene's thickness, as particles).
// Its state is its centre of mass X, velocity V, rotation angle theta and angular velocity
// omega; a member k with body-frame offset b_k sits at x_k = X + R(theta) b_k and moves at
// v_k = V + omega x (x_k - X), turning at omega. Members are ordinary particles of the scene
// to contact detection and the contact model (they touch particles, other clumps' members and
// walls), except that two members of one clump never touch each other. The solver
// (dem/solver.hpp) sums each member's contact forces onto its clump, F = sum F_k and
// T = sum ((x_k - X) x F_k + T_k) with T_k the member's own contact torque, integrates the
// clump with the same leapfrog as particles (V, omega at half steps, theta with omega), and
// places the members.
#pragma once

#include "dem/spin.hpp"
#include "geometry/vec.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace demefg::dem {

template <int D> struct Clumps {
    std::vector<Vec<D>> position;          ///< centre of mass X [m]
    std::vector<Vec<D>> velocity;          ///< V [m/s]; inside a run V^{n-1/2}
    std::vector<double> angle;             ///< rotation theta from the body frame [rad] (2D)
    std::vector<Spin<D>> angular_velocity; ///< omega [rad/s]; inside a run omega^{n-1/2}
    std::vector<double> mass;              ///< density x union area (x thickness) [kg]
    std::vector<double> inertia;           ///< about X [kg m^2]
    /// Mass of the clump's tangential oscillation per unit effective mass, the factor the
    /// shear spring's stability check uses: I / (I + M rho^2) with rho the largest distance
    /// from X to a member's surface (the longest lever arm a contact can have). A solid disc
    /// gives (1/2 M r^2)/(3/2 M r^2) = 1/3, the disc value of tangential_mass_factor; any
    /// contact of the clump has a lever arm <= rho, so the factor is a lower bound of its
    /// tangential mass (a conservative, i.e. smaller, stable step).
    std::vector<double> tangential_factor;
    /// The same for the normal spring: I / (I + M d^2) with d the largest distance from X to a
    /// member's centre. A normal force acts along the line through the member's centre, so
    /// its lever arm about X is at most d and the clump's mass along the normal at a contact,
    /// 1/(1/M + (b x n)^2/I), is at least M I/(I + M d^2): the normal stability check of a
    /// member of a free clump uses that mass, not M (which would allow a step too long).
    std::vector<double> normal_factor;
    /// 1: the clump's rotation is held fixed (Scene::hold_clump_rotation): it translates only,
    /// its torque is ignored and omega = theta = 0 throughout. The constraint's reaction is a
    /// torque at omega = 0, so it does no work and the ledger balances without a term for it.
    std::vector<char> rotation_fixed;
    std::vector<Vec<D>> force;     ///< resultant of the members' contact forces [N]
    std::vector<Spin<D>> torque;   ///< about X [N m]
    std::vector<int> first;        ///< first member's particle index (members are consecutive)
    std::vector<int> count;        ///< number of members
    std::vector<Vec<D>> offset;    ///< body-frame offsets b_k of all members, clump by clump
    std::vector<int> offset_begin; ///< where clump c's offsets begin in `offset`

    std::size_t size() const { return position.size(); }
    bool empty() const { return position.empty(); }
};

/// R(theta) b: a body-frame offset b [m] turned by theta [rad] (2D).
inline Vec<2> rotated(const Vec<2>& b, double theta) {
    const double c = std::cos(theta), s = std::sin(theta);
    return Vec<2>(c * b.x() - s * b.y(), s * b.x() + c * b.y());
}

} // namespace demefg::dem
