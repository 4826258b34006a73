// Particle state stored as arrays (structure of arrays): the step loop walks contiguous
// memory and allocates nothing. Discs (D = 2) carry mass per `thickness` of the scene
// (PFC2D convention: unit thickness by default); spheres (D = 3) their full mass.
#pragma once

#include "dem/spin.hpp"
#include "geometry/vec.hpp"

#include <cstddef>
#include <vector>

namespace demefg::dem {

template <int D> struct Particles {
    std::vector<Vec<D>> position;     ///< centre [m]
    std::vector<Vec<D>> velocity;     ///< [m/s]; inside a run, the half-step velocity v^{n-1/2}
    std::vector<Vec<D>> force;        ///< resultant contact force of the last evaluation [N]
    std::vector<double> radius;       ///< [m]
    std::vector<double> mass;         ///< [kg] (2D: per thickness of the scene)
    std::vector<unsigned char> fixed; ///< fixed particles are not integrated
    std::vector<int> material;        ///< index into the scene's materials
    /// Rotation (integrated only when the contact model has a tangential or rolling part):
    std::vector<Spin<D>> angular_velocity; ///< [rad/s]; inside a run omega^{n-1/2}
    std::vector<Spin<D>> torque;           ///< of the last evaluation [N m]
    std::vector<double> inertia;           ///< moment of inertia about the centre [kg m^2]
    /// The clump a particle is a member of (index into Scene::clumps), -1 for a free particle.
    /// A member's mass and inertia hold its clump's (what a contact of the member sees: a
    /// contact of a member is a contact of the clump); the member is moved with its clump,
    /// never integrated alone (dem/clumps.hpp).
    std::vector<int> clump;

    std::size_t size() const { return position.size(); }

    /// Bytes of the arrays' storage (capacities).
    std::size_t memory_bytes() const {
        const auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
        return bytes(position) + bytes(velocity) + bytes(force) + bytes(radius) + bytes(mass) +
               bytes(fixed) + bytes(material) + bytes(angular_velocity) + bytes(torque) +
               bytes(inertia) + bytes(clump);
    }

    /// Append one particle (a solid sphere or disc: inertia 2/5 or 1/2 m r^2, at rest in
    /// rotation); returns its index.
    std::size_t add(const Vec<D>& x, const Vec<D>& v, double r, double m, bool is_fixed = false,
                    int material_index = 0) {
        position.push_back(x);
        velocity.push_back(v);
        force.push_back(Vec<D>::Zero());
        radius.push_back(r);
        mass.push_back(m);
        fixed.push_back(is_fixed ? 1 : 0);
        material.push_back(material_index);
        angular_velocity.push_back(zero_spin<D>());
        torque.push_back(zero_spin<D>());
        inertia.push_back(solid_moment_of_inertia<D>(m, r));
        clump.push_back(-1);
        return position.size() - 1;
    }
};

/// Mass of a sphere (3D) or of a disc of the given thickness (2D) [kg].
template <int D> double particle_mass(double density, double radius, double thickness = 1.0) {
    if constexpr (D == 3)
        return density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    else
        return density * M_PI * radius * radius * thickness;
}

} // namespace demefg::dem
