// Self-tests of the oblique contact ODE oracle (oracles/contact/oblique_contact_ode.hpp): its
// limits -- gross sliding (the rigid impulse map), stick throughout (a closed-form tangential
// oscillation), the normal motion untouched by friction (the contact_ode oracle) -- and its
// energy balance, before any frictional DEM kernel is compared with it.
//
// Error model: |error| <= rel |expected| + abs_floor. The ODE runs at rtol = 1e-12 with
// atol = 1e-2 rtol x (peak overlap, largest speed, its force, energy, impulse). As for the
// contact_ode oracle (oracle_selftest.cpp), a smooth right-hand side (linear laws) gives a global
// error of a few hundred rtol, held to rel 1e-9; the Hertz law integrated in t to delta = 0,
// where delta^{3/2}, delta^{1/4} and mindlin's delta^{1/2} are not smooth, gives ~ 1e3 rtol,
// held to rel 1e-8. A restart at each stick/slip switch does not add to this: the root is located
// to round-off and the new run starts from the interpolated state, whose error is that of the
// integration. Floors are 1e-12 of the quantity's own scale (~ 100 atol).
#define BOOST_TEST_MODULE oblique_contact_ode_selftest
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "oracles/contact/contact_ode.hpp"
#include "oracles/contact/oblique_contact_ode.hpp"
#include "oracles/granular/inertia_factor.hpp"
#include "oracles/granular/rigid_impact.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>

namespace {

using namespace demefg::oracle;
using demefg::verification::Comparison;
using demefg::verification::rejects;

constexpr double pi = std::numbers::pi;

// A glass sphere of the thesis drop test (§4.2.2) on a rigid wall.
constexpr double sphere_radius = 5e-3;    // R [m]
constexpr double sphere_density = 2600.0; // [kg/m^3]
constexpr double impact_speed = 2.5;      // V [m/s]
constexpr double normal_stiffness = 1e5;  // k_n [N/m]
constexpr double shear_modulus = 3e7;     // G [Pa]
constexpr double poisson_ratio = 0.3;     // nu [-]
const double sphere_mass = sphere_density * 4.0 / 3.0 * pi * std::pow(sphere_radius, 3); // [kg]

constexpr double ode_rtol = 1e-12;
constexpr double smooth_ode_rel = 1e-9;
constexpr double hertz_ode_rel = 1e-8;
constexpr double ode_abs_floor = 1e-12; // times the quantity's scale

/// Sphere on a rigid wall: E* = E/(1 - nu^2) = 2G(1 + nu)/(1 - nu^2), k_H = (4/3) E* sqrt(R)
/// (Johnson 1985 §4.2, R* = R).
double hertz_stiffness() {
    const double effective_modulus =
        2.0 * shear_modulus * (1.0 + poisson_ratio) / (1.0 - poisson_ratio * poisson_ratio);
    return 4.0 / 3.0 * effective_modulus * std::sqrt(sphere_radius);
}

/// Sphere on a rigid wall: 1/G* = (2 - nu)/G (Mindlin 1949, the wall's term vanishes).
double mindlin_coefficient() {
    return mindlin_stiffness_coefficient(shear_modulus / (2.0 - poisson_ratio), sphere_radius);
}

ObliqueContactInput hooke_contact(double zeta, double stiffness_ratio, ParticleShape shape) {
    ObliqueContactInput input;
    input.normal.spring = OdeSpring::linear;
    input.normal.stiffness = normal_stiffness;
    input.normal.dashpot = zeta == 0.0 ? OdeDashpot::none : OdeDashpot::viscous;
    input.normal.damping = zeta;
    input.normal.mass = sphere_mass;
    input.normal.impact_speed = impact_speed;
    input.normal.relative_tolerance = ode_rtol;
    input.tangential = TangentialSpring::linear_history;
    input.tangential_stiffness = stiffness_ratio * normal_stiffness;
    input.radius = sphere_radius;
    input.inertia_factor = inertia_factor(shape);
    return input;
}

ObliqueContactInput hertz_mindlin_contact(OdeDashpot dashpot, double damping, ParticleShape shape) {
    ObliqueContactInput input;
    input.normal.spring = OdeSpring::hertz;
    input.normal.stiffness = hertz_stiffness();
    input.normal.dashpot = dashpot;
    input.normal.damping = damping;
    input.normal.mass = sphere_mass;
    input.normal.impact_speed = impact_speed;
    input.normal.relative_tolerance = ode_rtol;
    input.normal.end_variable = OdeEndVariable::time;
    input.tangential = TangentialSpring::mindlin;
    input.tangential_stiffness = mindlin_coefficient();
    input.radius = sphere_radius;
    input.inertia_factor = inertia_factor(shape);
    return input;
}

/// `input` struck with friction mu, tangential centre velocity v_t [m/s], spin omega
/// [rad/s] and gravity g [m/s^2] into the wall.
ObliqueContactInput struck(ObliqueContactInput input, double mu, double v_t, double omega = 0.0,
                           double gravity = 0.0) {
    input.friction = mu;
    input.tangential_velocity = v_t;
    input.spin = omega;
    input.normal.gravity = gravity;
    return input;
}

/// The rigid impulse map for the same body, incidence and friction, with restitution e. An
/// undamped ODE returns e = 1 + O(1e-11) (integration error); the map takes e <= 1, and the
/// clip moves its result by that error only, far inside the tolerances.
WallImpact rigid_counterpart(const ObliqueContactInput& input, double ode_restitution) {
    const double restitution = std::min(ode_restitution, 1.0);
    ImpactParticle particle;
    particle.mass = input.normal.mass;
    particle.radius = input.radius;
    particle.inertia_factor = input.inertia_factor;
    particle.velocity = {input.tangential_velocity, 0.0, -input.normal.impact_speed};
    particle.spin = {0.0, input.spin, 0.0}; // omega about n x t = z x x = y
    return wall_impact(particle, Eigen::Vector3d::UnitZ(), {restitution, input.friction});
}

/// A named input with the relative tolerance its comparison takes.
struct Case {
    const char* name;
    ObliqueContactInput input;
    double rel;
};

} // namespace

