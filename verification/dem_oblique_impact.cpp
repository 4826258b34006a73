// Verification: the frictional kernel (hooke + linear_history, spins) against the oblique
// one-contact ODE of the same law (oracles/contact/oblique_contact_ode.hpp, CVODE at rtol
// 1e-11 with the stick/slip switches as roots, the lever arm R - delta/2 the kernel uses).
// A sphere (3D) or disc (2D) strikes a rigid wall with normal speed V and tangential speed
// v_t: at v_t = 0.5 V with mu = 0.3 the contact sticks, slips and sticks again (k_t/k_n =
// 2/7); at v_t = 3 V it slides throughout. Compared after separation, where the motion is
// free flight (no gravity) and so constant: the normal restitution, the tangential velocity
// and the spin (R omega), each as an error relative to the incident speed. The kernel's
// error comes from the leapfrog and the events inside a step (touch, separation, switches),
// so it falls with dt at an observed order; asserted: a least-squares slope over dt =
// T_c/50 ... T_c/800 of at least 0.8 (first order at the least, the order of a scheme whose
// force has kinks inside steps), and the finest error below 1e-3 V.
#define BOOST_TEST_MODULE dem_oblique_impact
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "oracles/contact/oblique_contact_ode.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

using namespace demefg;

namespace {

using Model =
    dem::ContactModel<dem::normal::Hooke, dem::damping::None, dem::tangential::LinearHistory>;

constexpr double radius = 5e-3, density = 2600.0, speed = 2.5; // R [m], [kg/m^3], V [m/s]
constexpr double friction = 0.3;                               // [-]
constexpr double stiffness_ratio = 2.0 / 7.0;                  // k_t / k_n

struct Rebound {
    double restitution, tangential_velocity, spin; ///< e, v_t' [m/s], omega' (oracle sense)
};

template <int D> double body_mass() {
    return dem::particle_mass<D>(density, radius);
}

/// k_n [N/m] (2D: per thickness): 1e5 N/m for the sphere, scaled with the mass for the disc,
/// so both have the same contact duration and peak overlap (delta_max/R = 0.058).
template <int D> double normal_stiffness() {
    return 1e5 * body_mass<D>() / body_mass<3>();
}

template <int D> Rebound oracle_rebound(double v_t) {
    oracle::ObliqueContactInput in;
    in.normal.spring = oracle::OdeSpring::linear;
    in.normal.stiffness = normal_stiffness<D>();
    in.normal.dashpot = oracle::OdeDashpot::none;
    in.normal.mass = body_mass<D>();
    in.normal.impact_speed = speed;
    in.normal.relative_tolerance = 1e-11;
    in.tangential = oracle::TangentialSpring::linear_history;
    in.tangential_stiffness = stiffness_ratio * normal_stiffness<D>();
    in.friction = friction;
    in.radius = radius;
    in.inertia_factor = D == 3 ? 0.4 : 0.5;
    in.tangential_velocity = v_t;
    in.lever_arm = oracle::LeverArm::mid_overlap;
    const auto r = oracle::solve_oblique_contact_ode(in);
    return {r.restitution_coefficient, r.tangential_velocity, r.spin};
}

/// The kernel's rebound at dt = T_c / steps_per_contact, the touch at phase 1/2 of a step.
template <int D> Rebound kernel_rebound(double v_t, double steps_per_contact) {
    const double m = body_mass<D>();
    const double dt = M_PI * std::sqrt(m / normal_stiffness<D>()) / steps_per_contact;
    dem::Scene<D> scene;
    dem::Material body, wall;
    body.normal_stiffness = normal_stiffness<D>();
    body.shear_stiffness = stiffness_ratio * normal_stiffness<D>();
    body.friction = wall.friction = friction;
    scene.materials = {body, wall};
    const Vec<D> up = Vec<D>::Unit(D - 1), along = Vec<D>::Unit(0);
    scene.particles.add((radius + 3.5 * dt * speed) * up, v_t * along - speed * up, radius, m);
    scene.add_plane(Vec<D>::Zero(), up, Vec<D>::Zero(), 1);
    dem::SolverOptions o;
    o.dt = dt;
    dem::Solver<D, Model> solver(scene, Model{}, o);
    bool touched = false;
    for (long n = 0; n < long(20 * steps_per_contact); ++n) {
        solver.step();
        touched = touched || !solver.contacts().empty();
        if (touched && solver.contacts().empty()) break;
    }
    BOOST_REQUIRE(touched && solver.contacts().empty());
    const auto& p = scene.particles;
    Rebound r;
    r.restitution = p.velocity[0].dot(up) / speed;
    r.tangential_velocity = p.velocity[0].dot(along);
    if constexpr (D == 3)
        r.spin = p.angular_velocity[0].y(); // about n x t = z x x = +y
    else
        r.spin = -p.angular_velocity[0]; // about n x t = y x x = -z
    return r;
}

/// Least-squares slope of log(error) against log(dt).
double observed_order(const std::vector<double>& dt, const std::vector<double>& error) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(dt.size());
    for (std::size_t i = 0; i < dt.size(); ++i) {
        const double x = std::log(dt[i]), y = std::log(error[i]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

template <int D> void converges(double v_t) {
    const Rebound exact = oracle_rebound<D>(v_t);
    std::vector<double> dt, e_err, v_err, w_err;
    for (double steps : {50.0, 100.0, 200.0, 400.0, 800.0}) {
        const Rebound k = kernel_rebound<D>(v_t, steps);
        dt.push_back(1.0 / steps);
        e_err.push_back(std::abs(k.restitution - exact.restitution));
        v_err.push_back(std::abs(k.tangential_velocity - exact.tangential_velocity) / speed);
        w_err.push_back(std::abs(k.spin - exact.spin) * radius / speed);
        BOOST_TEST_MESSAGE(D << "D v_t/V " << v_t / speed << " T_c/dt " << steps << ": e "
                             << e_err.back() << ", v_t' " << v_err.back() << ", R omega' "
                             << w_err.back());
    }
    for (const auto* err : {&e_err, &v_err, &w_err}) {
        const double order = observed_order(dt, *err);
        BOOST_TEST_MESSAGE("  observed order " << order);
        BOOST_TEST(order >= 0.8);
        BOOST_TEST(err->back() <= 1e-3);
    }
}

} // namespace

BOOST_AUTO_TEST_CASE(
    a_sphere_struck_obliquely_converges_to_the_contact_ode,
    *boost::unit_test::description(
        "3D, hooke + linear_history with spin: normal restitution, tangential rebound velocity "
        "and rebound spin converge to the oblique contact ODE of the same law at observed order "
        ">= 0.8 over dt = T_c/50 ... T_c/800, in stick-slip (v_t = 0.5 V) and gross sliding (v_t "
        "= 3 V), the finest within 1e-3 of V.")) {
    converges<3>(0.5 * speed);
    converges<3>(3.0 * speed);
}

BOOST_AUTO_TEST_CASE(
    a_disc_struck_obliquely_converges_to_the_contact_ode,
    *boost::unit_test::description(
        "2D, the same for a disc (kappa = 1/2, spin about the out-of-plane axis).")) {
    converges<2>(0.5 * speed);
    converges<2>(3.0 * speed);
}
