// The linear chain (chain.hpp) advanced by the DEM's central-difference scheme, so that a DEM
// kernel can be compared with its own discretisation at round-off, and the exact solution
// (chain_exact.hpp) measures the time-step error of both.
//
// The scheme of Cundall & Strack (1979), velocities at half steps, each dashpot seeing the
// lagged velocity v^{n-1/2} (the convention of a kernel whose stability limit is
// k dt^2 + 2 c dt < 4 m):
//   F^n       = K delta(u^n, w^n) + C delta'(v^{n-1/2}, W^n)    contact forces at level n
//   v^{n+1/2} = v^{n-1/2} + dt M^-1 (-G_u^T F^n - g v^{n-1/2})
//   u^{n+1}   = u^n + dt v^{n+1/2}
//   w^{n+1}   = w^n + dt W^{n+1/2}                              walls moved by their velocity
// started as such a kernel starts: v^{-1/2} = v(0) - (dt/2) a(0), with a(0) from the
// dashpots seeing v(0) = 0. The wall velocity W^n the dashpots see is a choice (below); the
// wall moves over step n with W^{n+1/2}, the velocity of the phase that holds [t_n, t_{n+1}).
//
// Accuracy: the lagged dashpot velocity is v(t_n) - (dt/2) a(t_n) + O(dt^2), a local defect of
// O(dt^3) per step in x^{n+1} - 2 x^n + x^{n-1}, which accumulates over t/dt steps to a global
// error O(dt): with any dashpot (contact or global) the scheme is first order. A wall
// velocity jump (start, stop) makes a wall dashpot force jump; the one-sided value at that
// step is one O(dt^2) defect, again O(dt) globally. Without damping the scheme is the
// second-order leapfrog (defect O(dt^4) per step; the kinks of w(t) leave one O(dt^3) defect
// each): global error O(dt^2).
#pragma once

#include "oracles/nine_disc/chain.hpp"
#include "oracles/nine_disc/chain_history.hpp"
#include "oracles/nine_disc/wall_programme.hpp"

namespace demefg::oracle::nine_disc {

/// Which wall velocity W^n the wall contacts' dashpots see at step n.
enum class WallDashpotVelocity {
    forward, ///< W^{n+1/2}, the velocity the wall carries into the step (a kernel whose walls
             ///< store their current velocity and are moved after the force evaluation)
    lagged   ///< W^{n-1/2} = (w^n - w^{n-1})/dt, as for the discs (W^{-1/2} = 0: the walls
             ///< rest before t = 0)
};

/// When a contact acts. `always`: the linear chain, every contact closed from t = 0 (at zero
/// overlap a dashpot already pushes or pulls). `while_overlapping`: a contact acts only at the
/// steps where its overlap is > 0, as a DEM kernel detects contacts (its spring and dashpot
/// both zero otherwise): the convention of the kernel the chain is compared with, whose
/// touching-at-rest start has no contact at step 0.
enum class ContactActivation { always, while_overlapping };

/// Samples at t_n = n dt, n = 0..cycles: u^n, v^{n-1/2}, w^n, W^n and F^n as the scheme used
/// them. Every phase must last a whole number of steps (std::invalid_argument otherwise); the
/// history is checked by require_contacts_closed (ContactOpenedError).
ChainHistory
central_difference_history(const Chain& chain, const WallProgramme& programme, double dt,
                           int cycles,
                           WallDashpotVelocity wall_velocity = WallDashpotVelocity::forward,
                           ContactCheck check = ContactCheck::closed_and_compressive,
                           ContactActivation activation = ContactActivation::always);

} // namespace demefg::oracle::nine_disc
