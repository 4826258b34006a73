// A settled packing built without a pour, for benchmarks: spheres (discs) of diameters
// 2.4-2.6 mm (thesis Table 3-1) stacked in vertical columns on a square (2D: linear) grid of
// pitch 2.6 mm, each sphere resting on the one below at the overlap its column's weight
// gives, in a box of rigid walls. Horizontal neighbours do not touch (gaps 0-0.2 mm, inside
// the Verlet skin, so they are listed), which gives about one touching contact per particle
// and three to five listed pairs, as in a poured packing (the LAMMPS comparison of this
// scene: 20,180 listed, 5,500-8,900 touching for 6,000 spheres). The columns are in static
// equilibrium, so a run measures the cost of a settled scene. Radii come from a fixed 64-bit
// linear congruential generator: the same scene on every machine.
#pragma once

#include "dem/scene.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace demefg::verification {

struct ColumnPacking {
    int count = 6000;                ///< particles
    double width = 0.060;            ///< box width [m] (3D: square base)
    double pitch = 2.6e-3;           ///< column spacing [m]
    double radius_min = 1.2e-3;      ///< [m]
    double radius_max = 1.3e-3;      ///< [m]
    double density = 2650.0;         ///< [kg/m^3]
    double normal_stiffness = 5.9e7; ///< contact k_n [N/m]
    double gravity = 9.81;           ///< [m/s^2]
};

/// Builds the scene with materials: 0 the grains, 1 the walls, each with the per-body normal
/// stiffness 2 k_n, so that every contact (the series stiffness of its two bodies) has k_n,
/// grain-grain and grain-wall alike; the caller sets shear_stiffness, friction, damping.
template <int D> dem::Scene<D> column_packing(const ColumnPacking& c) {
    dem::Scene<D> scene;
    scene.gravity = -c.gravity * Vec<D>::Unit(D - 1);
    dem::Material grain, wall;
    grain.normal_stiffness = wall.normal_stiffness = 2.0 * c.normal_stiffness;
    scene.materials = {grain, wall};
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    auto uniform = [&state] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) * 0x1p-53;
    };
    const int per_row = int(std::floor(c.width / c.pitch));
    const int columns = D == 3 ? per_row * per_row : per_row;
    std::vector<double> top(std::size_t(columns), 0.0); // top of each column so far [m]
    // Radii first, so each column's weight above a contact is known.
    std::vector<double> radius(std::size_t(c.count));
    for (auto& r : radius)
        r = c.radius_min + (c.radius_max - c.radius_min) * uniform();
    auto mass_of = [&](double r) { return dem::particle_mass<D>(c.density, r); };
    std::vector<double> weight_above(std::size_t(c.count), 0.0);
    for (int i = c.count - 1; i >= 0; --i) {
        const int above = i + columns;
        weight_above[std::size_t(i)] =
            above < c.count
                ? weight_above[std::size_t(above)] + mass_of(radius[std::size_t(above)]) * c.gravity
                : 0.0;
    }
    for (int i = 0; i < c.count; ++i) {
        const int col = i % columns, layer = i / columns;
        const double r = radius[std::size_t(i)];
        // Overlap with the body below carrying this particle and everything above it.
        const double carried = weight_above[std::size_t(i)] + mass_of(r) * c.gravity;
        const double overlap = carried / c.normal_stiffness;
        const double z = layer == 0 ? r - overlap : top[std::size_t(col)] + r - overlap;
        top[std::size_t(col)] = z + r;
        Vec<D> x;
        if constexpr (D == 3)
            x = Vec<3>((col % per_row + 0.5) * c.pitch, (col / per_row + 0.5) * c.pitch, z);
        else
            x = Vec<2>((col + 0.5) * c.pitch, z);
        scene.particles.add(x, Vec<D>::Zero(), r, mass_of(r));
    }
    const double w = per_row * c.pitch;
    scene.add_plane(Vec<D>::Zero(), Vec<D>::Unit(D - 1), Vec<D>::Zero(), 1);
    scene.add_plane(Vec<D>::Zero(), Vec<D>::Unit(0), Vec<D>::Zero(), 1);
    scene.add_plane(w * Vec<D>::Unit(0), -Vec<D>::Unit(0), Vec<D>::Zero(), 1);
    if constexpr (D == 3) {
        scene.add_plane(Vec<3>::Zero(), Vec<3>::Unit(1), Vec<3>::Zero(), 1);
        scene.add_plane(w * Vec<3>::Unit(1), -Vec<3>::Unit(1), Vec<3>::Zero(), 1);
    }
    return scene;
}

} // namespace demefg::verification
