// The kernel's run of one benchmark impact (core/dem): the scene from the set-up (the mapped
// material on both bodies, a rigid plane or the second sphere), the step loop to separation,
// and the measurement. The frame is the set-up's: n = +z from the partner into body 1, t = +x,
// spins about +y.
#include "cases/impact_benchmark/case.hpp"
#include "cases/impact_benchmark/measures.hpp"

#include "cases/framework/progress.hpp"
#include "cases/framework/study.hpp"

#include "dem/contact_model/dispatch.hpp"
#include "dem/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace demefg::cases {

namespace {

template <class Damping>
using ImpactModel = dem::ContactModel<dem::normal::Hertz, Damping, dem::tangential::MindlinForce>;
using ImpactModels =
    dem::ModelList<ImpactModel<dem::damping::None>, ImpactModel<dem::damping::Viscous>>;

/// The time at which the overlap, sampled at t_{n-1} and t_n = t_{n-1} + dt, crosses zero
/// (linear interpolation; exact at touch, where the approach is free flight).
double zero_crossing_time(double t_n, double dt, double before, double after) {
    return t_n - dt + dt * before / (before - after);
}

template <class Model>
ImpactBenchmarkMeasurement run(const ImpactBenchmarkSetup& s, const Model& model) {
    const auto t0 = std::chrono::steady_clock::now();
    const double dt = s.dt, R1 = s.first.radius, R2 = s.on_wall ? 0.0 : s.second.radius;
    dem::Scene<3> scene;
    dem::Material body, plane; // the plane rigid: the contact takes the body's constants
    body.shear_modulus = s.kernel_shear_modulus;
    body.poisson_ratio = s.kernel_poisson_ratio;
    body.friction = plane.friction = s.friction;
    // the pair takes the mean of the dashpot parameters: both sides carry them
    body.damping_ratio = plane.damping_ratio = s.damping_ratio;
    scene.materials = {body, plane};
    const Vec<3> n = Vec<3>::UnitZ(), t = Vec<3>::UnitX();
    // The touch at t = 3.5 dt: phase 1/2 of a step for every dt.
    const double gap = 3.5 * dt * s.approach_speed;
    auto velocity_of = [&](const ImpactBody& b) {
        return Vec<3>(b.normal_velocity * n + b.tangential_velocity * t);
    };
    scene.particles.add((R1 + R2 + gap) * n, velocity_of(s.first), R1, s.first.mass);
    scene.particles.angular_velocity[0] = Vec<3>(0, s.first.spin, 0);
    if (s.on_wall) {
        scene.add_plane(Vec<3>::Zero(), n, Vec<3>::Zero(), 1);
    } else {
        scene.particles.add(Vec<3>::Zero(), velocity_of(s.second), R2, s.second.mass);
        scene.particles.angular_velocity[1] = Vec<3>(0, s.second.spin, 0);
    }
    const auto& p = scene.particles;
    auto overlap = [&] {
        const double distance =
            s.on_wall ? p.position[0].dot(n) : (p.position[0] - p.position[1]).norm();
        return R1 + R2 - distance;
    };
    dem::SolverOptions o;
    o.dt = dt;
    o.track_energy = false;
    dem::Solver<3, Model> solver(scene, model, o);
    ImpactBenchmarkMeasurement m;
    m.max_overlap = 0.0;
    m.max_normal_force = 0.0;
    bool touched = false;
    double touch_time = 0, end_time = 0;
    const long step_limit = long(20.0 * s.contact_duration_elastic / dt) + 10;
    Progress progress("impact-benchmark kernel run", double(step_limit));
    for (;;) {
        progress.tick(double(solver.step_count()));
        if (solver.step_count() > step_limit)
            throw std::runtime_error(
                "impact-benchmark: the contact did not end within 20 elastic durations");
        const double before = overlap(); // level n
        solver.step();                   // forces at level n; v^{n+1/2}; x^{n+1}
        const double after = overlap();  // level n+1
        const bool in_contact = !solver.contacts().empty();
        if (in_contact) {
            m.max_overlap = std::max(*m.max_overlap, solver.contacts()[0].overlap);
            m.max_normal_force = std::max(*m.max_normal_force, solver.contacts()[0].force.total);
        }
        if (!touched && after > 0.0) {
            touched = true;
            touch_time = zero_crossing_time(solver.time(), dt, before, after);
        } else if (touched && after <= 0.0 && before > 0.0) {
            end_time = zero_crossing_time(solver.time(), dt, before, after);
        }
        if (touched && !in_contact && after <= 0.0) break;
    }
    // After separation the motion is free flight (no gravity): the half-step velocities are
    // the rebound velocities.
    const Vec<3> v1 = p.velocity[0];
    const Vec<3> v2 = s.on_wall ? Vec<3>::Zero() : Vec<3>(p.velocity[1]);
    const double w1 = p.angular_velocity[0].y();
    const double w2 = s.on_wall ? 0.0 : p.angular_velocity[1].y();
    m.restitution = (v1 - v2).dot(n) / s.approach_speed;
    m.contact_duration = end_time - touch_time;
    if (s.test >= 4) {
        fill_tangential_measures(s, m, v1.dot(t), w1, v2.dot(t), w2);
        m.max_overlap = m.max_normal_force = std::nullopt;
    }
    m.steps = solver.step_count();
    m.wall_seconds = seconds_since(t0);
    return m;
}

} // namespace

ImpactBenchmarkMeasurement run_impact_benchmark_dem(const ImpactBenchmarkSetup& s) {
    dem::ContactModelSpec spec;
    spec.normal = "hertz";
    spec.damping = s.damping_ratio > 0.0 ? "viscous" : "none";
    spec.tangential = "mindlin/force";
    return dem::with_contact_model<ImpactModels>(spec,
                                                 [&](const auto& model) { return run(s, model); });
}

} // namespace demefg::cases
