// The contact list: one entry per touching pair (or particle-wall feature), rebuilt in place
// every step (its storage is kept, so the step loop allocates nothing once the list has grown
// to its working size). A contact carries, while it lasts, the pair parameters built when it
// opened and the history its model keeps (shear spring, ...): the solver generates contacts
// in a deterministic order (contact_before) and finds each one's predecessor in the last
// step's list by one merge pass, before the model evaluates it.
#pragma once

#include "dem/contact_model/contact_model.hpp"
#include "geometry/vec.hpp"

#include <type_traits>
#include <vector>

namespace demefg::dem {

enum class PartnerKind : unsigned char { particle, wall };

/// The friction part of a contact's energy bookkeeping, kept only by models with spin: the
/// power the tangential force and the rolling torque take from the pair at the last integer
/// level [W] and the energies of the shear and rolling springs there [J].
struct FrictionLedger {
    double power = 0.0;
    double strain = 0.0;
    double rolling_power = 0.0;
    double rolling_strain = 0.0;
};
struct NoFrictionLedger {};

/// The key and state of one contact under the contact model `Model`.
template <int D, class Model> struct Contact {
    int particle = 0; ///< the particle i (never fixed when the partner is a wall)
    int partner = 0;  ///< particle j > i, or the wall's index in the scene
    int feature = 0;  ///< the wall feature touched (0 for a particle partner)
    PartnerKind kind = PartnerKind::particle;
    double overlap = 0.0;           ///< [m]
    double overlap_rate = 0.0;      ///< d overlap / dt from the lagged velocities [m/s]
    Vec<D> normal = Vec<D>::Zero(); ///< from partner to particle
    typename Model::Pair pair;      ///< parameters, from the materials when the contact opened
    NormalForce force;              ///< the normal part of this step's evaluation
    [[no_unique_address]] typename Model::tangential_type::template Output<D> tangential;
    [[no_unique_address]] typename Model::rolling_type::template Output<D> rolling;
    [[no_unique_address]] typename Model::template History<D> history; ///< kept across steps
    long steps_in_contact = 0; ///< consecutive steps this pair has been in contact
    /// Energy bookkeeping (track_energy): the dashpot's and the wall's power at the last
    /// integer level [W], for the trapezoid of the next step.
    double dashpot_power = 0.0, wall_power = 0.0;
    [[no_unique_address]] std::conditional_t<Model::needs_spin, FrictionLedger, NoFrictionLedger>
        friction_ledger;

    /// Contact point (mid-overlap, on the line from the particle's centre along -normal) [m].
    Vec<D> point(const Vec<D>& particle_centre, double particle_radius) const {
        return particle_centre - (particle_radius - 0.5 * overlap) * normal;
    }
};

/// One contact's energy increments of the last step (trapezoidal between levels n-1 and
/// n) [J]: what its dashpot dissipated and what the wall did on the particle. The ledger's
/// totals are their sums.
struct ContactWork {
    double dashpot = 0.0;
    double boundary = 0.0;
    /// Frictional models: the work the tangential force took from the pair in the step
    /// (trapezoidal, as the dashpot's) less what the shear spring stored; the slip
    /// dissipation as the ledger books it.
    double slip = 0.0;
    /// Models with rolling resistance: the same for the rolling torque (its dashpot and its
    /// plastic rotation together).
    double rolling = 0.0;
};

template <int D, class Model> using ContactList = std::vector<Contact<D, Model>>;

/// The list order: by particle, then walls before particle partners, then partner index,
/// then wall feature — the order the solver generates contacts in.
template <class A, class B> bool contact_before(const A& a, const B& b) {
    if (a.particle != b.particle) return a.particle < b.particle;
    if (a.kind != b.kind) return a.kind == PartnerKind::wall;
    if (a.partner != b.partner) return a.partner < b.partner;
    return a.feature < b.feature;
}

} // namespace demefg::dem
