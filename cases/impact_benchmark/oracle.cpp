// The references of one benchmark impact: the contact ODE of the paper's Hertz-Mindlin law on
// the reduced one-body problem (the derivation is in the case card), mapped back to the two
// bodies by the impulses; and the rigid-body impulse map. Neither reads the kernel.
#include "cases/impact_benchmark/case.hpp"
#include "cases/impact_benchmark/measures.hpp"

#include "cases/framework/study.hpp"

#include "oracles/contact/contact_ode.hpp"
#include "oracles/contact/oblique_contact_ode.hpp"
#include "oracles/granular/rigid_impact.hpp"

#include <chrono>

namespace demefg::cases {

namespace {

constexpr double oracle_relative_tolerance = 1e-11;
constexpr double solid_sphere_kappa = 0.4;

oracle::ContactOdeInput normal_law(const ImpactBenchmarkSetup& s) {
    oracle::ContactOdeInput in;
    in.spring = oracle::OdeSpring::hertz;
    in.stiffness = s.hertz_stiffness; // the paper's (4/3) E* sqrt(R*)
    in.dashpot = s.damping_ratio > 0.0 ? oracle::OdeDashpot::viscous : oracle::OdeDashpot::none;
    in.damping = s.damping_ratio;
    in.dashpot_stiffness = oracle::OdeDashpotStiffness::tangent;
    in.tension = oracle::OdeTension::full;
    in.mass = s.effective_mass;
    in.impact_speed = s.approach_speed;
    in.relative_tolerance = oracle_relative_tolerance;
    return in;
}

} // namespace

ImpactBenchmarkMeasurement run_impact_benchmark_oracle(const ImpactBenchmarkSetup& s) {
    const auto t0 = std::chrono::steady_clock::now();
    ImpactBenchmarkMeasurement m;
    if (s.test <= 3) {
        const auto r = oracle::solve_contact_ode(normal_law(s));
        m.restitution = r.restitution_coefficient;
        m.contact_duration = r.contact_duration;
        m.max_overlap = r.max_overlap;
        m.max_normal_force = r.max_normal_force;
        m.wall_seconds = seconds_since(t0);
        return m;
    }
    oracle::ObliqueContactInput in;
    in.normal = normal_law(s);
    in.normal.end_variable = oracle::OdeEndVariable::time;
    in.tangential = oracle::TangentialSpring::mindlin;
    in.tangential_stiffness = s.mindlin_stiffness; // the paper's 8 G* sqrt(R*)
    in.friction = s.friction;
    in.radius = s.first.radius;
    in.inertia_factor = s.effective_inertia_factor;
    const double R1 = s.first.radius, R2 = s.on_wall ? 0.0 : s.second.radius;
    // The reduced body: relative centre velocity, and the spin that gives the same slip.
    const double v_t = s.first.tangential_velocity - s.second.tangential_velocity;
    const double spin_r = (R1 * s.first.spin + R2 * s.second.spin) / R1;
    in.tangential_velocity = v_t;
    in.spin = spin_r;
    in.lever_arm = oracle::LeverArm::mid_overlap;
    const auto r = oracle::solve_oblique_contact_ode(in);
    m.restitution = r.restitution_coefficient;
    m.contact_duration = r.contact_duration;
    m.gross_sliding = r.initial_regime == oracle::ContactRegime::slip && r.switches.empty();
    // Back to the bodies: J = m* Delta v_t on body 1, -J on body 2; the spins in the ratio of
    // the case card.
    const double J = r.tangential_impulse, d_spin = r.spin - spin_r;
    const double k_star_m_star = s.effective_inertia_factor * s.effective_mass;
    const double v1 = s.first.tangential_velocity + J / s.first.mass;
    const double w1 = s.first.spin + k_star_m_star / (solid_sphere_kappa * s.first.mass) * d_spin;
    double v2 = 0.0, w2 = 0.0;
    if (!s.on_wall) {
        v2 = s.second.tangential_velocity - J / s.second.mass;
        w2 =
            s.second.spin + k_star_m_star * R1 / (solid_sphere_kappa * s.second.mass * R2) * d_spin;
    }
    fill_tangential_measures(s, m, v1, w1, v2, w2);
    m.wall_seconds = seconds_since(t0);
    return m;
}

ImpactBenchmarkMeasurement run_impact_benchmark_rigid(const ImpactBenchmarkSetup& s) {
    const auto t0 = std::chrono::steady_clock::now();
    auto particle = [](const ImpactBody& b) {
        oracle::ImpactParticle q;
        q.mass = b.mass;
        q.radius = b.radius;
        q.inertia_factor = solid_sphere_kappa;
        q.velocity = Eigen::Vector3d(b.tangential_velocity, 0.0, b.normal_velocity);
        q.spin = Eigen::Vector3d(0.0, b.spin, 0.0);
        return q;
    };
    const oracle::ImpactLaw law{s.restitution, s.friction};
    const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    ImpactBenchmarkMeasurement m;
    m.restitution = s.restitution;
    if (s.on_wall) {
        const auto r = oracle::wall_impact(particle(s.first), n, law);
        fill_tangential_measures(s, m, r.velocity.x(), r.spin.y(), 0.0, 0.0);
    } else {
        const auto r = oracle::pair_impact(particle(s.first), particle(s.second), n, law);
        fill_tangential_measures(s, m, r.first_velocity.x(), r.first_spin.y(),
                                 r.second_velocity.x(), r.second_spin.y());
    }
    m.wall_seconds = seconds_since(t0);
    return m;
}

} // namespace demefg::cases
