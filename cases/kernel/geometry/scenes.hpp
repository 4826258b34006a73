// Seeded random sphere (disc) sets for the contact-detection studies and benchmarks: uniform,
// clustered, polydisperse (the thesis's sand and rubber), a 1:100 radius mixture, exactly
// touching lattices and near-touching pairs within a few ulps, far from the origin or not.
// The generator is a fixed 64-bit LCG mapped to [0, 1) by its top 53 bits, so a seed gives
// the same scene on every platform (std:: distributions are implementation-defined).
#pragma once

#include "geometry/vec.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace demefg::cases {

template <int D> struct SphereSet {
    std::string name;
    std::vector<Vec<D>> centres; ///< [m]
    std::vector<double> radii;   ///< [m]
    std::vector<unsigned char> fixed;
    std::size_t size() const { return centres.size(); }
};

/// Portable uniform random numbers (Knuth's MMIX LCG constants).
class Random {
  public:
    explicit Random(std::uint64_t seed) : state_(seed * 2862933555777941757ull + 3037000493ull) {}
    double uniform() { // [0, 1)
        state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
        return double(state_ >> 11) * 0x1p-53;
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    double normal(); ///< standard normal (Box-Muller)

  private:
    std::uint64_t state_;
};

/// The scene kinds of the studies.
enum class SceneKind {
    uniform,
    far_from_origin,
    clustered,
    polydisperse,
    ratio_100,
    lattice,
    near_touching
};
std::string scene_name(SceneKind kind);

/// About n spheres (discs for D = 2) of the given kind; ~10 % fixed (lattices: the bottom
/// layer), seeded. Solid fraction 0.5-0.6 where random, so many pairs overlap.
template <int D> SphereSet<D> make_scene(SceneKind kind, std::size_t n, std::uint64_t seed);

} // namespace demefg::cases
