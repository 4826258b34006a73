// Case `incline`: a sphere (or disc) on a rigid plane with Coulomb friction, released from rest
// on an incline (rolls or slides), or rolling to rest on a horizontal plane under rolling
// resistance. See cases/incline/case.cpp for the case card.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/parameters.hpp"

#include <optional>
#include <string>

namespace demefg::cases {

Parameters incline_parameters();

enum class InclineMotionKind { release, roll_to_rest };

/// Validated physical set-up (SI units; the angle in radians).
struct InclineSetup {
    int dimension = 3;
    InclineMotionKind motion = InclineMotionKind::release;
    double radius = 0, density = 0, thickness = 1.0;
    double mass = 0;                                  ///< [kg] (2D: per thickness)
    double inertia_factor = 0;                        ///< kappa = I/(m r^2): 2/5 sphere, 1/2 disc
    double incline_angle = 0;                         ///< theta [rad]
    double gravity = 0;                               ///< g [m/s^2]
    double friction = 0;                              ///< mu
    double rolling_friction = 0, rolling_damping = 0; ///< mu_r, eta_r (roll_to_rest)
    double initial_speed = 0;                         ///< v0 [m/s] (roll_to_rest)
    std::string normal = "hooke";                     ///< hooke | hertz
    double normal_stiffness = 0;                 ///< k_n [N/m] (hooke) or k_H [N/m^1.5] (hertz)
    double shear_modulus = 0, poisson_ratio = 0; ///< hertz
    double shear_stiffness = 0;                  ///< k_t [N/m] (linear_history)
    double damping_ratio = 0;                    ///< zeta of the normal dashpot
    double static_overlap = 0;                   ///< delta_s: the normal contact's equilibrium [m]
    double static_normal_stiffness = 0;          ///< tangent stiffness at delta_s [N/m]
    double duration = 0;                         ///< release: run time; roll_to_rest: the cap [s]
    double dt = 0;                               ///< [s]
    double stable_dt = 0; ///< the a-priori limit of the normal and shear springs [s]
    long step_limit = 0;
};

/// Build and validate; throws UsageError naming the offending parameter.
InclineSetup incline_setup(const Parameters& params);

/// What one run measured (kernel or oracle), at its end: distance down the slope (or along the
/// plane), velocity and spin (counted so that v = r omega when rolling), slip u = v - r omega,
/// the mean accelerations since the start, and for roll_to_rest the stop.
struct InclineMeasurement {
    std::string outcome; ///< "rolls", "slides", "rolls to rest", "still rolling"
    double time = 0;     ///< at which distance is given [s]
    double distance = 0, velocity = 0, spin = 0, slip = 0;
    double acceleration = 0, angular_acceleration = 0; ///< v/t and omega/t (release)
    double friction_ratio = 0;                         ///< |F_t|/F_n at the end
    std::optional<double> stop_time, stop_distance;    ///< roll_to_rest
    std::optional<double> energy_balance_error;        ///< kernel, of the initial energy scale
    long steps = 0;
    double wall_seconds = 0;
};

/// The error model of the kernel against the rigid-body oracle (case.cpp): bounds of the
/// differences in distance, velocity, spin (release) or in stop time and distance
/// (roll_to_rest), from the parameters alone.
struct InclineErrorBounds {
    double distance = 0, velocity = 0, spin = 0, stop_time = 0;
};
InclineErrorBounds incline_error_bounds(const InclineSetup& setup);

/// The kernel run; `history` receives (t, x, v, omega, slip, F_t/F_n) rows every `every` steps
/// when given. Throws dem::InstabilityError on a blow-up.
InclineMeasurement run_incline_dem(const InclineSetup& setup, Table* history = nullptr,
                                   long vtk_every = 0, const std::string& vtk_dir = "");

/// The rigid-body oracles: oracles/granular/incline_release.hpp (release) and
/// rolling_resistance.hpp (roll_to_rest), at the kernel run's comparison times.
InclineMeasurement run_incline_oracle(const InclineSetup& setup);

} // namespace demefg::cases
