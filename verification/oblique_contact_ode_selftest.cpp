// Self-tests of the oblique contact ODE oracle (oracles/contact/oblique_contact_ode.hpp): its
// limits -- gross sliding (the rigid impulse map), stick throughout (a closed-form tangential
// oscillation, undamped and with the tangential dashpot), the normal motion untouched by
// friction (the contact_ode oracle) -- and its energy balance with and without the tangential
// dashpot, before any frictional DEM kernel is compared with it.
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

BOOST_AUTO_TEST_CASE(
    a_contact_that_starts_in_stick_does_not_slide_throughout,
    *boost::unit_test::description(
        "Chung & Ooi's test 5 sphere (steel, R = 10 um, V = 5 m/s, mu = 0.3, hertz + mindlin, no "
        "dashpot) at u0/V = tan 15 and tan 20 deg, below the slip threshold (2/3) k_M u0 < mu "
        "k_H V: it starts in stick, and its tangential impulse stays below the cap mu int N dt "
        "(round-off at touch, where g_stick = 0, must not switch it to a slip that never ends)")) {
    const double radius = 1e-5, young = 2.08e11, nu = 0.3, speed = 5.0;
    const double mass = 7850.0 * 4.0 / 3.0 * pi * radius * radius * radius;
    const double shear = young / (2.0 * (1.0 + nu));
    ObliqueContactInput input;
    input.normal.spring = OdeSpring::hertz;
    input.normal.stiffness = 4.0 / 3.0 * young / (1.0 - nu * nu) * std::sqrt(radius);
    input.normal.dashpot = OdeDashpot::none;
    input.normal.mass = mass;
    input.normal.impact_speed = speed;
    input.normal.relative_tolerance = 1e-11;
    input.tangential = TangentialSpring::mindlin;
    input.tangential_stiffness = mindlin_stiffness_coefficient(shear / (2.0 - nu), radius);
    input.friction = 0.3;
    input.radius = radius;
    input.inertia_factor = inertia_factor(ParticleShape::solid_sphere);
    input.lever_arm = LeverArm::mid_overlap;
    for (double degrees : {15.0, 20.0}) {
        input.tangential_velocity = speed * std::tan(degrees * pi / 180.0);
        const ObliqueContactResult r = solve_oblique_contact_ode(input);
        const double cap = input.friction * r.normal_impulse;
        BOOST_TEST_MESSAGE(degrees << " deg: |J_t| / (mu J_n) = "
                                   << std::abs(r.tangential_impulse) / cap);
        BOOST_TEST((r.initial_regime == ContactRegime::stick));
        BOOST_TEST(std::abs(r.tangential_impulse) < (1.0 - 1e-3) * cap);
    }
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

BOOST_AUTO_TEST_CASE(
    a_tangential_dashpot_in_stick_is_a_damped_oscillation_of_the_slip,
    *boost::unit_test::description(
        "hooke with a viscous dashpot (zeta 0.2) and linear_history with the tangential dashpot "
        "eta_t = xgammat c (xgammat 0.5, 2), mu large: the slip is the damped oscillator u'' + "
        "A eta_t u' + A k_t u = 0 (A = (1 + 1/kappa)/m, u(0) = u0, u'(0) = -A eta_t u0) until "
        "the normal force falls to 0 at t* = (pi - atan2(2 beta omega_d, omega_0^2 - 2 beta^2)) "
        "/ omega_d, and then slides freely (F_t = 0): u' = u(t*)")) {
    struct Case {
        const char* name;
        double stiffness_ratio;
        double dashpot_ratio;
        ParticleShape shape;
    };
    const Case cases[] = {
        {"sphere, k_t/k_n = 2/7, xgammat 0.5", 2.0 / 7.0, 0.5, ParticleShape::solid_sphere},
        {"disc, k_t/k_n = 0.8, xgammat 2", 0.8, 2.0, ParticleShape::disc}};
    constexpr double zeta = 0.2, friction = 1e8;
    for (const Case& c : cases) {
        ObliqueContactInput input = hooke_contact(zeta, c.stiffness_ratio, c.shape);
        input.friction = friction;
        input.tangential_damping = c.dashpot_ratio;
        input.tangential_velocity = impact_speed;
        input.spin = 0.5 * impact_speed / sphere_radius; // u0 = V/2
        const ObliqueContactResult ode = solve_oblique_contact_ode(input);
        // the normal motion: delta = (V/omega_d) e^{-beta t} sin(omega_d t)
        const double omega_0 = std::sqrt(normal_stiffness / sphere_mass);
        const double beta = zeta * omega_0, omega_d = omega_0 * std::sqrt(1.0 - zeta * zeta);
        const double t_star =
            (pi - std::atan2(2.0 * beta * omega_d, omega_0 * omega_0 - 2.0 * beta * beta)) /
            omega_d;
        const double c_n = 2.0 * zeta * std::sqrt(sphere_mass * normal_stiffness);
        // the tangential oscillator
        const double kappa = input.inertia_factor;
        const double mobility = (1.0 + 1.0 / kappa) / sphere_mass; // A
        const double eta = c.dashpot_ratio * c_n;
        const double beta_t = 0.5 * mobility * eta;
        const double omega_dt = std::sqrt(mobility * input.tangential_stiffness - beta_t * beta_t);
        const double u0 = ode.incident_slip;
        const auto slip_at = [&](double t) {
            return u0 * std::exp(-beta_t * t) *
                   (std::cos(omega_dt * t) - beta_t / omega_dt * std::sin(omega_dt * t));
        };
        const double slip_rate = -u0 * std::exp(-beta_t * t_star) *
                                 (omega_dt + beta_t * beta_t / omega_dt) *
                                 std::sin(omega_dt * t_star);
        // The contact slips from where mu N = |F_t|, tau = |F_t| / (mu dN/dt) before t*, with
        // dN/dt = k_n delta_dot(t*) (delta_ddot = 0 where F_n = 0): the slip changes u by at
        // most 2 A |F_t| tau against the stick solution, the bound added to the tolerance.
        const double end_force = std::abs(slip_rate) / mobility;
        const double end_overlap_rate =
            impact_speed * std::exp(-beta * t_star) *
            (std::cos(omega_d * t_star) - beta / omega_d * std::sin(omega_d * t_star));
        const double end_slip_bound = 2.0 * mobility * end_force * end_force /
                                      (friction * normal_stiffness * std::abs(end_overlap_rate));
        BOOST_TEST_MESSAGE(c.name << ": switches " << ode.switches.size() << ", u' "
                                  << ode.rebound_slip << " vs " << slip_at(t_star)
                                  << ", slip bound " << end_slip_bound << " m/s, D_t "
                                  << ode.energy.tangential_dashpot_dissipation << " J");
        BOOST_TEST((ode.initial_regime == ContactRegime::stick), c.name);
        // the slip on the vanishing cap, and its direction reset to sign(u) once N = 0
        BOOST_TEST((ode.switches.size() == 1u || ode.switches.size() == 2u), c.name);
        BOOST_TEST(ode.switches.front().time <= t_star, c.name);
        Comparison slip(std::string("u' ") + c.name, smooth_ode_rel,
                        ode_abs_floor * impact_speed + end_slip_bound);
        slip.check(ode.rebound_slip, slip_at(t_star), c.name);
        const double expected_velocity =
            input.tangential_velocity - (u0 - slip_at(t_star)) * kappa / (1.0 + kappa);
        Comparison velocity(std::string("v_t' ") + c.name, smooth_ode_rel,
                            ode_abs_floor * impact_speed + end_slip_bound);
        velocity.check(ode.tangential_velocity, expected_velocity, c.name);
    }
}

BOOST_AUTO_TEST_CASE(
    the_energy_balances_with_the_tangential_dashpot,
    *boost::unit_test::description(
        "with the tangential dashpot (xgammat 0.5 and 1) the ledger K + U_n + E_t + D_n + D_t + "
        "D_slip + W_k equals K0 to the integration tolerance, through stick-slip switches, for "
        "hooke viscous + linear_history (both lever arms) and hertz stiffness-proportional + "
        "mindlin; D_t = int eta_t u^2 dt > 0")) {
    ObliqueContactInput hooke =
        struck(hooke_contact(0.2, 0.8, ParticleShape::solid_sphere), 0.3, impact_speed);
    hooke.tangential_damping = 0.5;
    ObliqueContactInput mid_overlap = hooke;
    mid_overlap.lever_arm = LeverArm::mid_overlap;
    mid_overlap.spin = 0.5 * impact_speed / sphere_radius;
    ObliqueContactInput proportional =
        struck(hertz_mindlin_contact(OdeDashpot::stiffness_proportional, 1e-5, ParticleShape::disc),
               0.3, 0.5 * impact_speed);
    proportional.tangential_damping = 1.0;
    const Case cases[] = {
        {"hooke viscous + linear_history + dashpot", hooke, smooth_ode_rel},
        {"the same, lever arm R - delta/2, spin", mid_overlap, smooth_ode_rel},
        {"hertz stiffness-proportional + mindlin + dashpot", proportional, hertz_ode_rel}};
    for (const Case& c : cases) {
        const ObliqueContactResult ode = solve_oblique_contact_ode(c.input);
        const EnergyBudget& e = ode.energy;
        BOOST_TEST_MESSAGE(c.name << ": switches " << ode.switches.size() << "; K0 "
                                  << e.initial_kinetic << ", K " << e.final_kinetic << ", E_t "
                                  << e.tangential_strain << ", D_n " << e.normal_dissipation
                                  << ", D_t " << e.tangential_dashpot_dissipation << ", D_slip "
                                  << e.slip_dissipation << ", W_k " << e.stiffness_change_work
                                  << "; imbalance/K0 " << e.imbalance / e.initial_kinetic);
        BOOST_TEST(!ode.switches.empty(), c.name);
        BOOST_TEST(e.tangential_dashpot_dissipation > 1e-3 * e.initial_kinetic, c.name);
        Comparison balance(std::string("energy imbalance / K0 ") + c.name, 0.0, c.rel);
        balance.check(e.imbalance / e.initial_kinetic, 0.0, c.name);
    }
}

BOOST_AUTO_TEST_CASE(
    a_vanishing_tangential_dashpot_gives_the_dashpot_free_rebound,
    *boost::unit_test::description(
        "xgammat = 1e-9 (the dashpot's state, right-hand side and switch functions) changes the "
        "rebound of a stick-slip impact by O(1e-9) against xgammat = 0 (the dashpot-free law): "
        "no term of the dashpot path is left over when it is small, for hooke viscous + "
        "linear_history and hertz viscous + mindlin")) {
    const ObliqueContactInput hooke =
        struck(hooke_contact(0.2, 0.8, ParticleShape::solid_sphere), 0.3, impact_speed);
    const ObliqueContactInput tsuji =
        struck(hertz_mindlin_contact(OdeDashpot::viscous, 0.1, ParticleShape::solid_sphere), 0.3,
               impact_speed, 0.5 * impact_speed / sphere_radius);
    const Case cases[] = {{"hooke viscous + linear_history", hooke, smooth_ode_rel},
                          {"hertz viscous + mindlin", tsuji, hertz_ode_rel}};
    constexpr double small_ratio = 1e-9;
    for (const Case& c : cases) {
        ObliqueContactInput damped = c.input;
        damped.tangential_damping = small_ratio;
        const ObliqueContactResult a = solve_oblique_contact_ode(c.input);
        const ObliqueContactResult b = solve_oblique_contact_ode(damped);
        // the rebound moves by O(xgammat) times the slip scale; 1e3 xgammat is far above it
        // and far below any term the dashpot path could get wrong at O(1)
        Comparison velocity(std::string("v_t' ") + c.name, 0.0,
                            c.rel * impact_speed + 1e3 * small_ratio * impact_speed);
        velocity.check(b.tangential_velocity, a.tangential_velocity, c.name);
        Comparison spin(std::string("omega' ") + c.name, 0.0,
                        (c.rel + 1e3 * small_ratio) * impact_speed / sphere_radius);
        spin.check(b.spin, a.spin, c.name);
        BOOST_TEST(a.switches.size() == b.switches.size(), c.name);
        BOOST_TEST(b.energy.tangential_dashpot_dissipation > 0.0, c.name);
        BOOST_TEST(a.energy.tangential_dashpot_dissipation == 0.0, c.name);
    }
}

BOOST_AUTO_TEST_CASE(
    with_the_dashpot_the_contact_starts_in_slip_when_its_force_outruns_the_cap,
    *boost::unit_test::description(
        "hooke viscous with linear_history and the tangential dashpot: at touch F_t = -eta_t u0 "
        "and mu N = mu c V (the springs start at 0), so the contact starts in slip iff "
        "xgammat |u0| >= mu V")) {
    ObliqueContactInput input = hooke_contact(0.2, 0.8, ParticleShape::solid_sphere);
    input.friction = 0.3;
    input.tangential_damping = 0.5;
    const double threshold = input.friction * impact_speed / input.tangential_damping;
    constexpr double margin = 1e-3; // above the spring terms k eps ~ 1e-9 c at the probe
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
    input.tangential_damping = 0.5;
    const auto damped_start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i)
        last = solve_oblique_contact_ode(input);
    const std::chrono::duration<double, std::micro> damped_elapsed =
        std::chrono::steady_clock::now() - damped_start;
    BOOST_TEST_MESSAGE("with the tangential dashpot (xgammat 0.5): "
                       << damped_elapsed.count() / calls << " us per call, " << last.steps
                       << " CVODE steps, " << last.switches.size() << " switches");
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
    bad = good;
    bad.tangential_damping = -0.5;
    rejects([&] { solve_oblique_contact_ode(bad); }, {"tangential_damping", "-0.5", "[0, inf)"});
}
