// The disc forces on the EFG boundary as point loads (thesis eq. 6.42-6.45, DESIGN §5): a
// DEM contact on the EFG wall pushes the disc with F (normal plus tangential part), so the
// body takes the reaction -F at the contact's material point X_H (efg_wall.hpp's locate),
// spread to the nodes as Phi(X_H)^T (-F), or, under the polyline rule (efg_boundary.hpp), as
// (1 - s) Phi(X_k)^T (-F) + s Phi(X_{k+1})^T (-F) (the same resultant and moment). By partition of
// unity (sum_I phi_I = 1) the nodal forces add up to -F: the pair's forces sum to zero to round-off
// (a test). The rolling torque of a model with rolling resistance is not transmitted (the coupled
// cases have none; a model with one is refused by the coupling).
#pragma once

#include "coupling/efg_wall.hpp"
#include "dem/contact_list.hpp"
#include "dem/particles.hpp"
#include "efg/point_load.hpp"

#include <Eigen/Dense>

namespace demefg::coupling {

/// The force [N] a contact puts on its particle: F_n n + F_t.
template <class Model> Vec2 force_on_particle(const dem::Contact<2, Model>& c) {
    Vec2 f = c.force.total * c.normal;
    if constexpr (Model::frictional) f += c.tangential.force;
    return f;
}

/// The state a step's contacts were evaluated in: the particles' centres and the wall's shape
/// at the force level (the solver's step() drifts both after evaluating).
struct ContactState {
    std::vector<Vec2> centres;
    std::vector<Vec2> vertices;
};

/// Adds weight * Phi(X_H)^T (-F) into `force_vector` (size 2N) for every contact of `contacts`
/// on the wall with scene index `wall_index`, each located with the centres and wall shape of
/// `state` (the ones it was evaluated with); returns the sum of the reactions -F [N]
/// (unweighted).
template <class Model>
Vec2 add_interface_loads(const EfgBoundaryWall& wall, int wall_index,
                         const dem::ContactList<2, Model>& contacts, const ContactState& state,
                         const dem::Particles<2>& particles, double weight,
                         Eigen::VectorXd& force_vector) {
    Vec2 resultant = Vec2::Zero();
    for (const auto& c : contacts) {
        if (c.kind != dem::PartnerKind::wall || c.partner != wall_index) continue;
        const auto i = std::size_t(c.particle);
        const Vec2 reaction = -force_on_particle(c);
        const BoundaryLocation at = EfgBoundaryWall::locate(
            c.point(state.centres[i], particles.radius[i]), c.feature, state.vertices);
        const EfgBoundary& b = wall.boundary();
        if (wall.rule() == ContactVelocityRule::polyline) {
            // (1 - s) of the reaction to X_k and s to X_{k+1}: the polyline's own point.
            const double s = at.fraction;
            efg::add_point_load(b.shape(at.segment), Vec2((1.0 - s) * weight * reaction),
                                force_vector);
            if (s > 0.0)
                efg::add_point_load(b.shape(at.segment + 1), Vec2(s * weight * reaction),
                                    force_vector);
        } else {
            efg::add_point_load(b.approximation(), b.material_point(at.segment, at.fraction),
                                Vec2(weight * reaction), force_vector);
        }
        resultant += reaction;
    }
    return resultant;
}

} // namespace demefg::coupling
