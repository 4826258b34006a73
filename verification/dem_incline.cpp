// Verification: the frictional kernel (hooke / viscous / linear_history) against the rigid-body
// incline oracle (oracles/granular/incline_release.hpp): a sphere (3D) or disc (2D) released
// from rest on a plane inclined at theta rolls without slip, a = g sin(theta)/(1 + kappa),
// when tan(theta) <= mu (1 + kappa)/kappa, and slides otherwise, a = g (sin - mu cos). The
// incline is the plane z = 0 (2D: y = 0) with gravity tilted by theta.
//
// Error model (the bounds the checks use, from the parameters). The body starts at its static
// overlap delta_s = m g cos(theta)/k_n = 1e-6 r, so the normal contact starts in equilibrium
// (a dashpot, zeta = 0.3, takes up the rest); the leapfrog integrates uniform acceleration
// exactly, and the lever arm r - delta/2 changes kappa by only 1e-6. What remains is the shear
// spring (linear_history has no tangential dashpot):
//  - rolling: the spring is loaded at release from 0 to the rolling friction force
//    F_r = kappa/(1 + kappa) m g sin(theta) and then oscillates undamped about it, at the slip
//    rate amplitude u_a = F_r / sqrt(k_t m_t), m_t = m kappa/(1 + kappa) (energy: m_t u_a^2 =
//    F_r^2 / k_t). Friction takes v and R omega apart in the ratio kappa : 1, so |v - v_o| <=
//    u_a kappa/(1 + kappa) and R |omega - omega_o| <= u_a/(1 + kappa); the distance within
//    the spring's stretch F_r/k_t.
//  - sliding: the spring loads to mu N in t_s = sqrt(2 mu delta_s / tan(theta)) (the slip
//    accelerating at about g sin(theta) meanwhile), during which friction falls short of mu N
//    by at most mu N: |v - v_o| <= mu g cos(theta) t_s, R |omega - omega_o| <= that / kappa,
//    the distance within that times the run time.
// Each bound is taken with a margin of 1.25 (the second-order terms of the estimates).
#define BOOST_TEST_MODULE dem_incline
#include <boost/test/unit_test.hpp>

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "oracles/granular/incline_release.hpp"

#include <cmath>

using namespace demefg;

