// The energy ledger (thesis §5.4.2-5.4.3, eq. 5.39-5.41): where the energy of the scene is
// at a time level, and what left it. Their sum stays equal to the initial energy up to the
// integrator's error (a test). All energies in J (2D: per thickness of the scene). The
// dissipated and boundary terms are sums of per-contact increments the solver computes once
// (Solver::contact_work, ::ended_work), so a case that splits them by contact adds up to
// these totals. Each is a trapezoid of the contact's power between the integer levels, with
// the velocities at the levels (v^n the mean of the half steps): the balance then holds to
// second order in dt. Slip is booked as the work the tangential force takes from the pair
// less what the shear spring stores (a contact that ends releases its spring's energy into
// slip); the sub-model's own slip_work is the Jenkins element's along the step's
// displacement path, which lags the leapfrog's work by half a step (first order).
#pragma once

namespace demefg::dem {

struct EnergyLedger {
    double kinetic = 0.0;           ///< translational, (1/2) m v^2 at the integer time level
    double rotational = 0.0;        ///< (1/2) I omega^2 at the integer time level
    double potential = 0.0;         ///< -m g . x (gravitational, relative to the origin)
    double strain = 0.0;            ///< stored in the normal contact springs
    double tangential_strain = 0.0; ///< stored in the shear springs
    double dashpot = 0.0;           ///< dissipated by the normal dashpots so far (>= 0)
    double slip = 0.0;              ///< dissipated by Coulomb sliding so far (>= 0)
    double rolling_strain = 0.0;    ///< stored in the rolling springs
    double rolling = 0.0;           ///< dissipated by rolling resistance so far (>= 0)
    double body_damping = 0.0;      ///< dissipated by global and local damping so far (>= 0)
    double boundary_work = 0.0;     ///< work done on the particles by moving walls so far

    /// Everything in the scene plus everything that left it, minus the work put in by walls:
    /// constant in exact arithmetic.
    double total() const {
        return kinetic + rotational + potential + strain + tangential_strain + dashpot + slip +
               rolling_strain + rolling + body_damping - boundary_work;
    }
};

} // namespace demefg::dem
