// Cundall & Strack's nine-disc test (Geotechnique 29(1):47-65, 1979), as repeated in the
// thesis §6.4.2: the parameter block, the two tests, and the force at contact C per cycle.
//
// The experiment (thesis §6.4.2.1-2, quoting Cundall & Strack): "An assemblage of nine discs
// is sandwiched by two pairs of plates"; "the radii are 50 units, the density is 1000 units,
// and the normal and shear stiffness are k_n = k_s = 1.35 x 10^9 units"; "In Test 1, the
// enclosed facets travel at a velocity of 0.12 units, and stop after 40 cycles. In Test 2,
// the velocity reduces to 0.04 units, but the facets continue to move until the 120th cycle.
// As per Cundall and Strack (1979), both simulations continue to the 150th cycle, and use a
// time step Δt = 0.01525 units and damping coefficient of 0.1"; compared: "The normal
// contact force at point C (i.e., the contact of discs 4 and 5)" against the cycle number
// (thesis Fig. 6-13, which overlays the EFG-DE, PFC and Cundall & Strack curves; the text
// gives no value of the force).
//
// Reading of the text:
// - Walls: all four move inward, normal to themselves ("two pairs of plates ... bi-axial
//   compression"), each at the test's speed: the velocity is a step, on for the loading
//   cycles and zero after ("stop after 40 cycles"), so each wall's displacement is piecewise
//   linear and reaches 0.12 x 40 x Δt = 0.04 x 120 x Δt = 0.0732 in both tests.
// - Cycle: one calculation cycle of Cundall & Strack, i.e. one time step Δt (force-displacement
//   law at every contact, then the law of motion for every disc); cycle n is t = n Δt.
// - Layout: the thesis's text has no drawing; a 3 x 3 square lattice of touching discs in a
//   300 x 300 box, numbered row by row from the top left, is assumed (square_lattice.hpp), so
//   C joins the middle-left disc 4 and the centre disc 5. By the lattice's symmetry the
//   centre disc never moves and disc 4 moves only along x (thesis Fig. 6-14 shows its
//   vertical displacement staying at zero in the rigid-wall DEM run).
// - Mass: discs of unit thickness, m = rho pi r^2 = 7.854e6. The thesis's Δt = 0.01525 is then
//   one tenth of 2 sqrt(m/k_n) = 0.15255, the undamped limit of one disc on one spring, which
//   supports this convention (a checked test).
// - Friction never acts: with frictionless walls no contact shears (square_lattice.hpp), so
//   k_s and the friction coefficient drop out and each row and column is a chain of 3 discs
//   between two walls.
// - Damping: "damping coefficient of 0.1" is read three ways (damping.hpp). The text's only
//   quantitative clue is §6.4.2.4: for rigid plates "the curves coincide and approach an
//   equilibrium at the end of the simulation. This trendline agrees with the results
//   obtained in the DEM simulation (Figure 6-13)". The force at C in units of 1e7 at cycles
//   40, 120 and 150 (exact chain solution; in brackets |F_C(150) - F_eq| / F_eq against the
//   equilibrium F_eq = k_n x 0.0732 / 2 = 4.941; checked by a test):
//                              Test 1                          Test 2
//     reading                  40      120     150             40      120     150
//     c = beta k, beta = 0.1   5.7510  4.9410  4.9410 (1e-13)  1.9170  5.2110  4.9409 (2e-5)
//     2 zeta sqrt(m_c k), 0.1  5.1466  4.9180  4.9406 (8e-5)   1.7155  4.9747  4.9783 (8e-3)
//     C = alpha m, alpha = 0.1 5.3423  4.4652  5.2048 (5e-2)   1.7808  4.8616  5.1865 (5e-2)
//     undamped                 5.3564  4.4276  5.2433 (6e-2)   1.7855  4.8555  5.2044 (5e-2)
//   Only the stiffness-proportional dashpot (Cundall & Strack's contact damping, beta = 0.1 in
//   units of time: modal damping ratios beta omega_j / 2 = 0.50, 0.93, 1.21) lets both tests
//   settle by cycle 150; global damping alpha = 0.1 (ratios alpha / (2 omega_j) <= 0.005) leaves
//   them oscillating by 5%, and PFC's ratio zeta = 0.1 leaves Test 2 0.8% off. The text thus
//   supports beta = 0.1, but no printed value of the force at C decides it, so the readings
//   stay options (DampingReading). Under beta both loading curves end at the static force
//   plus the dashpots' share of the steady compression rate V/2 per contact:
//   F_C(40) = 4.941e7 + beta k 0.12/2 = 5.751e7 and F_C(120) = 4.941e7 + beta k 0.04/2 =
//   5.211e7, then relax to 4.941e7.
//
// The oracle: the exact solution of the chain (chain_exact.hpp, matrix exponential) and, for
// comparing a kernel with its own discretisation, the central-difference chain
// (chain_central_difference.hpp: first order in Δt with any dashpot, second order without;
// at Δt and under beta its force at C is off by 4.3% of F_eq at cycle 0, where the scheme's
// start v^{-1/2} = -(Δt/2) a(0) makes the dashpot at C pull, and by at most 2.6% after, just
// after the walls stop; it agrees to 5 digits at cycles 40, 120, 150); the static end state
// from the contact-spring network (network_equilibrium.hpp).
#pragma once