BOOST_AUTO_TEST_CASE(gross_sliding_matches_the_rigid_impulse_map,
                     *boost::unit_test::description(
                         "a contact that slides from touch to separation (large slip, no "
                         "dashpot) gives Delta v_t = -mu (1+e) V and Delta omega = mu (1+e) V / "
                         "(kappa R): the rigid_impact sliding result at the ODE's own e_n")) {
    ObliqueContactInput hooke = hooke_contact(0.0, 2.0 / 7.0, ParticleShape::solid_sphere);
    hooke.friction = 0.3;
    hooke.tangential_velocity = 5.0 * impact_speed; // u0 = 5 V, u' ~ 2.9 V: slides throughout
    ObliqueContactInput hertz = hertz_mindlin_contact(OdeDashpot::none, 0.0, ParticleShape::disc);
    hertz.friction = 0.3;
    hertz.tangential_velocity = 2.0 * impact_speed;
    hertz.spin = -impact_speed / sphere_radius; // u0 = 3 V, backspin
    const Case cases[] = {{"hooke + linear_history, sphere", hooke, smooth_ode_rel},
                          {"hertz + mindlin, disc", hertz, hertz_ode_rel}};
    for (const Case& c : cases) {
        const ObliqueContactResult ode = solve_oblique_contact_ode(c.input);
        BOOST_TEST_MESSAGE(c.name << ": e_n = " << ode.restitution_coefficient
                                  << ", beta = " << ode.contact_tangential_restitution.value_or(0.0)
                                  << ", switches: " << ode.switches.size());
        BOOST_TEST((ode.initial_regime == ContactRegime::slip), c.name);
        BOOST_TEST(ode.switches.empty(), c.name);
        const WallImpact rigid = rigid_counterpart(c.input, ode.restitution_coefficient);
        BOOST_TEST((rigid.regime == ImpactRegime::sliding), c.name);
        const double speed_scale = std::abs(ode.incident_slip);
        Comparison velocity(std::string("v_t' ") + c.name, c.rel, ode_abs_floor * speed_scale);
        velocity.check(ode.tangential_velocity, rigid.velocity.x(), c.name);
        Comparison spin(std::string("omega' ") + c.name, c.rel,
                        ode_abs_floor * speed_scale / sphere_radius);
        spin.check(ode.spin, rigid.spin.y(), c.name);
        Comparison impulse(std::string("int F_t dt = -mu int N dt ") + c.name, c.rel,
                           ode_abs_floor * sphere_mass * speed_scale);
        impulse.check(ode.tangential_impulse, -c.input.friction * ode.normal_impulse, c.name);
    }
}

