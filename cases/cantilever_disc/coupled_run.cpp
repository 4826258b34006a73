// The coupled run of case `cantilever-disc` (case.cpp has the case card): the EFG cantilever
// of case cantilever-efg (its BeamModel, clamped at x = 0), the disc as a DEM particle, the
// beam's top edge and free end as the EFG wall (core/coupling), stepped by the staggered
// scheme (coupling/staggered_step.hpp).
#include "cases/cantilever_disc/case.hpp"

#include "cases/cantilever_efg/model.hpp"
#include "cases/framework/progress.hpp"
#include "coupling/efg_wall.hpp"
#include "coupling/interface_stability.hpp"
#include "coupling/staggered_step.hpp"
#include "dem/scene.hpp"
#include "dem/solver.hpp"
#include "efg/field.hpp"
#include "efg/newmark.hpp"
#include "efg/static_solver.hpp"

#include <chrono>
#include <cmath>

namespace demefg::cases {

namespace {

using Vec2 = Eigen::Vector2d;

/// The boundary chain the disc can touch: the top edge's nodes from the root to the free end,
/// then the free end's nodes downward (the upper right corner is its convex vertex).
std::vector<int> boundary_chain(const CantileverEfgParameters& b) {
    std::vector<int> chain;
    const int top = b.nodes_y - 1;
    for (int i = 0; i < b.nodes_x; ++i)
        chain.push_back(i + top * b.nodes_x);
    for (int j = top - 1; j >= 0; --j)
        chain.push_back(b.nodes_x - 1 + j * b.nodes_x);
    return chain;
}

/// The stress profiles and deflection line at one step (CantileverDiscMeasurement::snapshot_*),
/// relative to the start u0, against Euler-Bernoulli's static beam under the load P [N] at the
/// tip: sigma_xx = P (L - x) y / I (eq. 6.63), w = P x^2 (3 L - x) / (6 E I) (eq. 6.64).
void snapshot(CantileverDiscMeasurement& out, const efg_study::BeamModel& m,
              const Eigen::VectorXd& u, const Eigen::VectorXd& u0, double t, double load) {
    const auto& b = m.parameters;
    const double I = b.thickness * b.depth * b.depth * b.depth / 12.0;
    const Eigen::VectorXd du = u - u0;
    out.snapshot_time = t;
    out.snapshot_load = load;
    out.stress.name = "cantilever_disc_stress";
    out.stress.columns = {"x", "y", "sigma_xx", "euler_bernoulli_sigma_xx"};
    for (double x : {0.3 * b.length, 0.5 * b.length})
        for (int k = 0; k <= 20; ++k) {
            const double y = -0.5 * b.depth + b.depth * k / 20.0;
            const double sigma = efg::stress_at(m.mls, du, m.elasticity, Vec2(x, y))(0);
            out.stress.add_row({x, y, sigma, load * (b.length - x) * y / I});
        }
    out.deflection_line.name = "cantilever_disc_deflection_line";
    out.deflection_line.columns = {"x", "deflection", "euler_bernoulli_deflection"};
    const double L = b.length;
    for (int k = 0; k <= 20; ++k) {
        const double x = L * k / 20.0;
        out.deflection_line.add_row({x, -efg::displacement_at(m.mls, du, Vec2(x, 0.0)).y(),
                                     load * x * x * (3.0 * L - x) / (6.0 * b.youngs_modulus * I)});
    }
}

template <class Model>
CantileverDiscMeasurement run(const CantileverDiscSetup& s, const Model& model) {
    const auto start = std::chrono::steady_clock::now();
    // The setup prints nothing: a refusal of the EFG step (below) must be the run's only
    // line on stderr, and the node caps (80 x 16) keep the setup near a second.
    const efg_study::ClampedBeam beam(s.beam);
    const efg_study::BeamModel& m = beam.model;
    const double L = s.beam.length, half_depth = 0.5 * s.beam.depth;

    // The body: the beam's weight, and its rest state under it (or the unloaded beam).
    Eigen::VectorXd external = Eigen::VectorXd::Zero(m.stiffness.rows());
    if (s.beam_gravity)
        external = efg::body_force_vector(
            m.mls, m.cells, [&](const Vec2&) { return Vec2(0.0, -s.beam.density * s.gravity); },
            s.beam.thickness);
    external += m.force; // the root's prescribed (zero) displacement: zero
    const Eigen::VectorXd u0 =
        efg::StaticSolver(m.stiffness, "cantilever-disc: the beam's stiffness").solve(external);
    const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(u0.size());
    efg::NewmarkParameters np;
    np.gamma = s.newmark_gamma;
    np.beta = s.newmark_beta;
    np.time_step = s.efg_time_step;
    const efg::SparseMatrix no_damping; // undamped; the integrator keeps a pointer to it
    efg::NewmarkIntegrator newmark(beam.mass, no_damping, m.stiffness, np);

    // The boundary and its wall.
    const std::vector<int> chain = boundary_chain(s.beam);
    std::vector<Vec2> points;
    for (int node : chain)
        points.push_back(m.nodes.position(node));
    const coupling::EfgBoundary boundary(m.mls, points, chain);
    CantileverDiscMeasurement out;
    const double k_contact = std::max(s.normal_stiffness, s.friction > 0 ? s.shear_stiffness : 0.0);
    const auto stability = coupling::interface_stability(boundary, beam.mass, k_contact,
                                                         s.disc_mass(), s.newmark_gamma);
    out.interface_stable_step = stability.stable_step;
    if (s.check_interface_stability && !(s.efg_time_step < stability.stable_step))
        throw UsageError("parameter efg_time_step = " + format_number(s.efg_time_step) +
                         " s is outside (0, " + format_number(stability.stable_step) +
                         "): the coupled contact's stable step sqrt(2 / gamma) / sqrt(k (1/m_disc "
                         "+ g)), g = " +
                         format_number(stability.inverse_mass) +
                         " 1/kg the body's point inverse mass at boundary point " +
                         std::to_string(stability.point));

    dem::Scene<2> scene;
    scene.gravity = Vec2(0.0, -s.gravity);
    scene.thickness = s.disc_thickness;
    dem::Material disc_material;
    disc_material.normal_stiffness = s.normal_stiffness;
    disc_material.shear_stiffness = s.shear_stiffness;
    disc_material.friction = s.friction;
    dem::Material beam_material; // rigid springs: the contact takes the disc's k_n, k_s
    beam_material.friction = s.friction;
    scene.materials = {disc_material, beam_material};
    auto& wall = scene.add_wall(
        coupling::EfgBoundaryWall(boundary, coupling::contact_velocity_rule(s.contact_velocity)));
    wall.material = 1;
    wall.set_state(u0, v0);
    const std::size_t corner = std::size_t(s.beam.nodes_x - 1);
    const Vec2 corner0 = wall.vertices()[corner];
    // Released at rest touching the (deformed) beam with its centroid start_inset inside the
    // end (thesis §6.4.1.1: "1e-3 mm"): at the corner's height plus r, lowered until its
    // distance to the wall is r (the distance falls 1:1 with the height over a top whose
    // slope is small; the corner or the top segment under it, whichever is nearer).
    const double r = s.disc_radius;
    Vec2 centre0 = corner0 + Vec2(-s.start_inset, r);
    for (int k = 0; k < 100; ++k) {
        const double gap = wall.distance(centre0) - r;
        centre0.y() -= gap;
        if (std::abs(gap) <= 1e-15 * r) break;
    }
    scene.particles.add(centre0, Vec2::Zero(), r, s.disc_mass(), false, 0);

    dem::SolverOptions o;
    o.dt = s.efg_time_step / s.substeps;
    dem::Solver<2, Model> solver(scene, model, o);
    coupling::StaggeredCoupling<Model> coupled(solver, 0, wall, newmark, external, s.substeps, u0,
                                               v0);

    const Vec2 axis(L, 0.0), top_corner(L, half_depth);
    const double tip0 = efg::displacement_at(m.mls, u0, axis).y();
    const double corner_y0 = efg::displacement_at(m.mls, u0, top_corner).y();
    const double weight = s.disc_weight();
    const double drift_tolerance = 4.0 * weight / s.normal_stiffness; // 2 x peak dynamic overlap
    out.history.name = "cantilever_disc_history";
    out.history.columns = {"time",      "tip_deflection", "end_deflection",
                           "disc_drop", "contact_force",  "disc_x_past_end"};
    auto energy = [&] {
        const auto& e = solver.energy();
        const auto& b = coupled.body_energy();
        return e.kinetic + e.rotational + e.potential + e.strain + e.tangential_strain + e.slip +
               b.kinetic + b.strain - b.external_work;
    };
    const long steps = std::lround(s.end_time / s.efg_time_step);
    double previous_force = 0.0, previous_time = 0.0, energy_first = 0.0;
    bool touched = false;
    Progress progress("cantilever-disc coupled run", double(steps), "EFG steps", 256);
    for (long n = 1; n <= steps; ++n) {
        progress.tick(double(n));
        coupled.step();
        const double t = coupled.time();
        const Eigen::VectorXd& u = newmark.displacement();
        const double tip = tip0 - efg::displacement_at(m.mls, u, axis).y();
        const double end = corner_y0 - efg::displacement_at(m.mls, u, top_corner).y();
        const Vec2& centre = scene.particles.position[0];
        const double drop = centre0.y() - centre.y();
        const double force = coupled.interface_resultant().norm();
        const double past = centre.x() - wall.vertices()[corner].x();
        out.history.add_row({t, tip, end, drop, force, past});
        if (n == 1) energy_first = energy();
        if (tip > out.tip_deflection_max) {
            out.tip_deflection_max = tip;
            out.time_of_max_deflection = t;
        }
        if (force > out.peak_contact_force) {
            out.peak_contact_force = force;
            out.time_of_peak = t;
        }
        if (!out.time_force_equals_weight && force >= weight) { // linear between the samples
            snapshot(out, m, u, u0, t, -coupled.interface_resultant().y());
            out.time_force_equals_weight = previous_time + (weight - previous_force) /
                                                               (force - previous_force) *
                                                               (t - previous_time);
        }
        if (!out.centroid_past_end_time && past > 0.0) out.centroid_past_end_time = t;
        if (force > 0.0) touched = true;
        if (touched && !out.separation_time && solver.contacts().empty()) out.separation_time = t;
        if (!out.fall_off_time && std::abs(drop - end) > drift_tolerance) out.fall_off_time = t;
        previous_force = force;
        previous_time = t;
    }
    out.energy_drift = (energy() - energy_first) / (weight * std::max(out.tip_deflection_max, r));
    out.interface_energy_error = coupled.interface_energy_error();
    out.algorithmic_loss = coupled.body_energy().algorithmic_loss;
    out.efg_steps = coupled.steps();
    out.dem_steps = solver.step_count();
    out.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

} // namespace

CantileverDiscMeasurement run_cantilever_disc(const CantileverDiscSetup& s) {
    using Frictionless = dem::ContactModel<dem::normal::Hooke, dem::damping::None>;
    using Frictional =
        dem::ContactModel<dem::normal::Hooke, dem::damping::None, dem::tangential::LinearHistory>;
    if (s.friction > 0.0) return run(s, Frictional{});
    return run(s, Frictionless{});
}

} // namespace demefg::cases
