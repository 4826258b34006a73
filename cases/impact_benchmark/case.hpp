// Case `impact-benchmark`: Chung & Ooi's (2011) benchmark tests 1-8 for DEM codes, single
// impacts of elastic spheres with Hertz-Mindlin contacts, on a rigid plane or on a second
// sphere. See cases/impact_benchmark/case.cpp for the case card.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/parameters.hpp"

#include <optional>
#include <string>

namespace demefg::cases {

Parameters impact_benchmark_parameters();

/// One elastic body of a test (the paper's inputs: Kratos's transcription, see case.cpp).
struct ImpactBody {
    double radius = 0;        ///< R [m]
    double density = 0;       ///< rho [kg/m^3]
    double young_modulus = 0; ///< E [Pa]
    double poisson_ratio = 0; ///< nu [-]
    double mass = 0;          ///< (4/3) pi R^3 rho [kg]
    /// Centre velocity along the contact normal n (from the partner into body 1) and along
    /// the tangent t = +x [m/s]; spin about n x t = +y [rad/s] (the oblique oracle's sense).
    double normal_velocity = 0, tangential_velocity = 0, spin = 0;
};

/// Validated set-up (SI units). Frame: n = +z from the partner (wall or body 2) into body 1,
/// t = +x; the slip of the contact points is u = v1_t - v2_t - R1 omega1 - R2 omega2.
struct ImpactBenchmarkSetup {
    int test = 1;
    bool on_wall = true; ///< tests 2-6; tests 1, 7, 8: two spheres
    ImpactBody first, second;
    double friction = 0;       ///< mu [-]
    double restitution = 1;    ///< e [-]: the normal dashpot's target (1: none)
    double incident_angle = 0; ///< the test's swept angle [rad] (tests 4-8)
    // The paper's contact (classical Hertz-Mindlin, derived in case.cpp):
    double effective_modulus = 0;       ///< E*: 1/E* = sum (1 - nu_i^2)/E_i [Pa]
    double effective_shear_modulus = 0; ///< G*: 1/G* = sum (2 - nu_i)/G_i [Pa]
    double effective_radius = 0;        ///< R*: 1/R* = sum 1/R_i [m]
    double effective_mass = 0;          ///< m*: 1/m* = sum 1/m_i [kg]
    /// kappa* of the reduced one-body problem: 1/(kappa* m*) = sum 1/(kappa_i m_i) [-]
    double effective_inertia_factor = 0;
    double hertz_stiffness = 0;   ///< k_H = (4/3) E* sqrt(R*) [N/m^1.5]
    double mindlin_stiffness = 0; ///< k_M = 8 G* sqrt(R*) [N/m^1.5]
    // The kernel's material (PFC's form), chosen so that its contact is the paper's:
    double kernel_shear_modulus = 0;     ///< G_k on both bodies [Pa]
    double kernel_poisson_ratio = 0;     ///< nu_k [-]
    double damping_ratio = 0;            ///< zeta of the viscous dashpot (tangent stiffness) [-]
    double approach_speed = 0;           ///< V = the normal approach speed of the surfaces [m/s]
    double incident_slip = 0;            ///< u0 [m/s]
    double contact_duration_elastic = 0; ///< T_c = 2.9433 delta_max/V, Hertz impact theory [s]
    double dt = 0;                       ///< T_c / steps_per_contact [s]
};

/// Build and validate; throws UsageError naming the offending parameter.
ImpactBenchmarkSetup impact_benchmark_setup(const Parameters& params);

/// What one run measured, kernel or oracle, body 1 after separation (body 2 for the pair
/// tests where stated). Angles in radians; nullopt where the test does not define it.
struct ImpactBenchmarkMeasurement {
    double restitution = 0;                              ///< e = (normal separation speed) / V
    double contact_duration = 0;                         ///< [s]
    std::optional<double> max_overlap, max_normal_force; ///< tests 1-3 [m], [N]
    std::optional<double> tangential_velocity;           ///< v1_t' [m/s]
    std::optional<double> spin;                          ///< omega1' [rad/s]
    std::optional<double> second_tangential_velocity, second_spin; ///< tests 7, 8
    std::optional<double> rebound_slip;                            ///< u' [m/s]
    std::optional<double> tangential_restitution;                  ///< e_t = v1_t'/v1_t (test 4)
    std::optional<double> contact_tangential_restitution;          ///< beta = -u'/u0 (tests 6, 8)
    std::optional<double> local_rebound_angle;                     ///< atan(u'/(e V)) [rad]
    /// The oracle's regime: the contact slid from touch to separation without a switch (absent
    /// for the kernel and the normal tests).
    std::optional<bool> gross_sliding;
    long steps = 0;
    double wall_seconds = 0;
};

/// The kernel run (core/dem, hertz + mindlin/force, viscous dashpot when e < 1).
ImpactBenchmarkMeasurement run_impact_benchmark_dem(const ImpactBenchmarkSetup& setup);

/// The oracle: the (oblique) contact ODE of the paper's contact on the reduced one-body
/// problem (m*, R*, kappa*), CVODE at rtol 1e-11, mapped back to the bodies by the impulses.
ImpactBenchmarkMeasurement run_impact_benchmark_oracle(const ImpactBenchmarkSetup& setup);

/// The rigid-body impulse map of the same impact (oracles/granular/rigid_impact.hpp):
/// tangential outputs only (tests 4-8); restitution is the input e.
ImpactBenchmarkMeasurement run_impact_benchmark_rigid(const ImpactBenchmarkSetup& setup);

/// The paper's abscissae: test 4 the incident angle [deg]; test 5 Psi_1 = u0/(mu V); tests 6, 8
/// (7/2) mu (1 + e) V / u0; test 7 omega1 [rad/s]; tests 1-3 none.
double impact_benchmark_abscissa(const ImpactBenchmarkSetup& setup);

} // namespace demefg::cases
