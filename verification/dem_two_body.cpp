// Two moving spheres of unequal mass colliding, head on and obliquely, frictionless, with
// each normal dashpot, against the one-contact ODE (oracles/contact/contact_ode.hpp) of the
// reduced problem: the relative normal motion of two free bodies is that of one body of mass
// m_c = m1 m2/(m1 + m2) on a fixed base, so the kernel must give the ODE's restitution
// coefficient and contact duration for that m_c. Every other kernel comparison has one body
// on a wall or a fixed partner, where m_c is the moving mass: a bug in m_c of a moving pair,
// or in a pair's mixing rules (two materials of different G, nu, zeta), shows only here.
//
// Error model: the leapfrog's lagged dashpot gives a first-order error in e,
// |e_h - e| <= zeta omega dt (1 + e) + (omega dt)^2 (the restitution case's
// restitution_error_bound; omega = sqrt(k/m_c), zeta the viscous ratio or beta omega / 2), and
// the contact begins and ends between steps, so the duration is within 2 dt (plus the band's
// fraction of T_c). The oblique
// impact adds the turn of the line of centres during contact, theta ~ v_t T_c/(r1 + r2), which
// the one-dimensional ODE leaves out: the centripetal v_t^2/(r1 + r2) over T_c changes the
// normal speed by about theta v_t, so e by theta v_t/v_n; the band takes twice that.
#define BOOST_TEST_MODULE dem_two_body
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "dem/solver.hpp"
#include "oracles/contact/contact_ode.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include <cmath>

using namespace demefg::dem;
using demefg::Vec;
using demefg::verification::within;
namespace oracle = demefg::oracle;

namespace {

constexpr double density = 2600.0;     // [kg/m^3]
constexpr double r1 = 5e-3, r2 = 8e-3; // [m]: m2/m1 = (8/5)^3 = 4.1
constexpr double v1 = 1.5, v2 = -0.5;  // [m/s] along x: approach speed 2 m/s
constexpr double omega_dt = 5e-3;      // time step as a fraction of 1/omega

/// What a two-body run measured.
struct TwoBodyOutcome {
    double restitution;      ///< -(w' . u')/(w . u): relative velocity w along the centre line u
    double contact_duration; ///< steps in contact x dt [s]
    double normal_speed;     ///< approach speed along the line of centres at touch [m/s]
    double tangential_speed; ///< relative speed across it at touch [m/s]
    double momentum_error;   ///< |m1 v1' + m2 v2' - (m1 v1 + m2 v2)| / (m1 |v1 - v2|)
};

/// Two spheres moving along x towards each other, sphere 2's centre `offset` [m] above the
/// line of sphere 1's motion, touching 3.5 steps after the start; run until the contact ends.
template <class Model>
TwoBodyOutcome collide(const Material& a, const Material& b, double offset, double dt,
                       const Model& model = Model{}) {
    Scene<3> scene;
    scene.materials = {a, b};
    const double m1 = particle_mass<3>(density, r1), m2 = particle_mass<3>(density, r2);
    const double reach = r1 + r2, touch_x = std::sqrt(reach * reach - offset * offset);
    const double start_x = touch_x + 3.5 * dt * (v1 - v2);
    scene.particles.add(Vec<3>::Zero(), Vec<3>(v1, 0, 0), r1, m1, false, 0);
    scene.particles.add(Vec<3>(start_x, offset, 0), Vec<3>(v2, 0, 0), r2, m2, false, 1);
    SolverOptions o;
    o.dt = dt;
    Solver<3, Model> solver(scene, model, o);
    const auto& p = solver.scene().particles;
    const Vec<3> u_touch = Vec<3>(touch_x, offset, 0) / reach;
    const Vec<3> w0(v1 - v2, 0, 0);
    const Vec<3> momentum0 = m1 * p.velocity[0] + m2 * p.velocity[1];
    long steps_in_contact = 0;
    bool touched = false;
    for (long n = 0; n < 1000000; ++n) {
        solver.step();
        if (!solver.contacts().empty()) {
            touched = true;
            ++steps_in_contact;
        } else if (touched) {
            break;
        }
    }
    BOOST_REQUIRE(touched && solver.contacts().empty());
    const Vec<3> u_end = (p.position[1] - p.position[0]).normalized();
    const Vec<3> w_end = p.velocity[0] - p.velocity[1];
    const double v_n = w0.dot(u_touch);
    TwoBodyOutcome out;
    out.restitution = -w_end.dot(u_end) / v_n;
    out.contact_duration = double(steps_in_contact) * dt;
    out.normal_speed = v_n;
    out.tangential_speed = (w0 - v_n * u_touch).norm();
    out.momentum_error =
        (m1 * p.velocity[0] + m2 * p.velocity[1] - momentum0).norm() / (m1 * w0.norm());
    return out;
}

double reduced_mass() {
    const double m1 = particle_mass<3>(density, r1), m2 = particle_mass<3>(density, r2);
    return m1 * m2 / (m1 + m2); // written here, not taken from the kernel's effective_mass
}

/// The kernel against the ODE of the reduced problem: e within the first-order band (plus the
/// oblique term), the duration within 2 dt, momentum to round-off.
void compare(const TwoBodyOutcome& kernel, const oracle::ContactOdeInput& input, double omega,
             double band_zeta, double dt, const char* what) {
    oracle::ContactOdeInput in = input;
    in.mass = reduced_mass();
    in.impact_speed = kernel.normal_speed;
    const auto ode = oracle::solve_contact_ode(in);
    const double e = ode.restitution_coefficient;
    const double first_order = band_zeta * omega * dt * (1.0 + e) + (omega * dt) * (omega * dt);
    const double theta = kernel.tangential_speed * ode.contact_duration / (r1 + r2);
    const double oblique = 2.0 * theta * kernel.tangential_speed / kernel.normal_speed;
    const double band = first_order + oblique;
    BOOST_TEST_MESSAGE(what << ": e = " << kernel.restitution << " (ODE " << e << ", |error| "
                            << std::abs(kernel.restitution - e) << ", band " << band << "); T_c = "
                            << kernel.contact_duration << " s (ODE " << ode.contact_duration
                            << " s, dt " << dt << " s); momentum " << kernel.momentum_error);
    BOOST_TEST(within(kernel.restitution, e, 0.0, band));
    // The touch and the end fall between steps (2 dt), and the lagged dashpot moves the end
    // by the first-order band's fraction of T_c.
    BOOST_TEST(within(kernel.contact_duration, ode.contact_duration, first_order, 2.0 * dt));
    // The linear spring with zero gravity has Kawaguchi's closed form, e = exp(-zeta pi /
    // sqrt(1 - zeta^2)), zeta = band_zeta (the viscous ratio or beta omega / 2): the kernel
    // checks that oracle too, not only its self-tests.
    if (in.spring == oracle::OdeSpring::linear)
        BOOST_TEST(within(kernel.restitution, oracle::kawaguchi_restitution(band_zeta), 0.0, band));
    // Equal and opposite contact forces: the total momentum changes by round-off only
    // (a few u per step over ~1e3 steps).
    BOOST_TEST(kernel.momentum_error <= 1e-12);
}

/// Two linear materials of different per-body stiffness whose series stiffness is k, with the
/// dashpot parameters given (different on the two, so a wrong mixing rule shows).
std::pair<Material, Material> linear_pair(double k, double zeta_a, double zeta_b, double beta_a,
                                          double beta_b) {
    Material a, b;
    a.normal_stiffness = 3.0 * k; // series: 1/(3k) + 1/(1.5k) = 1/k
    b.normal_stiffness = 1.5 * k;
    a.damping_ratio = zeta_a;
    b.damping_ratio = zeta_b;
    a.stiffness_damping = beta_a;
    b.stiffness_damping = beta_b;
    return {a, b};
}

} // namespace

