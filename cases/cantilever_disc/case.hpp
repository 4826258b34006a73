// Case `cantilever-disc`: a disc released on the free end of an EFG cantilever (thesis
// §6.4.1, Fig. 6-7 to 6-11). See cases/cantilever_disc/case.cpp for the case card.
#pragma once

#include "cases/cantilever_efg/cantilever.hpp"
#include "cases/framework/case_registry.hpp"
#include "cases/framework/parameters.hpp"
#include "oracles/beam/cantilever_frequencies.hpp"

#include <optional>
#include <string>
#include <vector>

namespace demefg::cases {

Parameters cantilever_disc_parameters();

struct CantileverDiscSetup {
    CantileverEfgParameters beam;  ///< geometry, material, nodes, root enforcement (load 0)
    double disc_radius = 0.05;     ///< r [m]
    double disc_density = 1000.0;  ///< [kg/m^3]
    double disc_thickness = 1.0;   ///< [m]: the disc's mass is rho pi r^2 thickness
    double normal_stiffness = 1e6; ///< k_n of the contact [N/m]
    double shear_stiffness = 1e6;  ///< k_s [N/m] (acts only with friction > 0)
    double friction = 0.0;         ///< disc-beam Coulomb coefficient [-]
    double start_inset = 1e-6;     ///< the centroid's distance inside the beam end [m]
    double gravity = 9.81;         ///< [m/s^2], on the disc and (beam_gravity) the beam
    bool beam_gravity = true;      ///< the beam starts at rest in equilibrium under its weight
    double newmark_gamma = 0.5, newmark_beta = 0.25;
    double efg_time_step = 1e-4; ///< Dt_E [s]
    int substeps = 10;           ///< DEM substeps per EFG step (dt = Dt_E / substeps)
    double end_time = 0.15;      ///< [s]
    std::string contact_velocity = "consistent"; ///< consistent | thesis_linear | polyline
    /// Refuse a DEM substep above the contact's stable-step estimate (off only for the stress
    /// test that measures the actual limit).
    bool check_interface_stability = true;
    double disc_mass() const;   ///< [kg]
    double disc_weight() const; ///< [N]
};

CantileverDiscSetup cantilever_disc_setup(const Parameters& params);

/// What a coupled run measured (times in s, forces in N, lengths in m; deflections downward
/// positive, relative to the start).
struct CantileverDiscMeasurement {
    double peak_contact_force = 0, time_of_peak = 0;
    std::optional<double> time_force_equals_weight, centroid_past_end_time, separation_time,
        fall_off_time;
    double tip_deflection_max = 0;     ///< at (L, 0), the neutral axis
    double time_of_max_deflection = 0; ///< [s]
    double interface_stable_step = 0;  ///< the contact's stable step estimate [s]
    double energy_drift = 0;           ///< coupled energy change over the run / disc weight x r [-]
    double interface_energy_error = 0; ///< wall work on the disc + disc work on the beam [J]
    double algorithmic_loss = 0;       ///< Newmark's numerical dissipation [J]
    long efg_steps = 0, dem_steps = 0;
    double wall_seconds = 0;
    Table history; ///< time, tip and corner deflection, disc drop, contact force
    /// At the first step whose contact force reaches the disc's weight (the disc's
    /// acceleration crosses zero, thesis Fig. 6-9's t = T/4): its time, the load on the beam
    /// (-F_y of the reaction) [N], sigma_xx through the depth at x = 0.3 and 0.5 m and the
    /// deflection line u_y(x, 0), both relative to the start, beside Euler-Bernoulli's static
    /// values under that load (eq. 6.63-6.64).
    double snapshot_time = 0, snapshot_load = 0;
    Table stress, deflection_line;
};

CantileverDiscMeasurement run_cantilever_disc(const CantileverDiscSetup& s);

/// The tip-mass cantilever under the suddenly applied weight (the disc as a point mass rigidly
/// attached to the tip): deflection and contact force m (g - w'') by modal superposition, as a
/// Timoshenko beam (oracles/beam/timoshenko_tip_mass.hpp) or an Euler-Bernoulli one
/// (oracles/beam/cantilever_tip_mass.hpp).
struct CantileverDiscOracle {
    double peak_contact_force = 0, time_of_peak = 0, time_force_equals_weight = 0;
    double tip_deflection_max = 0, time_of_max_deflection = 0;
    double first_period = 0; ///< 2 pi / omega_1 [s]
    int modes = 0;           ///< modes summed (Timoshenko: those below the cut-off)
    Table history;
};

enum class BeamTheory { timoshenko, euler_bernoulli };
/// The beam theories' section of the EFG beam (plane stress, thickness t): A = D t,
/// I = t D^3 / 12, G = E / (2 (1 + nu)), Cowper's kappa.
oracle::BeamSection cantilever_disc_section(const CantileverEfgParameters& beam);
CantileverDiscOracle cantilever_disc_oracle(const CantileverDiscSetup& s, int modes = 12,
                                            BeamTheory theory = BeamTheory::timoshenko);

} // namespace demefg::cases
