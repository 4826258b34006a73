// Unit tests of the DEM kernel's pieces: each sub-model alone with prescribed kinematics,
// the mixing rules, the narrow phase, and properties of the integrator that hold exactly.
#define BOOST_TEST_MODULE dem_unit
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/solver.hpp"
#include "geometry/narrow_phase.hpp"
#include "oracles/contact/restitution_closed_form.hpp"
#include "oracles/integrators/central_difference_stability.hpp"

#include <cmath>

using namespace demefg;
using namespace demefg::dem;

using demefg::verification::within;

BOOST_AUTO_TEST_CASE(
    hertz_force_is_the_derivative_of_its_strain_energy,
    *boost::unit_test::description(
        "the Hertz strain energy is the potential of the Hertz force, and the tangent stiffness "
        "its derivative (central differences, step 1e-6 delta: truncation ~1e-12).")) {
    using H = normal::Hertz;
    const H::Pair h{3.7e9};
    for (double delta : {1e-7, 1e-5, 3e-4}) {
        const double s = 1e-6 * delta;
        const double dU =
            (H::strain_energy(h, delta + s) - H::strain_energy(h, delta - s)) / (2 * s);
        const double dF = (H::force(h, delta + s) - H::force(h, delta - s)) / (2 * s);
        BOOST_TEST(within(dU, H::force(h, delta), 1e-8));
        BOOST_TEST(within(dF, H::tangent_stiffness(h, delta), 1e-8));
        BOOST_TEST(within(H::secant_stiffness(h, delta) * delta, H::force(h, delta), 1e-14));
    }
    using L = normal::Hooke;
    const L::Pair l{1.5e5};
    BOOST_TEST(within(L::strain_energy(l, 2e-4), 0.5 * L::force(l, 2e-4) * 2e-4, 1e-15));
}

BOOST_AUTO_TEST_CASE(
    viscous_dashpot_on_hertz_is_tsuji_with_alpha_sqrt6_beta,
    *boost::unit_test::description(
        "the viscous dashpot on a Hertz spring is Tsuji's alpha sqrt(m k_H) delta^(1/4) with alpha "
        "= sqrt(6) beta (tangent stiffness) or 2 beta (secant).")) {
    using H = normal::Hertz;
    const H::Pair h{2.0e8};
    const double m = 1.3e-3, beta = 0.37, delta = 4e-5;
    const double tsuji = std::sqrt(m * h.hertz_stiffness) * std::pow(delta, 0.25);
    damping::Viscous tangent, secant;
    tangent.stiffness_seen = damping::DashpotStiffness::tangent;
    secant.stiffness_seen = damping::DashpotStiffness::secant;
    const damping::Viscous::Pair zeta{beta};
    BOOST_TEST(
        within(tangent.coefficient<H>(zeta, h, delta, m), std::sqrt(6.0) * beta * tsuji, 1e-14));
    BOOST_TEST(within(secant.coefficient<H>(zeta, h, delta, m), 2.0 * beta * tsuji, 1e-14));
    const damping::StiffnessProportional sp;
    const damping::StiffnessProportional::Pair sp_beta{1e-5};
    BOOST_TEST(within(sp.coefficient<H>(sp_beta, h, delta, m),
                      1e-5 * H::tangent_stiffness(h, delta), 1e-15));
}

BOOST_AUTO_TEST_CASE(
    no_tension_clips_the_total_force_at_zero,
    *boost::unit_test::description("`no_tension` clips the total force at zero by reducing the "
                                   "dashpot part; `full` lets the dashpot pull.")) {
    using Model = ContactModel<normal::Hooke, damping::Viscous>;
    Model full, clipped;
    full.tension = TensionPolicy::full;
    clipped.tension = TensionPolicy::no_tension;
    const double m = 1e-3, delta = 1e-6, separating = -5.0;
    // k = 1e5 N/m, zeta = 0.5, m_c = m: the pair parameters the model would build.
    Model::Pair pair;
    pair.effective_mass = m;
    pair.normal = {1e5};
    pair.damping = {0.5};
    auto evaluate = [&](const Model& model, double overlap_rate) {
        ContactKinematics<3> k;
        k.overlap = delta;
        k.normal = Vec<3>::UnitZ();
        k.relative_velocity = -overlap_rate * k.normal;
        k.overlap_rate = overlap_rate;
        k.dt = 1e-6;
        Model::History<3> history;
        return model.evaluate(k, pair, history).normal;
    };
    const NormalForce f = evaluate(full, separating);
    const NormalForce c = evaluate(clipped, separating);
    BOOST_TEST(f.total < 0.0);
    BOOST_TEST(c.total == 0.0);
    BOOST_TEST(c.dashpot == -c.spring);
    BOOST_TEST(c.spring == f.spring);
    const NormalForce approaching = evaluate(clipped, 5.0);
    BOOST_TEST(approaching.total == evaluate(full, 5.0).total);
}

