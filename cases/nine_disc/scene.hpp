// The nine-disc scene shared by the rigid-wall run (kernel.cpp) and the deformable-plate run
// (coupled_run.cpp): materials, discs, the four walls in the network's order (left, right,
// top, bottom; the left one supplied by the caller), and the measurement of contact C and of
// the final contacts.
#pragma once

#include "cases/nine_disc/case.hpp"

#include "dem/contact_model/dispatch.hpp"
#include "dem/scene.hpp"
#include "dem/solver.hpp"

#include <functional>
#include <vector>

namespace demefg::cases {

/// The contact laws of the nine-disc runs: Hooke with the stiffness-proportional dashpot or
/// none, without or with the disc-disc shear springs.
using NineDiscModels = dem::ModelList<
    dem::ContactModel<dem::normal::Hooke, dem::damping::StiffnessProportional>,
    dem::ContactModel<dem::normal::Hooke, dem::damping::None>,
    dem::ContactModel<dem::normal::Hooke, dem::damping::StiffnessProportional,
                      dem::tangential::LinearHistory>,
    dem::ContactModel<dem::normal::Hooke, dem::damping::None, dem::tangential::LinearHistory>>;

/// The setup's contact law in NineDiscModels: Hooke, the dashpot if damping is
/// stiffness-proportional, the shear springs if the discs have friction.
dem::ContactModelSpec nine_disc_contact_model(const NineDiscSetup& setup);

/// Fills `scene` from the setup: material 0 the discs', 1 the walls' (frictionless), the
/// discs 1..9, and the walls moving inward at the test's speed; `add_left` adds the left
/// wall (scene wall 0) and returns it. Returns the four walls.
std::vector<dem::Wall<2>*>
build_nine_disc_scene(const NineDiscSetup& setup, dem::Scene<2>& scene,
                      const std::function<dem::Wall<2>*(dem::Scene<2>&)>& add_left);

/// The default left wall: the plane x = layout.left moving at +wall_speed.
dem::Wall<2>* add_left_plane(const NineDiscSetup& setup, dem::Scene<2>& scene);

/// The solver options of a setup (dt, no skin, global damping if chosen).
dem::SolverOptions nine_disc_solver_options(const NineDiscSetup& setup);

/// After a step: the normal force at contact C (discs 4 and 5) appended to out.force_c, and
/// the sliding disc-disc contacts counted.
template <class Model>
void record_contact_c(const dem::Solver<2, Model>& solver, int cycle, NineDiscMeasurement& out) {
    double f = 0.0; // contact C: discs 4 and 5, indices 3 and 4
    for (const auto& c : solver.contacts()) {
        if (c.kind == dem::PartnerKind::particle && c.particle == 3 && c.partner == 4)
            f = c.force.total;
        if constexpr (Model::frictional)
            if (c.kind == dem::PartnerKind::particle && c.tangential.sliding) {
                ++out.sliding_contact_cycles;
                out.last_sliding_cycle = cycle;
            }
    }
    out.force_c.push_back(f);
}

/// The final contacts (out.contacts) and their largest |F_t| / F_n.
template <class Model>
void record_final_contacts(const dem::Solver<2, Model>& solver, NineDiscMeasurement& out) {
    for (const auto& c : solver.contacts()) {
        NineDiscContactForce k;
        k.disc = c.particle;
        k.wall = c.kind == dem::PartnerKind::wall;
        k.partner = c.partner;
        k.normal = -c.normal; // the kernel's normal points from the partner to the particle
        k.normal_force = c.force.total;
        if constexpr (Model::frictional) {
            const Eigen::Vector2d t(-k.normal.y(), k.normal.x());
            k.tangential_force = c.tangential.force.dot(t);
        }
        out.contacts.push_back(k);
    }
    out.max_tangential_ratio = max_tangential_ratio(out.contacts);
}

} // namespace demefg::cases
