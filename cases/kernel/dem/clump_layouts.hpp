// Clump layouts shared by the clump studies (study_clump_mass.cpp, study_clump_impact.cpp)
// and the clump unit test (verification/dem_clump.cpp): member discs placed from an overlap,
// and the conversion of a kernel clump to the oracle's plain structs. The overlap of two
// members of radii r1, r2 at centre distance d is 1 - d/(r1 + r2): 0 touching, 1 concentric.
#pragma once

#include "dem/clump_mass.hpp"
#include "oracles/exact_geometry/clump_area.hpp"

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace demefg::cases {

/// The kernel's members as the oracle's discs (same centres and radii, Eigen vectors).
inline std::vector<oracle::exact::ClumpDisc>
clump_to_oracle(const std::vector<dem::ClumpMember>& members) {
    std::vector<oracle::exact::ClumpDisc> out;
    out.reserve(members.size());
    for (const auto& m : members)
        out.push_back({Eigen::Vector2d(m.centre.x(), m.centre.y()), m.radius});
    return out;
}

/// Two members of radii r1, r2 with overlap o = 1 - d/(r1 + r2), the pair's axis at `angle`
/// [rad], the first centred at `at`.
inline std::vector<dem::ClumpMember> clump_pair(double r1, double r2, double overlap, double angle,
                                                const Vec<2>& at) {
    const double d = (1.0 - overlap) * (r1 + r2);
    return {{at, r1}, {at + d * Vec<2>(std::cos(angle), std::sin(angle)), r2}};
}

/// A chain: each member overlaps the previous by `overlap`, the chain turning by `turn` [rad]
/// at each link, the first member centred at `at`.
inline std::vector<dem::ClumpMember> clump_chain(const std::vector<double>& radii, double overlap,
                                                 double turn, const Vec<2>& at) {
    std::vector<dem::ClumpMember> m{{at, radii[0]}};
    double direction = 0.3;
    for (std::size_t k = 1; k < radii.size(); ++k) {
        const double d = (1.0 - overlap) * (radii[k - 1] + radii[k]);
        m.push_back(
            {m.back().centre + d * Vec<2>(std::cos(direction), std::sin(direction)), radii[k]});
        direction += turn;
    }
    return m;
}

/// A ring of n equal discs of radius r around `at`, neighbours overlapping by `overlap` (a
/// hole in the middle while the ring's discs do not reach the centre).
inline std::vector<dem::ClumpMember> clump_ring(int n, double r, double overlap, const Vec<2>& at) {
    constexpr double pi = std::numbers::pi;
    const double d = (1.0 - overlap) * 2.0 * r;    // neighbour centre distance
    const double R = d / (2.0 * std::sin(pi / n)); // ring radius
    std::vector<dem::ClumpMember> m;
    for (int k = 0; k < n; ++k)
        m.push_back({at + R * Vec<2>(std::cos(2 * pi * k / n), std::sin(2 * pi * k / n)), r});
    return m;
}

} // namespace demefg::cases
