// Case `packing`: the direct-shear sand of thesis chapter 3 (Table 3-1) poured into its box and
// settled, or stacked as settled columns; 3D spheres or 2D discs, any count. See
// cases/packing/case.cpp for the case card.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/parameters.hpp"

#include "dem/scene.hpp"

#include <string>

namespace demefg::cases {

Parameters packing_parameters();

/// How the grains start: released from a loose lattice (they fall, collide and settle), or
/// stacked in vertical columns already in static equilibrium (a settled scene at t = 0).
enum class PackingStart { lattice, columns };

/// Validated set-up (SI units).
struct PackingSetup {
    int dimension = 3;
    PackingStart start = PackingStart::lattice;
    int particles = 0;
    double box_width = 0;                  ///< L [m] (3D: square base L x L)
    double radius_min = 0, radius_max = 0; ///< [m]
    double density = 0;                    ///< [kg/m^3]
    double thickness = 1.0;                ///< 2D: disc thickness [m] (masses per it)
    double gravity = 0;                    ///< g [m/s^2]
    /// Per-body stiffnesses (PFC's, thesis eq. 3.1-3.2): a contact takes the series value.
    double grain_normal_stiffness = 0, grain_shear_stiffness = 0; ///< [N/m]
    double wall_normal_stiffness = 0, wall_shear_stiffness = 0;   ///< [N/m]
    double friction = 0, wall_friction = 0;                       ///< mu (a pair: the smaller)
    std::string tangential = "linear_history";                    ///< linear_history | none
    std::string damping = "viscous";                              ///< viscous | mass_velocity
    double damping_ratio = 0; ///< zeta of the normal dashpot (viscous: every contact)
    /// mass_velocity: gamma_n [1/s] of grain-grain and grain-wall contacts, zeta at the pair
    /// of mean grains (2 zeta sqrt(k / m_c), m_c the mean grain's half or whole mass).
    double grain_gamma = 0, wall_gamma = 0;
    double dt = 0;        ///< [s]
    double stable_dt = 0; ///< a-priori critical step of the lightest pair and wall contact [s]
    double duration = 0;  ///< simulated time [s]
    long steps = 0;
    double skin_fraction = 0.2; ///< Verlet skin of the pair list, of the smallest radius
    unsigned long long seed = 0;
    /// Contact stiffnesses [N/m]: grain-grain and grain-wall (series of the two bodies).
    double pair_normal_stiffness() const;
    double wall_contact_normal_stiffness() const;
    double pair_shear_stiffness() const;
    double wall_contact_shear_stiffness() const;
    double grain_mass(double radius) const; ///< [kg] (2D: of the thickness)
    double mean_grain_mass() const;         ///< at the mean radius [kg]
};

/// Build and validate; throws UsageError naming the offending parameter.
PackingSetup packing_setup(const Parameters& params);

/// The scene: grains, the box (floor and side walls, open top), materials 0 (grains) and 1
/// (walls) carrying the set-up's per-body constants.
template <int D> dem::Scene<D> packing_scene(const PackingSetup& s);

/// What a run measured at its end.
struct PackingMeasurement {
    long steps = 0;
    double time = 0;                 ///< [s]
    double weight = 0;               ///< sum m g [N] (2D: of the thickness)
    double bed_height = 0;           ///< highest grain top [m]
    double solid_fraction = 0;       ///< in the sampling box (case card) [-]
    double coordination = 0;         ///< 2 grain-grain contacts / grains [-]
    long grain_contacts = 0;         ///< touching grain-grain contacts
    long wall_contacts = 0;          ///< touching grain-wall contacts
    long listed_pairs = 0;           ///< grain-grain pairs in the Verlet list
    double sliding_fraction = 0;     ///< contacts at the Coulomb limit / contacts
    double floor_force = 0;          ///< vertical force of the floor on the grains [N]
    double side_wall_force = 0;      ///< vertical (friction) force of the side walls [N]
    double kinetic_energy = 0;       ///< translational + rotational [J]
    double largest_speed = 0;        ///< [m/s]
    double largest_overlap = 0;      ///< of the smaller radius [-]
    double loop_seconds = 0;         ///< the step loop alone (no scene building, no measuring)
    double particle_bytes = 0;       ///< the particle arrays' storage [B]
    double solver_bytes = 0;         ///< the solver's lists (contacts, pairs, grid) [B]
    double contact_record_bytes = 0; ///< one contact of this model [B]
    double wall_seconds = 0;
};

/// `demefg export lammps packing`: in.packing and data.packing (lammps_export.cpp).
std::vector<ExportFile> packing_lammps_export(const Parameters& params);

PackingMeasurement run_packing_dem(const PackingSetup& s, long vtk_every,
                                   const std::string& vtk_dir);

} // namespace demefg::cases
