// Verification: the rolling-resistance sub-model `epsd` (Ai et al. 2011, model C) against the
// rigid-body oracle of a sphere (disc) rolling to rest on a horizontal plane under the fully
// mobilised torque mu_r R m g (oracles/granular/rolling_resistance.hpp): deceleration
// mu_r g/(1 + kappa), time v0/|a| and distance v0^2/(2|a|) to rest.
//
// Error model (bounds from the parameters, with a margin of 1.25). The body starts rolling at
// v0 on its static overlap delta_s = 1e-6 R, so the normal contact is in equilibrium.
//  - Elastic phase: the rolling spring builds up to the limit over the rotation theta_m =
//    delta_s/(2.25 mu_r R) (k_r = 2.25 k_n mu_r^2 R^2): a delay of theta_m/omega0 in time, a
//    travel of R theta_m in distance, both below 1e-6 of the stop.
//  - The shear spring (no tangential dashpot) carries the friction the rolling deceleration
//    demands, F = mu_r m g/(1 + kappa), and oscillates about it at slip-rate amplitude u_a =
//    F/sqrt(k_t m_t); R omega carries u_a/(1 + kappa) of it, so the spin's zero crossing (the
//    stop) moves by up to u_a/((1 + kappa)|a|) in time, the centre near rest by u_a times that.
//  - The stop is read at the step where omega changes sign: dt.
#define BOOST_TEST_MODULE dem_rolling_resistance
#include <boost/test/unit_test.hpp>

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "oracles/granular/rolling_resistance.hpp"

#include <cmath>

using namespace demefg;

namespace {

using Model = dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous,
                                dem::tangential::LinearHistory, dem::rolling::Epsd>;

template <int D> void rolls_to_rest(double rolling_friction) {
    const double r = 0.005, density = 2650.0, g = 9.81, kappa = D == 3 ? 0.4 : 0.5;
    const double mu = 0.5, v0 = 0.1;
    const double m = dem::particle_mass<D>(density, r);
    const double overlap = 1e-6 * r, k = m * g / overlap;
    dem::Scene<D> scene;
    const Vec<D> up = Vec<D>::Unit(D - 1), along = Vec<D>::Unit(0);
    scene.gravity = -g * up;
    dem::Material grain, plane; // the plane rigid
    grain.normal_stiffness = grain.shear_stiffness = k;
    grain.friction = plane.friction = mu;
    grain.rolling_friction = plane.rolling_friction = rolling_friction;
    grain.rolling_damping = plane.rolling_damping = 0.3;
    grain.damping_ratio = plane.damping_ratio = 0.3;
    scene.materials = {grain, plane};
    scene.particles.add((r - overlap) * up, v0 * along, r, m);
    // Rolling in +x: omega_y = v0/r (3D), omega_z = -v0/r (2D).
    if constexpr (D == 3)
        scene.particles.angular_velocity[0] = Vec<3>(0, v0 / r, 0);
    else
        scene.particles.angular_velocity[0] = -v0 / r;
    scene.add_plane(Vec<D>::Zero(), up, Vec<D>::Zero(), 1);
    dem::SolverOptions o;
    o.dt = 0.05 * std::sqrt(dem::tangential_mass_factor<D>() * m / k);
    dem::Solver<D, Model> solver(scene, Model{}, o);
    auto spin = [&] {
        if constexpr (D == 3)
            return scene.particles.angular_velocity[0].y();
        else
            return -scene.particles.angular_velocity[0];
    };
    oracle::RollingResistanceRun run;
    run.inertia_factor = kappa;
    run.radius = r;
    run.rolling_radius = r;
    run.rolling_friction = rolling_friction;
    run.friction = mu;
    run.initial_speed = v0;
    run.gravity = g;
    const auto stop = oracle::rolling_resistance_stop(run);
    double stop_time = -1, stop_distance = 0;
    bool mobilised = false;
    solver.step();
    const double energy_0 = solver.energy().total();
    while (solver.time() < 2.0 * stop.stop_time) {
        solver.step();
        mobilised =
            mobilised || (!solver.contacts().empty() && solver.contacts()[0].rolling.mobilised);
        if (spin() <= 0.0) { // omega^{n+1/2} crossed zero: the stop, at t_n + dt/2
            stop_time = solver.time() - 0.5 * solver.dt();
            stop_distance = scene.particles.position[0].x();
            break;
        }
    }
    BOOST_TEST(mobilised);
    BOOST_REQUIRE(stop_time > 0.0);
    const double margin = 1.25;
    const double theta_m = overlap / (2.25 * rolling_friction * r);
    const double friction_force = rolling_friction * m * g / (1 + kappa);
    const double slip_rate = friction_force / std::sqrt(k * m * kappa / (1 + kappa));
    const double time_bound =
        margin * (theta_m * r / v0 + slip_rate / ((1 + kappa) * stop.deceleration) + o.dt);
    const double distance_bound = margin * (r * theta_m + slip_rate * time_bound + v0 * o.dt);
    BOOST_TEST_MESSAGE(D << "D mu_r " << rolling_friction << ": stop at " << stop_time << " s ("
                         << stop.stop_time << "; bound " << time_bound << "), " << stop_distance
                         << " m (" << stop.stop_distance << "; bound " << distance_bound << ")");
    BOOST_TEST(std::abs(stop_time - stop.stop_time) <= time_bound);
    BOOST_TEST(std::abs(stop_distance - stop.stop_distance) <= distance_bound);
    BOOST_TEST(time_bound <= 1e-3 * stop.stop_time); // the bounds are tight against the motion
    // The ledger closes: rolling dissipation took the kinetic energy (to the shear spring's
    // oscillation and the integrator's error).
    const auto& e = solver.energy();
    const double k0 = 0.5 * (1 + kappa) * m * v0 * v0;
    BOOST_TEST_MESSAGE("  rolling dissipation " << e.rolling / k0 << " of K0, ledger drift "
                                                << (e.total() - energy_0) / k0);
    BOOST_TEST(e.rolling > 0.9 * k0);
    // The ledger is second order in dt (dem_contact_model); 1e-6 is far above its drift here.
    BOOST_TEST(std::abs(e.total() - energy_0) <= 1e-6 * k0);
}

} // namespace

BOOST_AUTO_TEST_CASE(
    a_sphere_rolls_to_rest_under_the_mobilised_rolling_torque,
    *boost::unit_test::description(
        "3D, hooke + linear_history + epsd (Ai et al. model C): a sphere rolling at 0.1 m/s with "
        "mu_r = 0.1 and 0.05 stops at the time and distance of the rigid-body oracle within the "
        "bounds of the elastic phase and the shear spring (file header; below 1e-3 of the "
        "stop); the rolling torque dissipates the kinetic energy and the ledger balances to 1e-6 "
        "of it.")) {
    rolls_to_rest<3>(0.1);
    rolls_to_rest<3>(0.05);
}

BOOST_AUTO_TEST_CASE(a_disc_rolls_to_rest_under_the_mobilised_rolling_torque,
                     *boost::unit_test::description("2D, the same for a disc.")) {
    rolls_to_rest<2>(0.1);
    rolls_to_rest<2>(0.05);
}