BOOST_AUTO_TEST_CASE(
    mixing_rules_and_pfc_hertz_stiffness,
    *boost::unit_test::description(
        "mixing rules — series stiffness and effective mass treat a rigid partner as infinite; the "
        "PFC Hertz stiffness equals (4/3) E* sqrt(R*) for two like spheres and the oracle's own "
        "copy of the formula for unlike balls and a wall.")) {
    BOOST_TEST(series_stiffness(2e5, 2e5) == 1e5);
    BOOST_TEST(series_stiffness(3e5, rigid) == 3e5);
    BOOST_TEST(effective_mass(2.0, 2.0) == 1.0);
    BOOST_TEST(effective_mass(rigid, 0.7) == 0.7);
    BOOST_TEST(hertz_radius_pfc(0.004, rigid) == 0.004);
    const double G = 3e10, nu = 0.3, R = 0.005, E = 2 * G * (1 + nu);
    const double e_star = E / (2 * (1 - nu * nu)), r_star = R / 2;
    BOOST_TEST(within(hertz_stiffness_pfc(G, nu, hertz_radius_pfc(R, R)),
                      4.0 / 3.0 * e_star * std::sqrt(r_star), 1e-14));
    // The formula is written twice on purpose, once on each side of the oracle wall: the two
    // agree to round-off for unlike balls and against a wall (a handful of products and one
    // square root, each within half an ulp: 1e-15 relative allows ~4 ulps either way).
    for (const auto& [g, v, r1, r2] :
         {std::tuple{3e7, 0.5, 0.005, 0.005}, std::tuple{3e10, 0.3, 0.002, 0.007},
          std::tuple{1e11, -0.5, 0.3, rigid}}) {
        const double r_pfc = hertz_radius_pfc(r1, r2);
        BOOST_TEST(within(hertz_stiffness_pfc(g, v, r_pfc),
                          oracle::pfc_hertz_stiffness(g, v, r_pfc), 1e-15));
    }
}

BOOST_AUTO_TEST_CASE(
    kernel_critical_step_equals_the_oracle_limit,
    *boost::unit_test::description(
        "the kernel's critical step (written in core/) equals the oracle's Jury-condition limit "
        "for the lagged dashpot (written independently in oracles/), and its asymptote "
        "1/(zeta omega) for heavily overdamped contacts (zeta up to 1e200, no overflow).")) {
    const double k = 1.57e5, m = 1.36e-3, omega = std::sqrt(k / m);
    for (double zeta : {0.0, 0.1, 0.5, 0.9, 2.0}) {
        const double c = 2 * zeta * std::sqrt(k * m);
        const double ref =
            oracle::central_difference_critical_step(omega, zeta, oracle::DampingVelocity::lagged);
        BOOST_TEST(within(critical_time_step(k, c, m), ref, 1e-13));
        BOOST_TEST(step_is_stable(k, c, m, ref * (1 - 1e-9)));
        BOOST_TEST(!step_is_stable(k, c, m, ref * (1 + 1e-9)));
    }
    // Heavily overdamped (where the difference form cancels, or c^2 overflows): the limit
    // (2/omega)/(sqrt(1 + zeta^2) + zeta) = (1/(zeta omega))(1 - 1/(4 zeta^2) + O(zeta^-4)),
    // the remainder below 1e-12 relative for zeta >= 1e3.
    for (double zeta : {1e3, 1e8, 1e200}) {
        const double c = 2 * zeta * std::sqrt(k * m);
        const double ref = (1.0 - 0.25 / (zeta * zeta)) / (zeta * omega);
        BOOST_TEST(within(critical_time_step(k, c, m), ref, 1e-12));
    }
}