#include "oracles/nine_disc/chain.hpp"
#include "oracles/nine_disc/chain_history.hpp"
#include "oracles/nine_disc/damping.hpp"
#include "oracles/nine_disc/square_lattice.hpp"
#include "oracles/nine_disc/wall_programme.hpp"

#include <string>
#include <vector>

namespace demefg::oracle::nine_disc {

/// The thesis's values (§6.4.2.1-2), in Cundall & Strack's consistent units without names.
struct NineDiscParameters {
    double radius = 50.0;             ///< r
    double density = 1000.0;          ///< rho
    double thickness = 1.0;           ///< discs of unit thickness: m = rho pi r^2
    double normal_stiffness = 1.35e9; ///< k_n
    double shear_stiffness = 1.35e9;  ///< k_s (never acts: square_lattice.hpp)
    double time_step = 0.01525;       ///< Delta t, one calculation cycle
    double damping_coefficient = 0.1; ///< "damping coefficient of 0.1": beta, zeta or alpha
    int final_cycle = 150;            ///< both tests run to cycle 150
};

/// A test: every wall moves inward at wall_speed for loading_cycles cycles, then stops.
struct NineDiscTest {
    const char* name;
    double wall_speed;
    int loading_cycles;
};
inline constexpr NineDiscTest nine_disc_test_1{"Test 1", 0.12, 40};
inline constexpr NineDiscTest nine_disc_test_2{"Test 2", 0.04, 120};

/// m = rho pi r^2 t.
double nine_disc_mass(const NineDiscParameters& p);

/// 2 sqrt(m / k_n): the undamped central-difference limit of one disc on one spring.
double single_contact_critical_step(const NineDiscParameters& p);

/// Each wall's travel, wall_speed x loading_cycles x Delta t (the same 0.0732 for both tests).
double nine_disc_wall_travel(const NineDiscParameters& p, const NineDiscTest& test);

/// The chain of one row (or column): 3 discs of mass m, 4 contacts k_n, the damping reading
/// with value damping_coefficient.
Chain nine_disc_chain(const NineDiscParameters& p, DampingReading reading);

/// Both walls of a chain inward at wall_speed for loading_cycles Delta t, then at rest.
WallProgramme nine_disc_walls(const NineDiscParameters& p, const NineDiscTest& test);

SquareLattice nine_disc_lattice(const NineDiscParameters& p); ///< 3 x 3, radius r

/// Contact C, between discs 4 and 5: its index in lattice_contacts and in the row chain.
int contact_c_lattice_index(const NineDiscParameters& p);
int contact_c_chain_index(const NineDiscParameters& p);

enum class TimeScheme {
    exact,              ///< chain_exact.hpp, sampled at every cycle
    central_difference, ///< chain_central_difference.hpp with time step Delta t (forward wall
                        ///< velocity in the wall dashpots, as the DEM kernel's walls)
    central_difference_detected ///< the same with contacts acting only while overlapping
                                ///< (ContactActivation::while_overlapping): a DEM kernel's
                                ///< detection, so a touching-at-rest start has no force at cycle 0
};

/// The chain history at cycles 0..final_cycle (checked: every contact closed and
/// compressive; ContactOpenedError otherwise).
ChainHistory nine_disc_history(const NineDiscParameters& p, const NineDiscTest& test,
                               DampingReading reading, TimeScheme scheme);

/// Total (spring + dashpot) normal force at contact C over a history.
std::vector<double> contact_c_forces(const NineDiscParameters& p, const ChainHistory& history);

/// The static force at every contact after the wall travel of a test: k_n travel / 2 (two
/// walls closing by 2 travel over four springs in series).
double nine_disc_equilibrium_force(const NineDiscParameters& p, const NineDiscTest& test);

} // namespace demefg::oracle::nine_disc
