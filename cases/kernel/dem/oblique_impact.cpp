#include "cases/kernel/dem/oblique_impact.hpp"

#include "cases/framework/study.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "oracles/contact/oblique_contact_ode.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace demefg::cases {

namespace {

using HookeModel =
    dem::ContactModel<dem::normal::Hooke, dem::damping::None, dem::tangential::LinearHistory>;
using HookeViscousModel =
    dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous, dem::tangential::LinearHistory>;
using MindlinModel =
    dem::ContactModel<dem::normal::Hertz, dem::damping::None, dem::tangential::MindlinForce>;
using MindlinViscousModel =
    dem::ContactModel<dem::normal::Hertz, dem::damping::Viscous, dem::tangential::MindlinForce>;

constexpr double density = 2600.0;            // [kg/m^3]
constexpr double stiffness_ratio = 2.0 / 7.0; // k_t / k_n (hooke)
constexpr double shear_modulus = 5e7;         // G [Pa] of the sphere (hertz)
constexpr double poisson_ratio = 0.3;         // nu [-] (hertz)
constexpr double dashpot_ratio = 0.5;         // xgammat [-] of the dashpot laws

bool is_hertz(ObliqueLaw law) {
    return law == ObliqueLaw::hertz_mindlin || law == ObliqueLaw::hertz_viscous_mindlin_dashpot;
}
/// zeta of the normal dashpot, 0 for the undamped laws.
double damping_ratio(ObliqueLaw law) {
    if (law == ObliqueLaw::hooke_viscous_dashpot) return 0.2;
    if (law == ObliqueLaw::hertz_viscous_mindlin_dashpot) return 0.1;
    return 0.0;
}
double tangential_dashpot_ratio(ObliqueLaw law) {
    return damping_ratio(law) > 0.0 ? dashpot_ratio : 0.0;
}

template <int D> double body_mass() {
    return dem::particle_mass<D>(density, oblique_radius);
}
template <int D> double normal_stiffness() {
    return 1e5 * body_mass<D>() / body_mass<3>();
}
/// G scaled with the mass, so that k_H / m, and so delta_max, is that of the sphere.
template <int D> double body_shear_modulus() {
    return shear_modulus * body_mass<D>() / body_mass<3>();
}

/// The reference contact time T_c [s]: dt = T_c / steps_per_contact.
template <int D> double contact_time(ObliqueLaw law) {
    const double m = body_mass<D>();
    if (!is_hertz(law)) return M_PI * std::sqrt(m / normal_stiffness<D>());
    // PFC's k_H against a wall (R~ = R) as (4/3) E* sqrt(R*) with R* = R
    const double k_h =
        oracle::pfc_hertz_stiffness(body_shear_modulus<D>(), poisson_ratio, oblique_radius);
    return oracle::hertz_impact(0.75 * k_h / std::sqrt(oblique_radius), oblique_radius, m,
                                oblique_speed)
        .contact_duration;
}

template <int D> ObliqueRebound oracle_rebound(const ObliqueImpact& impact) {
    const auto t0 = std::chrono::steady_clock::now();
    const ObliqueLaw law = impact.law;
    oracle::ObliqueContactInput in;
    in.normal.mass = body_mass<D>();
    in.normal.impact_speed = oblique_speed;
    in.normal.relative_tolerance = 1e-11;
    if (is_hertz(law)) {
        in.normal.spring = oracle::OdeSpring::hertz;
        in.normal.stiffness =
            oracle::pfc_hertz_stiffness(body_shear_modulus<D>(), poisson_ratio, oblique_radius);
        in.tangential = oracle::TangentialSpring::mindlin;
        // PFC's convention against a wall (dem/material.hpp): G* = G/(2 (2 - nu)), R* = R/2
        in.tangential_stiffness = oracle::mindlin_stiffness_coefficient(
            body_shear_modulus<D>() / (2.0 * (2.0 - poisson_ratio)), 0.5 * oblique_radius);
    } else {
        in.normal.spring = oracle::OdeSpring::linear;
        in.normal.stiffness = normal_stiffness<D>();
        in.tangential = oracle::TangentialSpring::linear_history;
        in.tangential_stiffness = stiffness_ratio * normal_stiffness<D>();
    }
    if (damping_ratio(law) > 0.0) {
        in.normal.dashpot = oracle::OdeDashpot::viscous;
        in.normal.damping = damping_ratio(law);
    } else {
        in.normal.dashpot = oracle::OdeDashpot::none;
    }
    in.tangential_damping = tangential_dashpot_ratio(law);
    in.friction = oblique_friction;
    in.radius = oblique_radius;
    in.inertia_factor = D == 3 ? 0.4 : 0.5;
    in.tangential_velocity = impact.tangential_speed;
    in.lever_arm = oracle::LeverArm::mid_overlap;
    const auto r = oracle::solve_oblique_contact_ode(in);
    return {r.restitution_coefficient, r.tangential_velocity, r.spin, seconds_since(t0)};
}

template <int D, class Model>
ObliqueRebound kernel_rebound(const ObliqueImpact& impact, double steps_per_contact) {
    const auto t0 = std::chrono::steady_clock::now();
    const ObliqueLaw law = impact.law;
    const double m = body_mass<D>(), r = oblique_radius, V = oblique_speed;
    const double dt = contact_time<D>(law) / steps_per_contact;
    dem::Scene<D> scene;
    dem::Material body, wall; // the wall rigid: the contact has the body's stiffnesses
    if (is_hertz(law)) {
        body.shear_modulus = body_shear_modulus<D>();
        body.poisson_ratio = poisson_ratio;
    } else {
        body.normal_stiffness = normal_stiffness<D>();
        body.shear_stiffness = stiffness_ratio * normal_stiffness<D>();
    }
    body.friction = wall.friction = oblique_friction;
    // the pair takes the mean of the dashpot parameters: both sides carry them
    body.damping_ratio = wall.damping_ratio = damping_ratio(law);
    body.tangential_damping = wall.tangential_damping = tangential_dashpot_ratio(law);
    scene.materials = {body, wall};
    const Vec<D> up = Vec<D>::Unit(D - 1), along = Vec<D>::Unit(0);
    // The touch at t = 3.5 dt: phase 1/2 of a step for every dt.
    scene.particles.add((r + 3.5 * dt * V) * up, impact.tangential_speed * along - V * up, r, m);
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

template <int D> ObliqueRebound kernel_rebound(const ObliqueImpact& impact, double steps) {
    switch (impact.law) {
    case ObliqueLaw::hooke_viscous_dashpot:
        return kernel_rebound<D, HookeViscousModel>(impact, steps);
    case ObliqueLaw::hertz_mindlin:
        return kernel_rebound<D, MindlinModel>(impact, steps);
    case ObliqueLaw::hertz_viscous_mindlin_dashpot:
        return kernel_rebound<D, MindlinViscousModel>(impact, steps);
    case ObliqueLaw::hooke_linear_history:
        break;
    }
    return kernel_rebound<D, HookeModel>(impact, steps);
}

} // namespace

const char* oblique_law_name(ObliqueLaw law) {
    switch (law) {
    case ObliqueLaw::hooke_viscous_dashpot:
        return "hooke/viscous/linear_history, xgammat 0.5";
    case ObliqueLaw::hertz_mindlin:
        return "hertz/none/mindlin/force";
    case ObliqueLaw::hertz_viscous_mindlin_dashpot:
        return "hertz/viscous/mindlin/force, xgammat 0.5";
    case ObliqueLaw::hooke_linear_history:
        break;
    }
    return "hooke/none/linear_history";
}

ObliqueRebound oblique_rebound_oracle(const ObliqueImpact& impact) {
    return impact.dimension == 3 ? oracle_rebound<3>(impact) : oracle_rebound<2>(impact);
}

ObliqueRebound oblique_rebound_kernel(const ObliqueImpact& impact, double steps_per_contact) {
    return impact.dimension == 3 ? kernel_rebound<3>(impact, steps_per_contact)
                                 : kernel_rebound<2>(impact, steps_per_contact);
}

} // namespace demefg::cases