BOOST_AUTO_TEST_CASE(
    narrow_phase_end_points_and_degenerate_centres,
    *boost::unit_test::description(
        "a disc at a segment's end point touches the end point (one contact, normal along the line "
        "of centres); coincident centres get a fixed normal.")) {
    const Vec<2> a(0, 0), b(1, 0);
    const auto g = geometry::disc_segment(Vec<2>(1.0 + 0.6, 0.6), 1.0, a, b);
    BOOST_TEST(within(g.overlap, 1.0 - std::sqrt(0.72), 1e-15));
    BOOST_TEST(within(g.normal.x(), std::sqrt(0.5), 1e-15));
    const auto inside = geometry::disc_segment(Vec<2>(0.5, 0.2), 0.25, a, b);
    BOOST_TEST(within(inside.overlap, 0.05, 1e-14));
    BOOST_TEST(inside.normal.y() == 1.0);
    const auto same = geometry::sphere_sphere<3>(Vec<3>(1, 2, 3), 0.1, Vec<3>(1, 2, 3), 0.2);
    BOOST_TEST(within(same.overlap, 0.3, 1e-15));
    BOOST_TEST(same.normal.norm() == 1.0);
}

BOOST_AUTO_TEST_CASE(free_flight_under_gravity_is_exact,
                     *boost::unit_test::description(
                         "in free flight under gravity the leapfrog positions are exact (constant "
                         "acceleration is integrated without truncation error): x(t) = x0 + v0 t - "
                         "g t^2 / 2 to round-off (1e-12 of the 1 m scale after 1000 steps).")) {
    Scene<3> scene;
    scene.gravity = Vec<3>(0, 0, -9.81);
    Material grain;
    grain.normal_stiffness = 1e5;
    scene.materials = {grain};
    scene.particles.add(Vec<3>(0, 0, 1.0), Vec<3>(0.3, 0, 2.0), 0.01, 1e-3);
    SolverOptions o;
    o.dt = 1e-3;
    using Model = ContactModel<normal::Hooke, damping::None>;
    Solver<3, Model> solver(scene, Model{}, o);
    for (int n = 0; n < 1000; ++n)
        solver.step();
    const double t = solver.time();
    BOOST_TEST(
        within(scene.particles.position[0].z(), 1.0 + 2.0 * t - 0.5 * 9.81 * t * t, 0, 1e-12));
    BOOST_TEST(within(scene.particles.position[0].x(), 0.3 * t, 0, 1e-12));
}

BOOST_AUTO_TEST_CASE(
    equal_spheres_swap_velocities_and_conserve_momentum,
    *boost::unit_test::description(
        "a head-on elastic collision of two equal spheres conserves momentum to round-off and "
        "swaps their velocities (to the integrator's O(dt^2) accuracy, 1e-4 here).")) {
    Scene<3> scene;
    const double r = 0.005, m = 1.36e-3;
    // Both spheres G = 3e10 Pa, nu = 0.3: the pair takes these (the mean of equal values) and
    // R~ = hertz_radius_pfc(r, r).
    Material grain;
    grain.shear_modulus = 3e10;
    grain.poisson_ratio = 0.3;
    scene.materials = {grain};
    scene.particles.add(Vec<3>(-0.0051, 0, 0), Vec<3>(1.0, 0, 0), r, m);
    scene.particles.add(Vec<3>(0.0051, 0, 0), Vec<3>(-0.5, 0, 0), r, m);
    using Model = ContactModel<normal::Hertz, damping::None>;
    const double kH = hertz_stiffness_pfc(3e10, 0.3, hertz_radius_pfc(r, r));
    SolverOptions o;
    o.dt = 1e-8;
    Solver<3, Model> solver(scene, Model{}, o);
    bool touched = false, same_stiffness = true;
    for (int n = 0; n < 200000 && !(touched && solver.contacts().empty()); ++n) {
        solver.step();
        touched = touched || !solver.contacts().empty();
        for (const auto& c : solver.contacts())
            same_stiffness = same_stiffness && c.pair.normal.hertz_stiffness == kH;
    }
    BOOST_TEST(touched);
    BOOST_TEST(same_stiffness); // the contact's k_H is the one above
    const auto& v = scene.particles.velocity;
    BOOST_TEST(within(m * (v[0].x() + v[1].x()), m * 0.5, 1e-13));
    BOOST_TEST(within(v[0].x(), -0.5, 1e-4));
    BOOST_TEST(within(v[1].x(), 1.0, 1e-4));
}

