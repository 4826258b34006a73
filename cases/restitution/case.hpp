// Case `restitution`: one sphere (or disc) dropped on a rigid base, one contact, how much
// does it give back? See cases/restitution/case.cpp for the case card.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/parameters.hpp"
#include "oracles/contact/contact_ode.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace demefg::cases {

/// The parameters of the case with their thesis defaults (§4.2.2).
Parameters restitution_parameters();

enum class SpringModel { linear, hertz };
enum class DashpotModel { viscous, stiffness_proportional };

/// Validated physical set-up derived from the parameters (SI units).
struct RestitutionSetup {
    int dimension = 3;
    double radius = 0, density = 0, thickness = 1.0;
    double mass = 0;         ///< [kg] (2D: per thickness)
    double impact_speed = 0; ///< V [m/s]
    double fall_height = 0;  ///< H - r [m] (V^2 / 2g when impact_velocity is given)
    double gravity = 0;      ///< g [m/s^2]
    SpringModel spring = SpringModel::linear;
    double stiffness = 0;                        ///< k [N/m] (linear) or k_H [N/m^1.5] (Hertz)
    double shear_modulus = 0, poisson_ratio = 0; ///< G [Pa], nu (Hertz: k_H is built from them)
    DashpotModel dashpot = DashpotModel::viscous;
    double damping_ratio = 0;     ///< zeta (viscous)
    double stiffness_damping = 0; ///< beta [s] (stiffness-proportional)
    bool secant_dashpot = false;  ///< Hertz dashpot sees the secant stiffness
    bool no_tension = false;
    double contact_duration_estimate = 0; ///< [s]
    double dt = 0;                        ///< dt_fraction * contact_duration_estimate [s]
    long step_limit = 0;  ///< steps after which the bead is taken to rest (100 durations)
    double stable_dt = 0; ///< a-priori stable limit at the peak stiffness [s]
};

/// Build and validate; throws UsageError with one line naming the offending parameter.
RestitutionSetup restitution_setup(const Parameters& params);

/// What one contact gave back (kernel or oracle).
struct RestitutionMeasurement {
    double restitution_coefficient = 0;
    double rebound_height_ratio = 0;
    double contact_duration = 0;
    double max_overlap = 0;
    double max_normal_force = 0;
    std::optional<double> energy_balance_error; ///< kernel only
    long steps = 0;
    double wall_seconds = 0;
};

/// The bead does not leave the base: its energy relative to the touch point is used up while
/// in contact (gravity holds it), so no restitution coefficient exists.
class BeadAtRest : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct DemControls {
    bool stability_guard = true;
    bool record_history = false; ///< keep the contact history series
    /// Where inside a step the touch falls, in [0, 1): 0.5 is half-way between two levels.
    double touch_phase = 0.5;
    long vtk_every = 0;
    std::string vtk_dir;
};

/// Where the kernel's run starts: the bead's lowest point `gap` [m] above the base, moving
/// down at `speed` [m/s], so that it touches at t = (3 + touch_phase) dt at the impact speed V.
/// Throws UsageError when V is too small for dt (V < 3.5 g dt at the default phase).
struct DropStart {
    double gap = 0, speed = 0;
};
DropStart drop_start(const RestitutionSetup& setup, double touch_phase = 0.5);

/// `demefg export lammps restitution`: the deck in.restitution (cases/restitution/
/// lammps_export.cpp). Refuses (UsageError) a law LAMMPS cannot express.
std::vector<ExportFile> restitution_lammps_export(const Parameters& params);

/// The kernel run; `history` receives (t, overlap, force, velocity) rows when requested.
/// Throws dem::InstabilityError on a blow-up, BeadAtRest if the bead cannot leave the base.
RestitutionMeasurement run_restitution_dem(const RestitutionSetup& setup,
                                           const DemControls& controls = {},
                                           Table* history = nullptr);

/// The one-contact ODE input of a set-up: the same law, mass, speed and gravity.
oracle::ContactOdeInput
restitution_ode_input(const RestitutionSetup& setup, double relative_tolerance = 1e-12,
                      oracle::OdeEndVariable variable = oracle::OdeEndVariable::smooth);

/// The oracle: the one-contact ODE (CVODE) with the same law, mass, speed and gravity.
RestitutionMeasurement run_restitution_oracle(const RestitutionSetup& setup,
                                              double relative_tolerance = 1e-12);

/// The closed form for the set-up when one exists (g = 0 linear viscous: Kawaguchi or
/// Schwager-Poeschel; Hertz viscous: Antypov-Elliott, and its no_tension form by the same
/// substitution), else nullopt.
std::optional<double> restitution_closed_form(const RestitutionSetup& setup);

} // namespace demefg::cases
