// A DEM scene: particles, walls, materials, gravity. The contact model is not part of the
// scene: the solver is a template on it, so the step loop is compiled for the model the scene
// uses.
#pragma once

#include "dem/material.hpp"
#include "dem/particles.hpp"
#include "dem/walls/plane.hpp"
#include "dem/walls/polyline.hpp"
#include "dem/walls/triangle_mesh.hpp"
#include "dem/walls/wall.hpp"

#include <memory>
#include <utility>
#include <vector>

namespace demefg::dem {

template <int D> struct Scene {
    Particles<D> particles;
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
};

} // namespace demefg::dem
