// Seeded random sphere sets for the contact-detection studies (see
// cases/kernel/geometry/scenes.hpp).
#include "cases/kernel/geometry/scenes.hpp"

#include <cmath>
#include <stdexcept>

namespace demefg::cases {

double Random::normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform(); // u1 in (0, 1]
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

std::string scene_name(SceneKind kind) {
    switch (kind) {
    case SceneKind::uniform:
        return "uniform";
    case SceneKind::far_from_origin:
        return "far_from_origin";
    case SceneKind::clustered:
        return "clustered";
    case SceneKind::polydisperse:
        return "polydisperse";
    case SceneKind::ratio_100:
        return "ratio_1_100";
    case SceneKind::lattice:
        return "lattice_touching";
    case SceneKind::near_touching:
        return "near_touching";
    }
    return "unknown";
}

namespace {

/// Volume of a sphere (D = 3) or area of a disc (D = 2) [m^D].
template <int D> double measure(double r) {
    return D == 3 ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r;
}

/// Side of the cube holding spheres of total measure `solid` at solid fraction `phi` [m].
template <int D> double box_side(double solid, double phi) {
    return std::pow(solid / phi, 1.0 / D);
}

template <int D> Vec<D> uniform_point(Random& rng, double side) {
    Vec<D> x;
    for (int k = 0; k < D; ++k)
        x[k] = rng.uniform(0.0, side);
    return x;
}

template <int D> Vec<D> unit_vector(Random& rng) {
    for (;;) {
        Vec<D> v;
        for (int k = 0; k < D; ++k)
            v[k] = rng.normal();
        const double n = v.norm();
        if (n > 1e-3) return v / n;
    }
}

template <int D> void random_fixed(SphereSet<D>& s, Random& rng) {
    s.fixed.resize(s.size());
    for (auto& f : s.fixed)
        f = rng.uniform() < 0.1 ? 1 : 0;
}

} // namespace

template <int D> SphereSet<D> make_scene(SceneKind kind, std::size_t n, std::uint64_t seed) {
    Random rng(seed + 1000 * std::uint64_t(kind) + 7 * std::uint64_t(D));
    SphereSet<D> s;
    s.name = scene_name(kind);
    const double r0 = 1e-3; // 1 mm, the thesis's bead scale
    switch (kind) {
    case SceneKind::uniform:
    case SceneKind::far_from_origin: {
        const double side = box_side<D>(double(n) * measure<D>(r0), 0.5);
        const double offset = kind == SceneKind::far_from_origin ? 1e6 : 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            s.centres.push_back(uniform_point<D>(rng, side) + Vec<D>::Constant(offset));
            s.radii.push_back(r0);
        }
        break;
    }
    case SceneKind::clustered: {
        // 8 dense clusters (solid fraction ~0.5 near their centres) in a box 50 times the side
        // of the uniform scene: mostly empty space, which the grid's cell cap must handle.
        const double side = box_side<D>(double(n) * measure<D>(r0), 0.5);
        const int clusters = 8;
        std::vector<Vec<D>> centre;
        for (int c = 0; c < clusters; ++c)
            centre.push_back(uniform_point<D>(rng, 50.0 * side));
        const double sigma = 0.5 * side / std::pow(double(clusters), 1.0 / D);
        for (std::size_t i = 0; i < n; ++i) {
            Vec<D> x = centre[i % clusters];
            for (int k = 0; k < D; ++k)
                x[k] += sigma * rng.normal();
            s.centres.push_back(x);
            s.radii.push_back(r0);
        }
        break;
    }
    case SceneKind::polydisperse:
    case SceneKind::ratio_100: {
        // Sand 2.4-2.6 mm with rubber 4-5.5 mm (thesis ch. 3-4), 80/20 by count; or 3 % large
        // 5 mm with 0.05 mm fines (radius ratio 1:100).
        double solid = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            double r;
            if (kind == SceneKind::polydisperse)
                r = rng.uniform() < 0.8 ? rng.uniform(2.4e-3, 2.6e-3) : rng.uniform(4e-3, 5.5e-3);
            else
                r = (i % 33 == 0) ? 5e-3 : 5e-5;
            s.radii.push_back(r);
            solid += measure<D>(r);
        }
        const double side = box_side<D>(solid, kind == SceneKind::polydisperse ? 0.6 : 0.5);
        for (std::size_t i = 0; i < n; ++i)
            s.centres.push_back(uniform_point<D>(rng, side));
        break;
    }
    case SceneKind::lattice: {
        // Square (cubic) lattice, spacing 2r with r = 2^-10 m, offset 1e6 m: every coordinate
        // 1e6 + i 2^-9 is a double, so each neighbour pair touches exactly (d = r_i + r_j).
        const double r = 0x1p-10;
        const auto m = std::size_t(std::ceil(std::pow(double(n), 1.0 / D)));
        std::size_t idx[3] = {0, 0, 0};
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t rest = i;
            for (int k = 0; k < D; ++k) {
                idx[k] = rest % m;
                rest /= m;
            }
            Vec<D> x;
            for (int k = 0; k < D; ++k)
                x[k] = 1e6 + double(idx[k]) * 2.0 * r;
            s.centres.push_back(x);
            s.radii.push_back(r);
            s.fixed.push_back(idx[D - 1] == 0 ? 1 : 0); // the bottom layer is fixed
        }
        return s;
    }
    case SceneKind::near_touching: {
        // n/2 isolated pairs at a distance (r_i + r_j)(1 + k 2^-52), k in -4..4, before the
        // rounding of the second centre: touching within a few ulps, either side.
        const double spacing = 1e-2; // pair extent <= 6 mm
        const auto m = std::size_t(std::ceil(std::pow(double(n / 2 + 1), 1.0 / D)));
        for (std::size_t p = 0; 2 * p + 1 < n + 1 && s.size() + 2 <= n; ++p) {
            Vec<D> base;
            std::size_t rest = p;
            for (int k = 0; k < D; ++k) {
                base[k] = double(rest % m) * spacing + rng.uniform(0.0, 1e-3);
                rest /= m;
            }
            const double ri = rng.uniform(0.5e-3, 1.5e-3), rj = rng.uniform(0.5e-3, 1.5e-3);
            const int k = int(rng.uniform() * 9.0) - 4;
            const double distance = (ri + rj) * (1.0 + double(k) * 0x1p-52);
            s.centres.push_back(base);
            s.radii.push_back(ri);
            s.centres.push_back(Vec<D>(base + distance * unit_vector<D>(rng)));
            s.radii.push_back(rj);
        }
        break;
    }
    }
    random_fixed(s, rng);
    return s;
}

template SphereSet<2> make_scene<2>(SceneKind, std::size_t, std::uint64_t);
template SphereSet<3> make_scene<3>(SceneKind, std::size_t, std::uint64_t);

} // namespace demefg::cases