BOOST_AUTO_TEST_CASE(stick_throughout_is_a_harmonic_oscillation_of_the_slip,
                     *boost::unit_test::description(
                         "with linear springs, no damping and a large mu the slip oscillates, "
                         "u = u0 cos(omega_t t), omega_t = sqrt(k_t (1 + 1/kappa)/m), over the "
                         "contact time pi sqrt(m/k_n); k_t/k_n = kappa/(1+kappa) reverses it "
                         "exactly (u' = -u0)")) {
    struct Case {
        const char* name;
        double stiffness_ratio;
        ParticleShape shape;
        double friction;
    };
    // 2/7 for the sphere: omega_t = omega_n, the spring is unloaded at separation and
    // |S|/(mu N) is constant, so the contact sticks from touch to separation for any
    // mu > u0/(3.5 V). Otherwise S(T) != 0 while N -> 0, so the contact must slip in a last
    // interval tau = |S(T)|/(mu k_n V), which changes u by at most
    // 2 (1 + 1/kappa) S(T)^2 / (m mu k_n V), the bound added to the tolerance.
    const Case cases[] = {{"sphere, k_t/k_n = 2/7", 2.0 / 7.0, ParticleShape::solid_sphere, 1.0},
                          {"disc, k_t/k_n = 0.8", 0.8, ParticleShape::disc, 1e8},
                          {"sphere, k_t/k_n = 1.3", 1.3, ParticleShape::solid_sphere, 1e8}};
    for (const Case& c : cases) {
        ObliqueContactInput input = hooke_contact(0.0, c.stiffness_ratio, c.shape);
        input.friction = c.friction;
        input.tangential_velocity = impact_speed;
        input.spin = 0.5 * impact_speed / sphere_radius; // u0 = V/2
        const ObliqueContactResult ode = solve_oblique_contact_ode(input);
        const double kappa = input.inertia_factor;
        const double mobility = 1.0 + 1.0 / kappa;
        const double omega_t = std::sqrt(input.tangential_stiffness * mobility / sphere_mass);
        const double duration = pi * std::sqrt(sphere_mass / normal_stiffness);
        const double u0 = ode.incident_slip;
        const double expected_slip = u0 * std::cos(omega_t * duration);
        const double end_spring =
            sphere_mass * omega_t * u0 / mobility * std::sin(omega_t * duration);
        const double end_slip_bound = 2.0 * mobility * end_spring * end_spring /
                                      (sphere_mass * c.friction * normal_stiffness * impact_speed);
        BOOST_TEST_MESSAGE(c.name << ": switches " << ode.switches.size() << ", slip bound "
                                  << end_slip_bound << " m/s");
        BOOST_TEST((ode.initial_regime == ContactRegime::stick), c.name);
        BOOST_TEST(ode.switches.size() <= 1u, c.name); // at most the last slip
        Comparison slip(std::string("u' ") + c.name, smooth_ode_rel,
                        ode_abs_floor * impact_speed + end_slip_bound);
        slip.check(ode.rebound_slip, expected_slip, c.name);
        // v_t' = v_t - u0 (1 - cos) kappa/(1 + kappa): the oscillation shares the slip change
        // between translation and spin in the ratio of the mobilities
        const double expected_velocity =
            input.tangential_velocity - (u0 - expected_slip) * kappa / (1.0 + kappa);
        Comparison velocity(std::string("v_t' ") + c.name, smooth_ode_rel,
                            ode_abs_floor * impact_speed + end_slip_bound);
        velocity.check(ode.tangential_velocity, expected_velocity, c.name);
        Comparison time(std::string("duration ") + c.name, smooth_ode_rel, 0.0);
        time.check(ode.contact_duration, duration, c.name);
    }
}

