#include "oracles/nine_disc/cundall_strack_nine_disc.hpp"

#include "oracles/common/argument_checks.hpp"
#include "oracles/nine_disc/chain_central_difference.hpp"
#include "oracles/nine_disc/chain_exact.hpp"

#include <cmath>
#include <numbers>

namespace demefg::oracle::nine_disc {

using detail::require;
using detail::require_positive;

namespace {

constexpr int nine_disc_side = 3;
constexpr int contact_c_disc_a = 4, contact_c_disc_b = 5;

void validate(const NineDiscParameters& p) {
    require_positive("radius", p.radius);
    require_positive("density", p.density);
    require_positive("thickness", p.thickness);
    require_positive("normal stiffness", p.normal_stiffness);
    require_positive("time step", p.time_step);
    require(p.final_cycle >= 0, "final cycle", p.final_cycle, "[0, inf)");
}

} // namespace

double nine_disc_mass(const NineDiscParameters& p) {
    validate(p);
    return p.density * std::numbers::pi * p.radius * p.radius * p.thickness;
}

double single_contact_critical_step(const NineDiscParameters& p) {
    return 2.0 * std::sqrt(nine_disc_mass(p) / p.normal_stiffness);
}

double nine_disc_wall_travel(const NineDiscParameters& p, const NineDiscTest& test) {
    validate(p);
    return test.wall_speed * test.loading_cycles * p.time_step;
}

Chain nine_disc_chain(const NineDiscParameters& p, DampingReading reading) {
    return uniform_chain(nine_disc_side, nine_disc_mass(p), p.normal_stiffness,
                         Damping{reading, p.damping_coefficient});
}

WallProgramme nine_disc_walls(const NineDiscParameters& p, const NineDiscTest& test) {
    validate(p);
    require(test.loading_cycles >= 1, "loading cycles", test.loading_cycles, "[1, inf)");
    return inward_then_rest(test.wall_speed, test.loading_cycles * p.time_step);
}

SquareLattice nine_disc_lattice(const NineDiscParameters& p) {
    validate(p);
    return {nine_disc_side, p.radius};
}

int contact_c_lattice_index(const NineDiscParameters& p) {
    return lattice_contact_index(nine_disc_lattice(p), contact_c_disc_a, contact_c_disc_b);
}

int contact_c_chain_index(const NineDiscParameters& p) {
    return lattice_contacts(nine_disc_lattice(p))[std::size_t(contact_c_lattice_index(p))]
        .chain_contact;
}

ChainHistory nine_disc_history(const NineDiscParameters& p, const NineDiscTest& test,
                               DampingReading reading, TimeScheme scheme) {
    const Chain chain = nine_disc_chain(p, reading);
    const WallProgramme walls = nine_disc_walls(p, test);
    if (scheme == TimeScheme::exact)
        return ExactChainSolution(chain, walls).history(p.time_step, p.final_cycle);
    require(scheme == TimeScheme::central_difference ||
                scheme == TimeScheme::central_difference_detected,
            "time scheme", static_cast<double>(scheme),
            "{exact, central_difference, central_difference_detected}");
    if (scheme == TimeScheme::central_difference_detected)
        return central_difference_history(chain, walls, p.time_step, p.final_cycle,
                                          WallDashpotVelocity::forward, ContactCheck::closed,
                                          ContactActivation::while_overlapping);
    // The scheme's start v^{-1/2} = -(dt/2) a(0) gives the discs next to a wall a velocity away
    // from the centre when the wall dashpot pushes them at t = 0, so the interior dashpots pull
    // at cycle 0 (an O(dt) start artefact): only the overlaps are checked.
    return central_difference_history(chain, walls, p.time_step, p.final_cycle,
                                      WallDashpotVelocity::forward, ContactCheck::closed);
}

std::vector<double> contact_c_forces(const NineDiscParameters& p, const ChainHistory& history) {
    const int c = contact_c_chain_index(p);
    std::vector<double> forces;
    for (const auto& s : history)
        forces.push_back(s.total_force()[c]);
    return forces;
}

double nine_disc_equilibrium_force(const NineDiscParameters& p, const NineDiscTest& test) {
    const double travel = nine_disc_wall_travel(p, test);
    return chain_static_force(nine_disc_chain(p, DampingReading::none),
                              Eigen::Vector2d(travel, -travel));
}

} // namespace demefg::oracle::nine_disc
