// What a contact model sees of one contact at one step: the geometry from the narrow phase
// and the relative motion of the two surfaces at the contact point. Velocities are the
// lagged half-step ones of the leapfrog (v^{n-1/2}, omega^{n-1/2}), so dt * relative_velocity
// is exactly the relative displacement of the contact point from step n-1 to n.
#pragma once

#include "dem/spin.hpp"
#include "geometry/vec.hpp"

namespace demefg::dem {

template <int D> struct ContactKinematics {
    double overlap = 0.0;           ///< delta > 0 [m]
    Vec<D> normal = Vec<D>::Zero(); ///< unit, from the partner towards the particle
    Vec<D> point = Vec<D>::Zero();  ///< contact point (mid-overlap) [m]
    /// Velocity of the particle's surface relative to the partner's at the contact point,
    /// spins included [m/s].
    Vec<D> relative_velocity = Vec<D>::Zero();
    double overlap_rate = 0.0;   ///< d delta/dt = -relative_velocity . normal [m/s]
    double branch_length = 0.0;  ///< |contact point - particle centre| [m] (torque arm)
    double partner_branch = 0.0; ///< the same for the partner (0 for a wall) [m]
    double dt = 0.0;             ///< [s]
    /// omega_i - omega_j (the partner's 0 for a wall) [rad/s]; set for models with spin.
    Spin<D> relative_spin = zero_spin<D>();
    /// Whether the sub-models fill their energy outputs (strain_energy, slip_work): the
    /// solver asks for them only when it keeps the energy ledger (track_energy).
    bool energy = true;
};

} // namespace demefg::dem
