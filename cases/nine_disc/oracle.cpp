// The nine-disc oracles (case nine-disc): the exact chain of the square lattice at every
// cycle, and the static equilibrium of the layout's contact spring network after the walls'
// travel (oracles/nine_disc).
#include "cases/framework/progress.hpp"
#include "cases/framework/study.hpp"
#include "cases/nine_disc/case.hpp"

#include "oracles/nine_disc/network_equilibrium.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace demefg::cases {

namespace nd = oracle::nine_disc;

namespace {

nd::DampingReading reading_of(NineDiscDamping d) {
    switch (d) {
    case NineDiscDamping::contact_stiffness_proportional:
        return nd::DampingReading::contact_stiffness_proportional;
    case NineDiscDamping::global_mass_proportional:
        return nd::DampingReading::global_mass_proportional;
    case NineDiscDamping::none:
        break;
    }
    return nd::DampingReading::none;
}

// The layout's touching pairs (centre distance within 1e-9 r of the radii's sum) and its wall
// contacts (column 0 left, column 2 right, row 0 top, row 2 bottom), as a spring network: k_n
// everywhere, k_s between discs when they have friction, none at the frictionless walls.
nd::SpringNetwork layout_network(const NineDiscSetup& s) {
    const NineDiscLayout& l = s.layout;
    const double tolerance = 1e-9 * s.block.radius;
    nd::SpringNetwork net;
    net.walls = 4;
    for (std::size_t i = 0; i < l.centre.size(); ++i)
        net.discs.push_back({l.centre[i], l.radius[i]});
    const double k_s = s.friction > 0 ? s.block.shear_stiffness : 0.0;
    for (int i = 0; i < int(l.centre.size()); ++i) {
        const auto& c = l.centre[std::size_t(i)];
        const double r = l.radius[std::size_t(i)];
        const bool touches[4] = {i % 3 == 0, i % 3 == 2, i / 3 == 0, i / 3 == 2};
        const Eigen::Vector2d normals[4] = {{-1, 0}, {1, 0}, {0, 1}, {0, -1}};
        for (int w = 0; w < 4; ++w)
            if (touches[w])
                net.contacts.push_back(
                    {i, nd::NetworkPartner::wall, w, normals[w], s.block.normal_stiffness, 0.0});
        for (int j = i + 1; j < int(l.centre.size()); ++j)
            if ((c - l.centre[std::size_t(j)]).norm() <= r + l.radius[std::size_t(j)] + tolerance)
                net.contacts.push_back({i, nd::NetworkPartner::disc, j, Eigen::Vector2d::Zero(),
                                        s.block.normal_stiffness, k_s});
    }
    return net;
}

} // namespace

NineDiscMeasurement run_nine_disc_oracle(const NineDiscSetup& s) {
    const auto t0 = std::chrono::steady_clock::now();
    NineDiscMeasurement out;
    // The exact chain history cannot be ticked from here; its phase is announced, and a
    // watchdog repeats the line while it runs (about 20 us a cycle; 5e4 cycles is seconds).
    PhaseProgress progress(
        "nine-disc oracle",
        {{"exact chain history (" + std::to_string(s.block.final_cycle) + " cycles)",
          double(s.block.final_cycle)},
         {"spring network equilibrium", 1.0}});
    if (!s.perturbed) {
        progress.begin(0);
        out.force_c = nd::contact_c_forces(
            s.block,
            nd::nine_disc_history(s.block, s.test, reading_of(s.damping), nd::TimeScheme::exact));
    }
    progress.begin(1);
    const nd::SpringNetwork net = layout_network(s);
    const double travel = nd::nine_disc_wall_travel(s.block, s.test);
    const nd::NetworkEquilibrium eq =
        nd::network_equilibrium(net, nd::inward_wall_displacements(travel));
    out.zero_energy_modes = eq.zero_energy_modes;
    for (std::size_t k = 0; k < net.contacts.size(); ++k) {
        const auto& c = net.contacts[k];
        NineDiscContactForce f;
        f.disc = c.disc;
        f.wall = c.partner_kind == nd::NetworkPartner::wall;
        f.partner = c.partner;
        f.normal = eq.normal[k];
        f.normal_force = eq.normal_force[k];
        f.tangential_force = eq.tangential_force[k];
        out.contacts.push_back(f);
    }
    out.max_tangential_ratio = max_tangential_ratio(out.contacts);
    out.wall_seconds = seconds_since(t0);
    return out;
}

double max_tangential_ratio(const std::vector<NineDiscContactForce>& contacts) {
    double ratio = 0;
    for (const auto& c : contacts)
        if (c.normal_force > 0)
            ratio = std::max(ratio, std::abs(c.tangential_force) / c.normal_force);
    return ratio;
}

ContactForceComparison compare_contact_forces(const std::vector<NineDiscContactForce>& kernel,
                                              const std::vector<NineDiscContactForce>& oracle) {
    // Key: (disc, partner) with the smaller disc first for disc pairs; the tangential force
    // on a along t is the same number seen from b (n and t both reverse, so does the force).
    auto key = [](const NineDiscContactForce& c) {
        if (c.wall) return std::make_pair(c.disc, 100 + c.partner);
        return std::make_pair(std::min(c.disc, c.partner), std::max(c.disc, c.partner));
    };
    auto name = [](std::pair<int, int> k) {
        return "(disc " + std::to_string(k.first + 1) + ", " +
               (k.second >= 100 ? "wall " + std::to_string(k.second - 100)
                                : "disc " + std::to_string(k.second + 1)) +
               ")";
    };
    std::map<std::pair<int, int>, const NineDiscContactForce*> by_key;
    double scale = 0;
    for (const auto& c : oracle) {
        by_key[key(c)] = &c;
        scale = std::max(scale, c.normal_force);
    }
    if (!(scale > 0)) throw std::runtime_error("nine-disc comparison: the oracle has no force");
    ContactForceComparison out;
    for (const auto& c : kernel) {
        const auto it = by_key.find(key(c));
        if (it == by_key.end())
            throw std::runtime_error("nine-disc comparison: the kernel's contact " + name(key(c)) +
                                     " is not in the oracle's network");
        out.normal = std::max(out.normal, std::abs(c.normal_force - it->second->normal_force));
        out.tangential =
            std::max(out.tangential, std::abs(c.tangential_force - it->second->tangential_force));
        ++out.matched;
    }
    if (out.matched != int(oracle.size()))
        throw std::runtime_error("nine-disc comparison: the kernel has " +
                                 std::to_string(out.matched) + " of the oracle's " +
                                 std::to_string(oracle.size()) + " contacts");
    out.normal /= scale;
    out.tangential /= scale;
    return out;
}

} // namespace demefg::cases
