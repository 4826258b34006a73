// Case `asperity`: a disc travelling on a row of fixed base discs (thesis §5.2-5.4.3,
// Fig. 5-7 to 5-10). See cases/asperity/case.cpp for the case card.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/parameters.hpp"
#include "oracles/asperity/model.hpp"

#include <string>
#include <vector>

namespace demefg::cases {

/// The parameters with their thesis defaults (§5.3).
Parameters asperity_parameters();

/// How a travel ends.
enum class TravelOutcome {
    rests,   ///< at rest in a valley, against two adjacent base discs
    trapped, ///< sliding on the substrate in a pocket it cannot climb out of (never rests)
    moving,  ///< still moving at the end time (the max_travel_time horizon or a study window)
    leaves,  ///< passes the top of the last (or first) base disc: no rest on this surface
};

/// The outcome as the case prints it.
const char* outcome_text(TravelOutcome outcome);

/// Validated physical set-up (SI units; 2D discs carry mass per unit thickness).
struct AsperitySetup {
    /// even: base_count discs of base_radius with edge gaps gap_ratio * base_radius;
    /// mixed: radii and gap ratios drawn from truncated normal distributions about those
    /// means (cases/asperity/mixed_surface.hpp, seeded).
    std::string surface_kind = "even";
    double radius = 0, base_radius = 0, gap_ratio = 0, density = 0, gravity = 0;
    double base_radius_sd = 0, gap_ratio_sd = 0; ///< mixed: standard deviations [m], [-]
    unsigned long seed = 0;                      ///< mixed: the generator's seed
    int base_count = 0;
    /// The base discs (centres on y = 0, in increasing x), the kernel's and the oracle's.
    oracle::AsperitySurface surface;
    double initial_velocity = 0;
    double shear_modulus = 0, poisson_ratio = 0, damping_ratio = 0;
    double mass = 0;            ///< rho pi r^2 [kg/m]
    double hertz_stiffness = 0; ///< k_H of a moving-disc/base-disc contact [N/m^1.5]
    double spacing = 0; ///< base centre spacing (2 + gap_ratio) r_b [m] (mixed: of the means)
    double max_impact_speed = 0; ///< bound on any normal impact speed [m/s]
    /// Peak overlap of an elastic Hertz impact at that speed, (5 m V^2 / (4 k_H))^(2/5) [m]:
    /// the deepest the DEM disc goes into a base disc.
    double peak_overlap = 0;
    double stable_dt = 0;       ///< central-difference limit at that impact's peak [s]
    double dt = 0;              ///< DEM step [s]
    double max_travel_time = 0; ///< the horizon [s]: a disc moving then ends the run
    /// Horizontal free play on the substrate between two base discs [m], spacing - 2
    /// sqrt((r + r_b)^2 - r^2): positive, every valley is a pocket (the disc reaches the
    /// substrate and cannot touch both base discs there, so it never rests in a valley).
    /// Mixed surfaces: the largest over the valleys (positive: some valley is a pocket).
    double pocket_free_play = 0;
    double restitution = 0;       ///< the oracle's e
    std::string restitution_from; ///< "given", "kawaguchi" or "hertz"
};

AsperitySetup asperity_setup(const Parameters& params);

/// The hard-disc oracle's input for a set-up (start on top of the first base disc).
oracle::AsperityInput asperity_oracle_input(const AsperitySetup& setup);

/// The moving disc's first contact with a base disc (thesis §5.4.5: "the contacting angle
/// when the moving disc hits a new base disc").
struct FirstContact {
    int base = 0;     ///< base disc index (0-based)
    double time = 0;  ///< [s]
    double x = 0;     ///< moving disc centre [m]
    double angle = 0; ///< contact angle gamma from the +x axis [rad] (oracle/asperity/profile.hpp)
    /// Energy dissipated from the start until just before this contact [J/m]: the kernel's
    /// dashpot ledger, the oracle's collision losses (its chatter ends, below 1e-5 m/s, not
    /// counted: < 1e-10 of the start energy each).
    double dissipated_before = 0;
};

/// What one travel gave (kernel or oracle), in the case's output names.
struct AsperityMeasurement {
    TravelOutcome outcome = TravelOutcome::rests;
    /// k: at rest (or trapped) between base discs k and k+1, counting from 1; 0 if moving
    int rest_valley = 0;
    /// rest: the position and the time of rest; trapped: the position and the time when
    /// the pocket closed; moving: the position at the end time (time_to_rest = that time)
    double rest_x = 0, rest_y = 0, travel_distance = 0, time_to_rest = 0;
    long collision_count = 0;
    double energy_dissipated = 0;    ///< E_m(0) - E_m(rest) [J/m]
    double energy_balance_error = 0; ///< kernel: max |E_t(t) - E_t(0)| / E_k(0)
    long steps = 0;
    double wall_seconds = 0;
    /// Samples (t, x, y, vx, vy, kinetic, potential, strain, dissipated) every
    /// sample_interval: the series of the case and the trajectories of the studies.
    std::vector<oracle::AsperitySample> samples;
    std::vector<double> strain; ///< strain energy at each sample (kernel) [J/m]
    /// Per base disc (0-based): dashpot (kernel) or collision (oracle) energy lost in the
    /// first contact with it and in all contacts with it [J/m], and its contact count.
    std::vector<double> primary_loss, total_loss;
    std::vector<long> contacts_per_disc;
    /// The first contact with each base disc after the start disc, in the order reached:
    /// the collision angles of thesis §5.4.5-5.4.7 as they happen ("actual" angles).
    std::vector<FirstContact> first_contacts;
};

struct AsperityDemControls {
    double sample_interval = 0.01; ///< [s], rounded to a whole number of steps
    double end_time = 0.0;         ///< [s] > 0: stop there (no rest, rest_valley = 0)
    long vtk_every = 0;
    std::string vtk_dir;
};

/// The kernel run: one free disc, base discs fixed, Hertz + viscous dashpot, frictionless.
/// Throws UsageError if the disc leaves the surface (base_count too small).
AsperityMeasurement run_asperity_dem(const AsperitySetup& setup,
                                     const AsperityDemControls& controls = {});

/// The event-driven oracle with the same set-up (samples every sample_interval s).
AsperityMeasurement run_asperity_oracle(const AsperitySetup& setup, double sample_interval = 0.01,
                                        double chatter_speed = 1e-5,
                                        double relative_tolerance = 1e-10);

/// A DEM travel's own accuracy and cost in its result: energy_balance_error (with a warning
/// above 0.01 of the initial kinetic energy: lower dt; asperity.energy measures 1e-4 at the
/// default dt), time_step, stable_time_step and steps.
void add_dem_travel_outputs(CaseResult& r, double energy_balance_error, double dt, double stable_dt,
                            long steps);

/// Convert an oracle result (event-driven or stepped) into the case's measurement.
AsperityMeasurement measurement_from_oracle(const AsperitySetup& setup,
                                            const oracle::AsperityResult& result);

} // namespace demefg::cases