BOOST_AUTO_TEST_SUITE(two_moving_bodies)

constexpr double stiffness = 2e7; // [N/m]: T_c ~ 25 us, peak overlap ~ 1.5e-5 m (3e-3 r1)

BOOST_AUTO_TEST_CASE(
    viscous_head_on_gives_the_reduced_mass_restitution,
    *boost::unit_test::description(
        "two spheres of mass ratio 4.1, both moving, head on, linear spring with a viscous "
        "dashpot (zeta 0.2 and 0.4 on the two materials, mean 0.3): e and the contact "
        "duration match the contact ODE of the reduced mass m1 m2/(m1 + m2) within the "
        "first-order band zeta omega dt (1 + e) + (omega dt)^2 and 2 dt; momentum to "
        "round-off")) {
    const auto [a, b] = linear_pair(stiffness, 0.2, 0.4, 0.0, 0.0);
    const double omega = std::sqrt(stiffness / reduced_mass()), dt = omega_dt / omega;
    using M = ContactModel<normal::Hooke, damping::Viscous>;
    const auto kernel = collide<M>(a, b, 0.0, dt);
    oracle::ContactOdeInput in;
    in.spring = oracle::OdeSpring::linear;
    in.stiffness = stiffness;
    in.dashpot = oracle::OdeDashpot::viscous;
    in.damping = 0.3;
    compare(kernel, in, omega, 0.3, dt, "viscous head on");
}

