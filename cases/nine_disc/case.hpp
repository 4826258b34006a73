// Case `nine-disc`: Cundall & Strack's nine discs between four rigid walls moving inward, or
// with the left wall replaced by the deformable EFG plate (thesis §6.4.2). See
// cases/nine_disc/case.cpp for the case card.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/parameters.hpp"
#include "cases/nine_disc/plate.hpp"
#include "oracles/nine_disc/cundall_strack_nine_disc.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace demefg::cases {

Parameters nine_disc_parameters();

/// The damping of a run: the stiffness-proportional contact dashpot c = beta k (Cundall &
/// Strack's contact damping), Cundall & Strack's global (mass-proportional) damping alpha m,
/// or none; the value is the parameter block's damping_coefficient.
enum class NineDiscDamping { contact_stiffness_proportional, global_mass_proportional, none };

/// Disc centres and radii (discs 1..9 row by row from the top left) and the four walls in the
/// network's order (left, right, top, bottom): a plane at x = left, x = right, y = top,
/// y = bottom, or, where `*_comb` has vertices, a polyline (layout.cpp). The discs touching
/// each wall at the start: those of column 0, column 2, row 0 and row 2.
struct NineDiscLayout {
    std::vector<Eigen::Vector2d> centre;
    std::vector<double> radius;
    double left = 0, right = 0, top = 0, bottom = 0;
    std::vector<Eigen::Vector2d> right_comb, bottom_comb;
};

/// The left wall: the rigid plane, or the EFG plate of the deformable variant (plate.hpp).
enum class NineDiscLeftWall { rigid, efg_plate };

/// The deformable variant's plate and its coupling (coupled_run.cpp).
struct NineDiscPlateSetup {
    NineDiscPlateParameters plate;
    /// moving: the plate's supports translate with the left wall (the plate rides along, U
    /// relative to them); fixed: they stay where they are.
    bool supports_move = true;
    std::string contact_velocity = "polyline"; ///< coupling::ContactVelocityRule
    double newmark_gamma = 0.5, newmark_beta = 0.25;
    int substeps = 1; ///< DEM cycles per EFG step (divides final_cycle)
    bool check_interface_stability = true;
};

struct NineDiscSetup {
    oracle::nine_disc::NineDiscParameters block; ///< radius, density, k_n, k_s, dt, damping, cycles
    oracle::nine_disc::NineDiscTest test = oracle::nine_disc::nine_disc_test_1;
    NineDiscDamping damping = NineDiscDamping::contact_stiffness_proportional;
    bool perturbed = false;
    double radius_perturbation = 0; ///< radii r (1 + p u), u uniform in [-1, 1]
    unsigned long long seed = 1;
    double friction = 0;   ///< between discs (the walls are frictionless)
    NineDiscLayout layout; ///< built from the above
    NineDiscLeftWall left_wall = NineDiscLeftWall::rigid;
    NineDiscPlateSetup plate; ///< left_wall = efg_plate
};

NineDiscSetup nine_disc_setup(const Parameters& params);

/// The square lattice: discs of radius r touching in a 2 n r box (oracles/nine_disc).
NineDiscLayout square_nine_disc_layout(double radius);

/// The perturbed layout: radii r (1 + p u_i) from a seeded generator (splitmix64, portable),
/// placed so that every disc touches its left and upper neighbours: the first row against the
/// top wall (a plane), the first column against the left wall (a plane), each other disc on
/// its two neighbours. The right and bottom walls are combs: polylines with one flat tooth
/// (+-0.6 r_i about the disc's centre) touching each disc of the last column (row), the
/// teeth joined behind the discs, clear of them by more than 0.16 r; they translate inward
/// as a plane would. Every contact of the square lattice exists and the layout is
/// force-free.
NineDiscLayout perturbed_nine_disc_layout(double radius, double perturbation,
                                          unsigned long long seed);

/// One contact at the end of a run: disc a (0-based) with disc or wall b; n from a towards b;
/// the normal force (compressive > 0) and the tangential force on a along t = (-n_y, n_x).
struct NineDiscContactForce {
    int disc = 0;
    bool wall = false;
    int partner = 0; ///< disc (0-based) or wall (0 left, 1 right, 2 top, 3 bottom)
    Eigen::Vector2d normal = Eigen::Vector2d::Zero();
    double normal_force = 0, tangential_force = 0;
};

/// The plate's x-displacement u^h_x at its nodes at one cycle (relative to its supports),
/// in the thesis's node numbering (plate.hpp).
struct PlateSnapshot {
    int cycle = 0;
    std::vector<double> displacement_x;
};

struct NineDiscMeasurement {
    std::vector<double> force_c; ///< normal force at contact C (discs 4-5) at cycles 0..final
    std::vector<double> disc4_vertical;         ///< y of disc 4 minus its start, cycles 0..final
    std::vector<NineDiscContactForce> contacts; ///< at the final cycle (perturbed: all)
    double max_tangential_ratio = 0;            ///< max |F_t|/F_n at the final cycle
    long sliding_contact_cycles = 0;            ///< kernel: contact-cycles at the Coulomb cap
    int last_sliding_cycle = -1;                ///< kernel: the last cycle any slid (-1: none)
    std::optional<double> ledger_drift;         ///< kernel: |dE| / boundary work
    int zero_energy_modes = 0;                  ///< network oracle
    // The deformable variant: the plate at cycles 10, 40 and the last (when reached), the
    // coupled contact's stable-step estimate and its point inverse mass g.
    std::vector<PlateSnapshot> plate_snapshots;
    std::optional<double> interface_stable_step, interface_inverse_mass;
    double wall_seconds = 0;
};

/// The kernel run (throws dem::InstabilityError on a blow-up); the deformable variant runs
/// the coupled EFG-DE scheme (run_nine_disc_coupled).
NineDiscMeasurement run_nine_disc_dem(const NineDiscSetup& setup);
NineDiscMeasurement run_nine_disc_coupled(const NineDiscSetup& setup);

/// max_n |v_n| and max_n |a_n - b_n| over the common length (0 for empty series): the
/// largest drift of a series and the largest gap between two runs' series.
double largest_magnitude(const std::vector<double>& v);
double largest_difference(const std::vector<double>& a, const std::vector<double>& b);

/// max |F_t|/F_n over the compressive contacts (0 when none).
double max_tangential_ratio(const std::vector<NineDiscContactForce>& contacts);

/// The oracles: the exact chain (square layout; every cycle) or the static equilibrium of the
/// contact spring network of the layout after the walls' travel (any layout; final state).
NineDiscMeasurement run_nine_disc_oracle(const NineDiscSetup& setup);

/// The kernel's final contacts matched to the oracle's (same disc, partner): the largest
/// difference of the normal and of the tangential force, relative to the largest normal
/// force of the oracle; throws std::runtime_error naming a contact the other lacks.
struct ContactForceComparison {
    double normal = 0, tangential = 0;
    int matched = 0;
};
ContactForceComparison compare_contact_forces(const std::vector<NineDiscContactForce>& kernel,
                                              const std::vector<NineDiscContactForce>& oracle);

} // namespace demefg::cases