BOOST_AUTO_TEST_CASE(
    fixed_particles_do_not_move,
    *boost::unit_test::description(
        "fixed particles are not integrated, and a fixed partner acts as infinite mass.")) {
    Scene<2> scene;
    scene.gravity = Vec<2>(0, -9.81);
    // One material for both discs: k = 2e6 N/m each, so the contact's series k is 1e6 N/m.
    Material grain;
    grain.normal_stiffness = 2e6;
    grain.damping_ratio = 0.2;
    scene.materials = {grain};
    scene.particles.add(Vec<2>(0, 0), Vec<2>(0, 0), 0.05, 10.0, true);
    scene.particles.add(Vec<2>(0, 0.0999), Vec<2>(0, -0.1), 0.05, 1.0);
    using Model = ContactModel<normal::Hooke, damping::Viscous>;
    SolverOptions o;
    o.dt = 1e-5;
    Solver<2, Model> solver(scene, Model{}, o);
    for (int n = 0; n < 100; ++n)
        solver.step();
    BOOST_TEST(scene.particles.position[0].norm() == 0.0);
    BOOST_TEST(solver.contacts().size() == 1u);
    BOOST_TEST(solver.contacts()[0].pair.effective_mass == 1.0);
    BOOST_TEST(solver.contacts()[0].pair.normal.stiffness == 1e6);
}

BOOST_AUTO_TEST_CASE(unstable_step_is_detected_with_step_and_contact,
                     *boost::unit_test::description(
                         "the guard stops a step above the contact's limit with the step, the "
                         "contact and the stable step; a non-positive dt is refused.")) {
    Scene<3> scene;
    const double k = 1.57e5, m = 1.36e-3, c = 2 * 0.3 * std::sqrt(k * m);
    // The sphere's k against a rigid plane is the contact's k; both sides zeta = 0.3.
    Material grain, plane;
    grain.normal_stiffness = k;
    grain.damping_ratio = plane.damping_ratio = 0.3;
    scene.materials = {grain, plane};
    scene.particles.add(Vec<3>(0, 0, 0.0049), Vec<3>(0, 0, -1.0), 0.005, m);
    scene.add_plane(Vec<3>::Zero(), Vec<3>::UnitZ(), Vec<3>::Zero(), 1);
    using Model = ContactModel<normal::Hooke, damping::Viscous>;
    SolverOptions o;
    o.dt = 1.01 * critical_time_step(k, c, m);
    try {
        Solver<3, Model> solver(scene, Model{}, o);
        solver.step();
        BOOST_FAIL("an unstable step was taken");
    } catch (const InstabilityError& e) {
        BOOST_TEST(e.particle == 0);
        BOOST_TEST(e.partner == 1); // wall 0 (the plane), numbered after the one particle
        BOOST_TEST(within(e.stable_dt, critical_time_step(k, c, m), 1e-12));
        BOOST_TEST(std::string(e.what()).find("stable limit") != std::string::npos);
    }
    o.dt = 0.0;
    BOOST_CHECK_THROW((Solver<3, Model>(scene, Model{}, o)), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(
    moving_wall_work_enters_the_energy_ledger,
    *boost::unit_test::description(
        "a wall moving into an elastic sphere does work that the ledger books as boundary work; "
        "the total balances to O(dt^2) (1e-6 of the work at dt = t_c/1000).")) {
    Scene<3> scene;
    const double r = 0.005, m = 1.36e-3, k = 1.57e5;
    Material grain, plane; // the plane rigid: the contact's k is the sphere's
    grain.normal_stiffness = k;
    scene.materials = {grain, plane};
    scene.particles.add(Vec<3>(0, 0, r + 1e-5), Vec<3>::Zero(), r, m);
    scene.add_plane(Vec<3>::Zero(), Vec<3>::UnitZ(), Vec<3>(0, 0, 0.5), 1);
    using Model = ContactModel<normal::Hooke, damping::None>;
    SolverOptions o;
    o.dt = M_PI * std::sqrt(m / k) / 1000;
    Solver<3, Model> solver(scene, Model{}, o);
    solver.step();
    const double e0 = solver.energy().total();
    for (int n = 0; n < 3000; ++n)
        solver.step();
    BOOST_TEST(solver.energy().boundary_work > 0.0);
    BOOST_TEST(std::abs(solver.energy().total() - e0) <= 1e-6 * solver.energy().boundary_work);
}
