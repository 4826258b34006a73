// Case `asperity-clumps`: a clump travelling on a row of fixed base clumps, asperities with
// sub-asperities (thesis §5.4.8, Fig. 5-20 to 5-23). See cases/asperity_clumps/case.cpp for
// the case card.
#pragma once

#include "cases/asperity/case.hpp"
#include "cases/framework/case_registry.hpp"
#include "cases/framework/parameters.hpp"
#include "dem/clump_mass.hpp"
#include "oracles/asperity/model.hpp"

#include <string>
#include <vector>

namespace demefg::cases {

/// The clump types of thesis Fig. 5-20: A one disc; B and C a core disc with sub-asperity
/// discs centred on its perimeter (each sharing an arc of it), C denser than B.
enum class ClumpType { A, B, C };

/// The sub-asperities of B and C: how many discs, and their radius as a fraction of the core's.
struct ClumpShapes {
    int count_b = 8, count_c = 16;
    double ratio_b = 0.2, ratio_c = 0.2;
};

/// Member discs of a clump of `type` with core radius `core` [m] centred at `at` [m]: the core,
/// then the sub-discs (radius ratio x core) centred on the core's perimeter at angles
/// pi/2 + 2 pi k / n, k = 0..n-1 (the first on top).
std::vector<dem::ClumpMember> clump_members(ClumpType type, double core, const ClumpShapes& shapes,
                                            const Vec<2>& at);

/// "A", "B" or "C".
const char* clump_name(ClumpType type);

/// Radius of the union's boundary along the ray from the core's centre at angle phi [rad]
/// (the union is star-shaped about it: every sub-disc's tangent rays from the centre touch it
/// inside the core). For the report's drawing of Fig. 5-20.
double clump_boundary_radius(ClumpType type, double core, const ClumpShapes& shapes, double phi);

/// The parameters with their thesis defaults (§5.3, §5.4.8).
Parameters asperity_clumps_parameters();

/// Validated set-up (SI units; 2D bodies carry mass per unit thickness).
struct ClumpTravelSetup {
    double radius = 0, base_radius = 0, gap_ratio = 0, density = 0, gravity = 0;
    int base_count = 0;
    double initial_velocity = 0, shear_modulus = 0, poisson_ratio = 0, damping_ratio = 0;
    ClumpType moving = ClumpType::A, base = ClumpType::A;
    bool rotation_fixed = true;
    bool trough_start = false; ///< start at rest height in valley 1, else on top of base 1
    ClumpShapes shapes;
    double spacing = 0;          ///< base centre spacing (2 + gap_ratio) r_b [m]
    double start_x = 0;          ///< the moving core's centre at the start [m]
    double start_y = 0;          ///< touching the base (no overlap) [m]
    double mass = 0;             ///< the moving clump, density x union area [kg/m]
    double max_impact_speed = 0; ///< bound on any normal impact speed [m/s]
    double stable_dt = 0;        ///< the central-difference limit at that impact's peak [s]
    double dt = 0;               ///< DEM step [s]
    double max_travel_time = 0;  ///< the horizon [s]
    double restitution = 0;      ///< the oracle's e (A1A2), Antypov-Elliott(sqrt(6) beta_n)
};

ClumpTravelSetup asperity_clumps_setup(const Parameters& params);

/// One sample at level n of the moving clump's centre of mass.
struct ClumpSample {
    double time = 0, x = 0, y = 0, vx = 0, vy = 0, omega = 0;
    double kinetic = 0, rotational = 0, potential = 0, strain = 0, dissipated = 0;
};

struct ClumpTravel {
    TravelOutcome outcome = TravelOutcome::rests;
    int rest_valley = 0; ///< k: at rest between base bodies k and k+1; 0 if not at rest
    double rest_x = 0, travel_distance = 0, time_to_rest = 0;
    long collision_count = 0;        ///< contact episodes with base bodies
    double energy_dissipated = 0;    ///< E_m(0) - E_m(end) [J/m]
    double energy_balance_error = 0; ///< max |E_t(t) - E_t(0)| / E_k(0)
    double max_abs_omega = 0;        ///< [rad/s]
    long steps = 0;
    double wall_seconds = 0;
    std::vector<ClumpSample> samples;
};

/// The kernel run: the moving body a clump (held fixed in rotation or free), the base bodies
/// fixed discs (their members as fixed particles), Hertz + viscous dashpot, frictionless.
/// Samples every sample_interval [s] (a whole number of steps); end_time > 0 stops there.
ClumpTravel run_clump_travel(const ClumpTravelSetup& setup, double sample_interval = 0.01,
                             double end_time = 0.0);

/// The hard-disc oracle's input (A1A2 only: a disc on discs), from the same start.
oracle::AsperityInput clump_oracle_input(const ClumpTravelSetup& setup);

} // namespace demefg::cases