BOOST_AUTO_TEST_CASE(friction_leaves_the_normal_motion_unchanged,
                     *boost::unit_test::description(
                         "e_n and the contact duration equal the contact_ode oracle's for the "
                         "same normal law, whatever the friction, slip and switches")) {
    const ObliqueContactInput hooke =
        struck(hooke_contact(0.2, 0.8, ParticleShape::solid_sphere), 0.3, impact_speed);
    const ObliqueContactInput tsuji =
        struck(hertz_mindlin_contact(OdeDashpot::viscous, 0.1, ParticleShape::solid_sphere), 0.3,
               impact_speed, 0.5 * impact_speed / sphere_radius);
    const ObliqueContactInput proportional =
        struck(hertz_mindlin_contact(OdeDashpot::stiffness_proportional, 1e-6, ParticleShape::disc),
               0.5, 0.3 * impact_speed, 0.0, 9.81);
    const Case cases[] = {
        {"hooke viscous zeta 0.2", hooke, smooth_ode_rel},
        {"hertz viscous zeta 0.1 + mindlin", tsuji, hertz_ode_rel},
        {"hertz stiffness-proportional + mindlin, gravity", proportional, hertz_ode_rel}};
    for (const Case& c : cases) {
        const ObliqueContactResult ode = solve_oblique_contact_ode(c.input);
        const ContactOdeResult normal = solve_contact_ode(c.input.normal);
        BOOST_TEST_MESSAGE(c.name << ": " << ode.switches.size() << " switches, beta = "
                                  << ode.contact_tangential_restitution.value_or(0.0));
        Comparison restitution(std::string("e_n ") + c.name, c.rel, ode_abs_floor);
        restitution.check(ode.restitution_coefficient, normal.restitution_coefficient, c.name);
        Comparison duration(std::string("duration ") + c.name, c.rel, 0.0);
        duration.check(ode.contact_duration, normal.contact_duration, c.name);
    }
}

BOOST_AUTO_TEST_CASE(energy_balances_to_the_integration_tolerance,
                     *boost::unit_test::description(
                         "kinetic (translation and spin) + normal and tangential strain + "
                         "normal dashpot + slip dissipation + mindlin's stiffness-change work "
                         "equals the initial kinetic energy")) {
    const ObliqueContactInput hooke =
        struck(hooke_contact(0.2, 0.8, ParticleShape::solid_sphere), 0.3, impact_speed);
    const ObliqueContactInput mindlin =
        struck(hertz_mindlin_contact(OdeDashpot::none, 0.0, ParticleShape::solid_sphere), 0.3,
               0.8 * impact_speed);
    const ObliqueContactInput tsuji =
        struck(hertz_mindlin_contact(OdeDashpot::viscous, 0.1, ParticleShape::disc), 0.2,
               impact_speed, 0.5 * impact_speed / sphere_radius);
    // gravity does no net work from touch to separation (delta = 0 at both)
    const ObliqueContactInput proportional =
        struck(hertz_mindlin_contact(OdeDashpot::stiffness_proportional, 1e-6, ParticleShape::disc),
               0.5, 0.3 * impact_speed, 0.0, 9.81);
    ObliqueContactInput mid_overlap = hooke;
    mid_overlap.lever_arm = LeverArm::mid_overlap;
    const Case cases[] = {
        {"hooke viscous + linear_history", hooke, smooth_ode_rel},
        {"hooke viscous + linear_history, lever arm R - delta/2", mid_overlap, smooth_ode_rel},
        {"hertz + mindlin", mindlin, hertz_ode_rel},
        {"hertz viscous + mindlin", tsuji, hertz_ode_rel},
        {"hertz stiffness-proportional + mindlin, gravity", proportional, hertz_ode_rel}};
    for (const Case& c : cases) {
        const ObliqueContactResult ode = solve_oblique_contact_ode(c.input);
        const EnergyBudget& e = ode.energy;
        BOOST_TEST_MESSAGE(c.name << ": switches " << ode.switches.size() << "; K0 "
                                  << e.initial_kinetic << ", K " << e.final_kinetic << ", E_t "
                                  << e.tangential_strain << ", D_n " << e.normal_dissipation
                                  << ", W_slip " << e.slip_work << ", D_slip " << e.slip_dissipation
                                  << ", W_k " << e.stiffness_change_work);
        BOOST_TEST(!ode.switches.empty(), c.name); // the case exercises the switches
        Comparison balance(std::string("energy imbalance / K0 ") + c.name, 0.0, c.rel);
        balance.check(e.imbalance / e.initial_kinetic, 0.0, c.name);
        BOOST_TEST(e.slip_dissipation >= -c.rel * e.initial_kinetic, c.name);
    }
}

