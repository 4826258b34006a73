// A pour, the kernel's dense multi-contact frictional scene: N polydisperse grains (radii
// r (1 + 0.1 u), u uniform in [-1, 1) from a seeded splitmix64), discs (D = 2) or spheres
// (D = 3), released from a loose square (cubic) lattice of spacing 2.4 r with seeded random
// velocities of up to 0.3 m/s per component, fall under gravity into an open box of plane
// walls (floor and sides, at rest), collide, bounce, slide and pile up on the floor:
//
//        |  o   o   o   o   o  |      lattice spacing a = 2.4 r, gap to the walls >= 0.1 r
//        |  o   o   o   o   o  |      g = 9.81 m/s^2 downwards (-y in 2D, -z in 3D)
//        |  o   o   o   o   o  |
//        |_____________________|      floor y = 0 (z = 0), sides x = 0, x = L (y = 0, y = L)
//
// The contact law: hooke (k_n from the overlap 0.05 r at 1 m/s on a wall) + viscous dashpot
// (zeta = 0.3) + linear_history (k_t = (2/7) k_n, mu = 0.5, tangential dashpot eta_t = 0.5 eta_n)
// + epsd rolling resistance (mu_r = 0.1, eta_r = 0.3), the same for grains and walls. Everything
// is deterministic: the lattice, radii and velocities follow from the seed alone.
// Used by the study dem.pour_energy.
#pragma once

#include "dem/energy_ledger.hpp"

namespace demefg::cases {

/// zeta of the pour's normal dashpot (grains and walls) [-].
constexpr double pour_damping_ratio = 0.3;

/// One pour: what is poured and for how long.
struct Pour {
    int dimension = 3;          ///< 2: discs, 3: spheres
    int particles = 1000;       ///< N
    int columns = 10;           ///< lattice sites along each horizontal direction
    double window = 0.04;       ///< physical time simulated after release [s]
    double skin_fraction = 0.2; ///< Verlet skin of the pair list (a cost parameter only)
};

/// What a run of the pour measured.
struct PourRun {
    dem::EnergyLedger start; ///< the ledger at t = 0 (the first time level)
    dem::EnergyLedger end;   ///< at t = window
    /// Mechanical energy above the grains at rest on the floor at release, sum over grains of
    /// m g (h_i - r_i) + (1/2) m |v_i|^2 [J] (2D: per thickness): from the initial state alone,
    /// the same for every dt.
    double available_energy = 0;
    long particles = 0;
    long steps = 0;
    long contacts_end = 0, contacts_max = 0; ///< grain-grain and grain-wall contacts
    long sliding_end = 0, sliding_max = 0;   ///< contacts at the Coulomb limit
    long rolling_mobilised_end = 0;          ///< contacts at the rolling limit mu_r R_r N
    long contacts_closed = 0;                ///< contacts that ended in the window
    double wall_seconds = 0;
};

/// The smallest critical step of the pour's contacts, dt_crit [s]: the lightest grain
/// (r = 0.9 r_mean) on a wall (the stiffest and lightest pair: a grain pair has half the series
/// stiffness on at least half that mass), the smallest of the normal spring with its dashpot,
/// the shear spring with the tangential dashpot on (2/7 or 1/3) m, and the rolling spring.
double pour_critical_step(int dimension);

/// Run the pour at the step dt [s] (the window must be a whole number of steps to 1e-9).
PourRun pour_run(const Pour& pour, double dt);

} // namespace demefg::cases