BOOST_AUTO_TEST_CASE(
    stiffness_proportional_head_on_gives_the_reduced_mass_restitution,
    *boost::unit_test::description(
        "the same head-on pair with a stiffness-proportional dashpot (beta omega 0.4 and 0.8 "
        "on the two materials, mean 0.6, omega = sqrt(k/m_c)): e and the duration match the "
        "contact ODE of the reduced mass within the first-order band (zeta = beta omega/2) "
        "and 2 dt")) {
    const double omega = std::sqrt(stiffness / reduced_mass()), dt = omega_dt / omega;
    const auto [a, b] = linear_pair(stiffness, 0.0, 0.0, 0.4 / omega, 0.8 / omega);
    using M = ContactModel<normal::Hooke, damping::StiffnessProportional>;
    const auto kernel = collide<M>(a, b, 0.0, dt);
    oracle::ContactOdeInput in;
    in.spring = oracle::OdeSpring::linear;
    in.stiffness = stiffness;
    in.dashpot = oracle::OdeDashpot::stiffness_proportional;
    in.damping = 0.6 / omega;
    compare(kernel, in, omega, 0.3, dt, "stiffness-proportional head on");
}

BOOST_AUTO_TEST_CASE(
    viscous_oblique_gives_the_reduced_mass_restitution,
    *boost::unit_test::description(
        "the pair off centre (line of centres at 30 degrees to the motion at touch), "
        "frictionless, viscous: the normal restitution matches the reduced-mass ODE within "
        "the first-order band plus the turn of the line of centres theta v_t/v_n")) {
    const auto [a, b] = linear_pair(stiffness, 0.2, 0.4, 0.0, 0.0);
    const double omega = std::sqrt(stiffness / reduced_mass()), dt = omega_dt / omega;
    using M = ContactModel<normal::Hooke, damping::Viscous>;
    const auto kernel = collide<M>(a, b, 0.5 * (r1 + r2), dt);
    oracle::ContactOdeInput in;
    in.spring = oracle::OdeSpring::linear;
    in.stiffness = stiffness;
    in.dashpot = oracle::OdeDashpot::viscous;
    in.damping = 0.3;
    compare(kernel, in, omega, 0.3, dt, "viscous oblique");
}

BOOST_AUTO_TEST_CASE(
    stiffness_proportional_oblique_gives_the_reduced_mass_restitution,
    *boost::unit_test::description(
        "the off-centre pair with the stiffness-proportional dashpot: the normal restitution "
        "and duration match the reduced-mass ODE within the first-order band plus theta "
        "v_t/v_n")) {
    const double omega = std::sqrt(stiffness / reduced_mass()), dt = omega_dt / omega;
    const auto [a, b] = linear_pair(stiffness, 0.0, 0.0, 0.4 / omega, 0.8 / omega);
    using M = ContactModel<normal::Hooke, damping::StiffnessProportional>;
    const auto kernel = collide<M>(a, b, 0.5 * (r1 + r2), dt);
    oracle::ContactOdeInput in;
    in.spring = oracle::OdeSpring::linear;
    in.stiffness = stiffness;
    in.dashpot = oracle::OdeDashpot::stiffness_proportional;
    in.damping = 0.6 / omega;
    compare(kernel, in, omega, 0.3, dt, "stiffness-proportional oblique");
}

BOOST_AUTO_TEST_CASE(
    hertz_viscous_head_on_mixes_two_materials,
    *boost::unit_test::description(
        "head on, Hertz spring of two materials (G 2e7 and 4e7 Pa, nu 0.1 and 0.4: the PFC "
        "mean G 3e7, nu 0.25, R~ = 2 r1 r2/(r1 + r2)) with a viscous tangent dashpot "
        "(zeta 0.3): e and the duration match the Hertz contact ODE of the reduced mass, "
        "e within the first-order band at omega of the peak tangent stiffness")) {
    Material a, b;
    a.shear_modulus = 2e7;
    b.shear_modulus = 4e7;
    a.poisson_ratio = 0.1;
    b.poisson_ratio = 0.4;
    a.damping_ratio = b.damping_ratio = 0.3;
    // The expected pair stiffness from the oracle side's own k_H and the PFC mixing rule.
    const double k_h = oracle::pfc_hertz_stiffness(3e7, 0.25, 2.0 * r1 * r2 / (r1 + r2));
    const double m_c = reduced_mass(), speed = v1 - v2;
    const auto peak = oracle::hertz_impact(0.75 * k_h, 1.0, m_c, speed); // E* sqrt(R*) = 3/4 k_H
    const double omega = std::sqrt(1.5 * k_h * std::sqrt(peak.max_overlap) / m_c);
    const double dt = omega_dt / omega;
    using M = ContactModel<normal::Hertz, damping::Viscous>;
    const auto kernel = collide<M>(a, b, 0.0, dt);
    oracle::ContactOdeInput in;
    in.spring = oracle::OdeSpring::hertz;
    in.stiffness = k_h;
    in.dashpot = oracle::OdeDashpot::viscous;
    in.damping = 0.3;
    compare(kernel, in, omega, 0.3, dt, "hertz viscous head on");
}

BOOST_AUTO_TEST_SUITE_END()