BOOST_AUTO_TEST_CASE(
    the_mid_overlap_lever_arm_changes_the_rebound_by_at_most_the_overlap_ratio,
    *boost::unit_test::description(
        "the lever arm R - delta/2 (LAMMPS's and PFC's contact point) instead of R changes the "
        "rebound spin and tangential velocity of a stick-slip impact, by less than delta_max/R "
        "relative (the arm's largest relative change; 0.058 in this soft contact), and leaves the "
        "normal rebound alone")) {
    const ObliqueContactInput fixed =
        struck(hooke_contact(0.0, 2.0 / 7.0, ParticleShape::solid_sphere), 0.3, 0.5 * impact_speed);
    ObliqueContactInput mid = fixed;
    mid.lever_arm = LeverArm::mid_overlap;
    const ObliqueContactResult a = solve_oblique_contact_ode(fixed);
    const ObliqueContactResult b = solve_oblique_contact_ode(mid);
    const double ratio = impact_speed * std::sqrt(sphere_mass / normal_stiffness) / sphere_radius;
    const double spin_change = std::abs(b.spin - a.spin) / std::abs(a.spin);
    const double velocity_change =
        std::abs(b.tangential_velocity - a.tangential_velocity) / std::abs(a.tangential_velocity);
    BOOST_TEST_MESSAGE("delta_max/R " << ratio << ": spin change " << spin_change
                                      << ", tangential velocity change " << velocity_change);
    BOOST_TEST(spin_change > 1e-6);
    BOOST_TEST(spin_change < ratio);
    BOOST_TEST(velocity_change < ratio);
    BOOST_TEST(std::abs(b.restitution_coefficient - a.restitution_coefficient) <= 1e-9);
}

BOOST_AUTO_TEST_CASE(the_contact_starts_in_slip_when_the_spring_outruns_the_cap,
                     *boost::unit_test::description(
                         "hooke with linear_history and no dashpot starts in slip iff "
                         "k_t |u0| >= mu k_n V (both |S| and mu N grow linearly from touch)")) {
    ObliqueContactInput input = hooke_contact(0.0, 0.8, ParticleShape::solid_sphere);
    input.friction = 0.3;
    const double threshold =
        input.friction * normal_stiffness * impact_speed / input.tangential_stiffness;
    constexpr double margin = 1e-3; // well above the round-off of the ratio test
    input.tangential_velocity = (1.0 + margin) * threshold;
    BOOST_TEST((solve_oblique_contact_ode(input).initial_regime == ContactRegime::slip));
    input.tangential_velocity = (1.0 - margin) * threshold;
    BOOST_TEST((solve_oblique_contact_ode(input).initial_regime == ContactRegime::stick));
}

BOOST_AUTO_TEST_CASE(one_call_costs_milliseconds,
                     *boost::unit_test::description(
                         "one Hertz-Mindlin oblique contact with switches at rtol 1e-10 (time "
                         "printed, not asserted)")) {
    ObliqueContactInput input =
        hertz_mindlin_contact(OdeDashpot::viscous, 0.1, ParticleShape::solid_sphere);
    input.normal.relative_tolerance = 1e-10;
    input.friction = 0.3;
    input.tangential_velocity = impact_speed;
    constexpr int calls = 50;
    ObliqueContactResult last;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i)
        last = solve_oblique_contact_ode(input);
    const std::chrono::duration<double, std::micro> elapsed =
        std::chrono::steady_clock::now() - start;
    BOOST_TEST_MESSAGE("oblique contact ODE: " << elapsed.count() / calls << " us per call, "
                                               << last.steps << " CVODE steps, "
                                               << last.switches.size() << " switches");
    BOOST_TEST(last.restitution_coefficient > 0.0);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_naming_the_argument,
                     *boost::unit_test::description(
                         "non-physical input throws std::invalid_argument naming the argument, "
                         "its value and the allowed range")) {
    const ObliqueContactInput good = hooke_contact(0.1, 0.8, ParticleShape::solid_sphere);
    ObliqueContactInput bad = good;
    bad.friction = -0.1;
    rejects([&] { solve_oblique_contact_ode(bad); }, {"friction", "-0.1", "[0, inf)"});
    bad = good;
    bad.inertia_factor = 1.5;
    rejects([&] { solve_oblique_contact_ode(bad); }, {"inertia_factor", "1.5", "(0, 1]"});
    bad = good;
    bad.normal.tension = OdeTension::no_tension;
    rejects([&] { solve_oblique_contact_ode(bad); }, {"normal.tension", "{full}"});
    bad = good;
    bad.tangential = TangentialSpring::mindlin;
    rejects([&] { solve_oblique_contact_ode(bad); }, {"tangential", "mindlin needs hertz"});
    bad = good;
    bad.tangential_stiffness = 0.0;
    rejects([&] { solve_oblique_contact_ode(bad); }, {"tangential_stiffness", "(0, inf)"});
}
