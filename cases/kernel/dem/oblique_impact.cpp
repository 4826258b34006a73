#include "cases/kernel/dem/oblique_impact.hpp"

#include "cases/framework/study.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "oracles/contact/oblique_contact_ode.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace demefg::cases {

namespace {

using Model =
    dem::ContactModel<dem::normal::Hooke, dem::damping::None, dem::tangential::LinearHistory>;

constexpr double density = 2600.0;            // [kg/m^3]
constexpr double stiffness_ratio = 2.0 / 7.0; // k_t / k_n

template <int D> double body_mass() {
    return dem::particle_mass<D>(density, oblique_radius);
}
template <int D> double normal_stiffness() {
    return 1e5 * body_mass<D>() / body_mass<3>();
}

template <int D> ObliqueRebound oracle_rebound(double v_t) {
    const auto t0 = std::chrono::steady_clock::now();
    oracle::ObliqueContactInput in;
    in.normal.spring = oracle::OdeSpring::linear;
    in.normal.stiffness = normal_stiffness<D>();
    in.normal.dashpot = oracle::OdeDashpot::none;
    in.normal.mass = body_mass<D>();
    in.normal.impact_speed = oblique_speed;
    in.normal.relative_tolerance = 1e-11;
    in.tangential = oracle::TangentialSpring::linear_history;
    in.tangential_stiffness = stiffness_ratio * normal_stiffness<D>();
    in.friction = oblique_friction;
    in.radius = oblique_radius;
    in.inertia_factor = D == 3 ? 0.4 : 0.5;
    in.tangential_velocity = v_t;
    in.lever_arm = oracle::LeverArm::mid_overlap;
    const auto r = oracle::solve_oblique_contact_ode(in);
    return {r.restitution_coefficient, r.tangential_velocity, r.spin, seconds_since(t0)};
}

template <int D> ObliqueRebound kernel_rebound(double v_t, double steps_per_contact) {
    const auto t0 = std::chrono::steady_clock::now();
    const double m = body_mass<D>(), r = oblique_radius, V = oblique_speed;
    const double dt = M_PI * std::sqrt(m / normal_stiffness<D>()) / steps_per_contact;
    dem::Scene<D> scene;
    dem::Material body, wall; // the wall rigid: the contact has the body's k_n, k_t
    body.normal_stiffness = normal_stiffness<D>();
    body.shear_stiffness = stiffness_ratio * normal_stiffness<D>();
    body.friction = wall.friction = oblique_friction;
    scene.materials = {body, wall};
    const Vec<D> up = Vec<D>::Unit(D - 1), along = Vec<D>::Unit(0);
    // The touch at t = 3.5 dt: phase 1/2 of a step for every dt.
    scene.particles.add((r + 3.5 * dt * V) * up, v_t * along - V * up, r, m);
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
    if (!touched || !solver.contacts().empty())
        throw std::logic_error("oblique impact: the contact did not end within 20 durations");
    // After separation the motion is free flight (no gravity): the half-step velocity is the
    // rebound velocity.
    const auto& p = scene.particles;
    ObliqueRebound out;
    out.restitution = p.velocity[0].dot(up) / V;
    out.tangential_velocity = p.velocity[0].dot(along);
    if constexpr (D == 3)
        out.spin = p.angular_velocity[0].y(); // about n x t = z x x = +y
    else
        out.spin = -p.angular_velocity[0]; // about n x t = y x x = -z
    out.wall_seconds = seconds_since(t0);
    return out;
}

} // namespace

ObliqueRebound oblique_rebound_oracle(const ObliqueImpact& impact) {
    return impact.dimension == 3 ? oracle_rebound<3>(impact.tangential_speed)
                                 : oracle_rebound<2>(impact.tangential_speed);
}

ObliqueRebound oblique_rebound_kernel(const ObliqueImpact& impact, double steps_per_contact) {
    return impact.dimension == 3 ? kernel_rebound<3>(impact.tangential_speed, steps_per_contact)
                                 : kernel_rebound<2>(impact.tangential_speed, steps_per_contact);
}

} // namespace demefg::cases
