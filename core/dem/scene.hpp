// A DEM scene: particles, walls, materials, gravity. The contact model is not part of the
// scene: the solver is a template on it, so the step loop is compiled for the model the scene
// uses.
#pragma once

#include "dem/clump_mass.hpp"
#include "dem/clumps.hpp"
#include "dem/material.hpp"
#include "dem/particles.hpp"
#include "dem/walls/plane.hpp"
#include "dem/walls/polyline.hpp"
#include "dem/walls/triangle_mesh.hpp"
#include "dem/walls/wall.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace demefg::dem {

template <int D> struct Scene {
    Particles<D> particles;
    /// Rigid bodies of member discs (2D only); their members are in `particles`.
    Clumps<D> clumps;
    std::vector<std::unique_ptr<Wall<D>>> walls;
    /// Materials of particles and walls (by index); a scene without any gets one default.
    std::vector<Material> materials;
    Vec<D> gravity = Vec<D>::Zero(); ///< [m/s^2]
    double thickness = 1.0;          ///< 2D: out-of-plane thickness of discs [m]

    /// Add a wall of any kind (moved in); returns it, to set its motion and material.
    template <class W> W& add_wall(W wall) {
        auto owned = std::make_unique<W>(std::move(wall));
        W& ref = *owned;
        walls.push_back(std::move(owned));
        return ref;
    }
    /// A plane wall through `point` with unit `normal` into the domain, moving at `velocity`.
    PlaneWall<D>& add_plane(const Vec<D>& point, const Vec<D>& normal,
                            const Vec<D>& velocity = Vec<D>::Zero(), int material = 0) {
        auto& w = add_wall(PlaneWall<D>(point, normal));
        w.velocity = velocity;
        w.material = material;
        return w;
    }

    /// Add a clump (2D only: clumps in 3D are not supported yet and are refused): member discs
    /// with centres in world coordinates [m] and radii [m], of `density` [kg/m^3] (mass and
    /// inertia of the union of the discs, per the scene's thickness), moving at `velocity`
    /// [m/s] and turning at `angular_velocity` [rad/s] about its centre of mass, its members of
    /// `material`. The members are appended to `particles` (consecutive, clump index set, at
    /// v = V + omega x (x - X)); the body frame is the world frame at the start (theta = 0).
    /// Returns the clump's index. Throws std::invalid_argument for no members, a radius <= 0
    /// or non-finite, max/min radius > max_member_radius_ratio, a member disjoint from the
    /// rest (validate_clump_members), or density <= 0 or non-finite.
    std::size_t add_clump(const std::vector<ClumpMember>& members, double density,
                          const Vec<D>& velocity = Vec<D>::Zero(),
                          const Spin<D>& angular_velocity = zero_spin<D>(), int material = 0) {
        if constexpr (D != 2) {
            throw std::invalid_argument(
                "add_clump: clumps in 3D are not supported yet (2D discs only)");
        } else {
            validate_clump_members(members);
            if (!(std::isfinite(density) && density > 0.0)) {
                std::ostringstream s;
                s << "add_clump: density = " << density
                  << " kg/m^3 is outside the allowed range (0, inf)";
                throw std::invalid_argument(s.str());
            }
            if (!(std::isfinite(velocity.squaredNorm()) && std::isfinite(angular_velocity)))
                throw std::invalid_argument(
                    "add_clump: velocity and angular_velocity must be finite");
            const UnionMoments u = union_moments(members);
            const double mass = density * thickness * u.area;
            const double inertia = density * thickness * u.polar_moment;
            auto& c = clumps;
            const int index = int(c.size());
            c.position.push_back(u.centroid);
            c.velocity.push_back(velocity);
            c.angle.push_back(0.0);
            c.angular_velocity.push_back(angular_velocity);
            c.mass.push_back(mass);
            c.inertia.push_back(inertia);
            c.force.push_back(Vec<D>::Zero());
            c.torque.push_back(0.0);
            c.first.push_back(int(particles.size()));
            c.count.push_back(int(members.size()));
            c.offset_begin.push_back(int(c.offset.size()));
            double reach = 0.0; // largest distance from the centre of mass to a member's surface
            double arm = 0.0;   // ... and to a member's centre
            for (const auto& m : members) {
                const Vec<2> b = m.centre - u.centroid;
                c.offset.push_back(b);
                reach = std::max(reach, b.norm() + m.radius);
                arm = std::max(arm, b.norm());
                const std::size_t k =
                    particles.add(m.centre, velocity + spin_cross<2>(angular_velocity, b), m.radius,
                                  mass, false, material);
                particles.inertia[k] = inertia;
                particles.angular_velocity[k] = angular_velocity;
                particles.clump[k] = index;
            }
            c.tangential_factor.push_back(inertia / (inertia + mass * reach * reach));
            c.normal_factor.push_back(inertia / (inertia + mass * arm * arm));
            c.rotation_fixed.push_back(0);
            return std::size_t(index);
        }
    }

    /// Hold clump `index`'s rotation fixed (thesis §5.4.8, "rolling was restricted"): from
    /// now on it translates only (torque ignored, omega = 0, theta stays as it is, 0 for a
    /// clump not yet run). Its angular velocity and its members' spins are set to 0 and their
    /// velocities to the clump's V; its tangential and normal stability factors become 1 (no
    /// rotation: the mass along any direction is M). Call before the solver is built. Throws
    /// (std::invalid_argument) for an index that names no clump.
    void hold_clump_rotation(std::size_t index) {
        auto& c = clumps;
        if (index >= c.size())
            throw std::invalid_argument("hold_clump_rotation: clump " + std::to_string(index) +
                                        " outside [0, " + std::to_string(c.size()) + ")");
        c.rotation_fixed[index] = 1;
        c.angular_velocity[index] = zero_spin<D>();
        c.tangential_factor[index] = 1.0;
        c.normal_factor[index] = 1.0;
        const std::size_t first = std::size_t(c.first[index]);
        for (std::size_t k = first; k < first + std::size_t(c.count[index]); ++k) {
            particles.velocity[k] = c.velocity[index];
            particles.angular_velocity[k] = zero_spin<D>();
        }
    }
};

} // namespace demefg::dem