namespace {

using Model =
    dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous, dem::tangential::LinearHistory>;

struct Released {
    double distance, velocity, spin; ///< kernel at the comparison times
    oracle::InclineState at_position, at_velocity;
    oracle::InclineMotion motion;
    double distance_bound, velocity_bound, spin_bound; ///< from the error model [m, m/s, rad/s]
};

template <int D> Released release(double theta, double mu) {
    const double r = 0.005, density = 2650.0, g = 9.81, kappa = D == 3 ? 0.4 : 0.5;
    const double m = dem::particle_mass<D>(density, r);
    const double overlap = 1e-6 * r, k = m * g * std::cos(theta) / overlap;
    dem::Scene<D> scene;
    const Vec<D> up = Vec<D>::Unit(D - 1), down_slope = Vec<D>::Unit(0);
    scene.gravity = g * (std::sin(theta) * down_slope - std::cos(theta) * up);
    dem::Material grain, plane; // the plane rigid: the contact has the grain's k_n and k_t
    grain.normal_stiffness = k;
    grain.shear_stiffness = k;
    grain.friction = plane.friction = mu;
    grain.damping_ratio = plane.damping_ratio = 0.3;
    scene.materials = {grain, plane};
    scene.particles.add((r - overlap) * up, Vec<D>::Zero(), r, m);
    scene.add_plane(Vec<D>::Zero(), up, Vec<D>::Zero(), 1);
    dem::SolverOptions o;
    // 1/20 of the shear spring's period scale sqrt(m_t/k_t), m_t = m kappa/(1 + kappa).
    o.dt = 0.05 * std::sqrt(dem::tangential_mass_factor<D>() * m / k);
    dem::Solver<D, Model> solver(scene, Model{}, o);
    const double duration = 0.02; // [s]
    while (solver.time() < duration)
        solver.step();
    oracle::InclineRelease in;
    in.inertia_factor = kappa;
    in.radius = r;
    in.incline_angle = theta;
    in.friction = mu;
    in.gravity = g;
    Released out;
    out.distance = scene.particles.position[0].x();
    out.velocity = scene.particles.velocity[0].x(); // v^{N - 1/2}
    // The oracle's spin rolls the body down the slope: +omega_y (3D), -omega_z (2D).
    if constexpr (D == 3)
        out.spin = scene.particles.angular_velocity[0].y();
    else
        out.spin = -scene.particles.angular_velocity[0];
    out.at_position = oracle::incline_state(in, solver.time());
    out.at_velocity = oracle::incline_state(in, solver.time() - 0.5 * solver.dt());
    out.motion = oracle::incline_motion(in);
    const double margin = 1.25;
    if (out.motion.regime == oracle::InclineRegime::rolling) {
        const double rolling_force = kappa / (1 + kappa) * m * g * std::sin(theta);
        const double slip_rate = rolling_force / std::sqrt(k * m * kappa / (1 + kappa));
        out.velocity_bound = margin * slip_rate * kappa / (1 + kappa);
        out.spin_bound = margin * slip_rate / ((1 + kappa) * r);
        out.distance_bound = margin * rolling_force / k;
    } else {
        const double loading_time = std::sqrt(2 * mu * overlap / std::tan(theta));
        const double deficit = mu * g * std::cos(theta) * loading_time;
        out.velocity_bound = margin * deficit;
        out.spin_bound = margin * deficit / (kappa * r);
        out.distance_bound = margin * deficit * solver.time();
    }
    return out;
}

void check(const Released& k, oracle::InclineRegime regime) {
    BOOST_TEST_MESSAGE("x " << k.distance - k.at_position.distance << " (bound " << k.distance_bound
                            << ")  v " << k.velocity - k.at_velocity.velocity << " ("
                            << k.velocity_bound << ")  omega " << k.spin - k.at_velocity.spin
                            << " (" << k.spin_bound << ")");
    BOOST_TEST((k.motion.regime == regime));
    BOOST_TEST(std::abs(k.distance - k.at_position.distance) <= k.distance_bound);
    BOOST_TEST(std::abs(k.velocity - k.at_velocity.velocity) <= k.velocity_bound);
    BOOST_TEST(std::abs(k.spin - k.at_velocity.spin) <= k.spin_bound);
    // and the bounds are small against the motion itself
    BOOST_TEST(k.velocity_bound <= 1e-3 * k.at_velocity.velocity);
}

} // namespace

BOOST_AUTO_TEST_CASE(
    a_sphere_rolls_down_a_gentle_incline_and_slides_down_a_steep_one,
    *boost::unit_test::description(
        "3D: a sphere released on a 20 degree incline with mu = 0.5 (tan theta < 3.5 mu) rolls "
        "without slip at a = 5/7 g sin theta; on 30 degrees with mu = 0.1 it slides at g (sin - "
        "mu cos) and spins up at mu g cos/(kappa R): distance, velocity and spin after 0.02 s "
        "within the shear spring's bounds of the rigid-body oracle (error model in the file; "
        "below 1e-3 of the motion).")) {
    check(release<3>(20.0 * M_PI / 180.0, 0.5), oracle::InclineRegime::rolling);
    check(release<3>(30.0 * M_PI / 180.0, 0.1), oracle::InclineRegime::sliding);
}

BOOST_AUTO_TEST_CASE(
    a_disc_rolls_down_a_gentle_incline_and_slides_down_a_steep_one,
    *boost::unit_test::description(
        "2D: a disc on 20 degrees with mu = 0.5 (tan theta < 3 mu) rolls at a = 2/3 g sin "
        "theta; on 30 degrees with mu = 0.1 it slides: within the same bounds of the oracle.")) {
    check(release<2>(20.0 * M_PI / 180.0, 0.5), oracle::InclineRegime::rolling);
    check(release<2>(30.0 * M_PI / 180.0, 0.1), oracle::InclineRegime::sliding);
}
