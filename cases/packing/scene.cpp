// The packing's scene (see the case card, cases/packing/case.cpp): the grains on a loose
// lattice or in settled columns, the box, the two materials.
#include "cases/framework/splitmix64.hpp"
#include "cases/packing/case.hpp"

#include <cmath>
#include <vector>

namespace demefg::cases {

namespace {

/// Materials 0 (grains) and 1 (walls). The dashpot parameters of a pair are the mean of its
/// two materials (dem/material.hpp): the wall's gamma_n is set so that the grain-wall mean is
/// the set-up's wall_gamma.
std::vector<dem::Material> packing_materials(const PackingSetup& s) {
    dem::Material grain, wall;
    grain.normal_stiffness = s.grain_normal_stiffness;
    wall.normal_stiffness = s.wall_normal_stiffness;
    if (s.tangential == "linear_history") {
        grain.shear_stiffness = s.grain_shear_stiffness;
        wall.shear_stiffness = s.wall_shear_stiffness;
        grain.friction = s.friction;
        wall.friction = s.wall_friction;
    }
    if (s.damping == "viscous") {
        grain.damping_ratio = wall.damping_ratio = s.damping_ratio;
    } else {
        grain.mass_velocity_damping = s.grain_gamma;
        wall.mass_velocity_damping = 2.0 * s.wall_gamma - s.grain_gamma;
    }
    return {grain, wall};
}

} // namespace

template <int D> dem::Scene<D> packing_scene(const PackingSetup& s) {
    dem::Scene<D> scene;
    scene.thickness = s.thickness;
    scene.gravity = -s.gravity * Vec<D>::Unit(D - 1);
    scene.materials = packing_materials(s);
    SplitMix64 random(s.seed);
    std::vector<double> radius(std::size_t(s.particles));
    for (auto& r : radius)
        r = s.radius_min + (s.radius_max - s.radius_min) * 0.5 * (1.0 + random.symmetric());
    const double L = s.box_width;
    if (s.start == PackingStart::lattice) {
        // Sites a = 2.2 r_max apart vertically and L / n >= a across; each grain jittered by up
        // to 0.09 r_max per coordinate, so no two touch (a - 0.18 r_max > 2 r_max) and none
        // touches a wall, and the pile that forms is not a crystal.
        const double a = 2.2 * s.radius_max;
        const int n = int(std::floor(L / a));
        const double across = L / n;
        const int per_layer = D == 3 ? n * n : n;
        for (int i = 0; i < s.particles; ++i) {
            const int layer = i / per_layer, site = i % per_layer;
            Vec<D> x;
            x[0] = (site % n + 0.5) * across;
            if constexpr (D == 3) x[1] = (site / n + 0.5) * across;
            x[D - 1] = (layer + 0.5) * a;
            for (int d = 0; d < D; ++d)
                x[d] += 0.09 * s.radius_max * random.symmetric();
            const double r = radius[std::size_t(i)];
            scene.particles.add(x, Vec<D>::Zero(), r, s.grain_mass(r));
        }
    } else {
        // Columns on a grid of pitch L / n >= 2 r_max: each grain rests on the one below (or
        // the floor) at the overlap that carries its weight and everything above it, so every
        // contact is in static equilibrium; side neighbours do not touch.
        const int n = int(std::floor(L / (2.0 * s.radius_max)));
        const double pitch = L / n;
        const int columns = D == 3 ? n * n : n;
        std::vector<double> carried(std::size_t(s.particles), 0.0); // weight on contact below
        for (int i = s.particles - 1; i >= 0; --i) {
            const int above = i + columns;
            carried[std::size_t(i)] = s.grain_mass(radius[std::size_t(i)]) * s.gravity +
                                      (above < s.particles ? carried[std::size_t(above)] : 0.0);
        }
        std::vector<double> top(std::size_t(columns), 0.0);
        for (int i = 0; i < s.particles; ++i) {
            const int col = i % columns, layer = i / columns;
            const double r = radius[std::size_t(i)];
            const double k =
                layer == 0 ? s.wall_contact_normal_stiffness() : s.pair_normal_stiffness();
            const double z = top[std::size_t(col)] + r - carried[std::size_t(i)] / k;
            top[std::size_t(col)] = z + r;
            Vec<D> x;
            x[0] = (col % n + 0.5) * pitch;
            if constexpr (D == 3) x[1] = (col / n + 0.5) * pitch;
            x[D - 1] = z;
            scene.particles.add(x, Vec<D>::Zero(), r, s.grain_mass(r));
        }
    }
    for (int d = 0; d < D; ++d) {
        const Vec<D> e = Vec<D>::Unit(d);
        scene.add_plane(Vec<D>::Zero(), e, Vec<D>::Zero(), 1);
        if (d < D - 1) scene.add_plane(L * e, -e, Vec<D>::Zero(), 1); // the top stays open
    }
    return scene;
}

template dem::Scene<2> packing_scene<2>(const PackingSetup&);
template dem::Scene<3> packing_scene<3>(const PackingSetup&);

} // namespace demefg::cases
