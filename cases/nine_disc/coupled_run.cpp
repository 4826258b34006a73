// The deformable variant of case `nine-disc` (thesis §6.4.2, Fig. 6-12 to 6-18): the left
// wall replaced by the EFG plate (plate.hpp), its right edge the EFG wall the discs 1, 4, 7
// touch, stepped by the staggered scheme (coupling/staggered_step.hpp) with `substeps` DEM
// cycles per EFG step. The other three walls are the rigid planes of the rigid-wall run.
#include "cases/framework/progress.hpp"
#include "cases/framework/study.hpp"
#include "cases/nine_disc/case.hpp"
#include "cases/nine_disc/scene.hpp"

#include "coupling/efg_wall.hpp"
#include "coupling/interface_stability.hpp"
#include "coupling/staggered_step.hpp"
#include "dem/contact_model/dispatch.hpp"
#include "efg/field.hpp"
#include "efg/newmark.hpp"

#include <chrono>
#include <cmath>

namespace demefg::cases {

namespace {

using Vec2 = Eigen::Vector2d;

PlateSnapshot plate_snapshot(const NineDiscPlate& plate, const Eigen::VectorXd& u, int cycle) {
    PlateSnapshot snap;
    snap.cycle = cycle;
    const int n = plate.parameters.nodes_x * plate.parameters.nodes_y;
    for (int k = 1; k <= n; ++k) {
        const Vec2 x = plate.nodes.position(plate.node_of_thesis_number(k));
        snap.displacement_x.push_back(efg::displacement_at(plate.mls, u, x).x());
    }
    return snap;
}

template <class Model> NineDiscMeasurement run(const NineDiscSetup& s, const Model& model) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto& p = s.block;
    const NineDiscPlateSetup& ps = s.plate;
    const NineDiscPlate plate(ps.plate, s.layout.left, s.layout.bottom, s.layout.top);
    const double efg_step = p.time_step * ps.substeps;
    efg::NewmarkParameters np;
    np.gamma = ps.newmark_gamma;
    np.beta = ps.newmark_beta;
    np.time_step = efg_step;
    const efg::SparseMatrix no_damping; // undamped; the integrator keeps a pointer to it
    efg::NewmarkIntegrator newmark(plate.mass, no_damping, plate.stiffness, np);

    std::vector<Vec2> points;
    for (int node : plate.chain)
        points.push_back(plate.nodes.position(node));
    const coupling::EfgBoundary boundary(plate.mls, points, plate.chain);
    NineDiscMeasurement out;
    double m_min = std::numeric_limits<double>::infinity();
    for (double r : s.layout.radius)
        m_min = std::min(m_min, p.density * M_PI * r * r * p.thickness);
    // The wall contact's dashpot c = beta k (the walls' material carries the discs' beta).
    const double dashpot = s.damping == NineDiscDamping::contact_stiffness_proportional
                               ? p.damping_coefficient * p.normal_stiffness
                               : 0.0;
    const auto stability = coupling::interface_stability_at_step(
        boundary, plate.mass, plate.stiffness, p.normal_stiffness, dashpot, m_min, ps.newmark_gamma,
        ps.newmark_beta, efg_step);
    out.interface_stable_step = stability.stable_step;
    out.interface_inverse_mass = stability.inverse_mass;
    if (ps.check_interface_stability && !(efg_step < stability.stable_step))
        throw UsageError("parameters time_step x substeps = " + format_number(efg_step) +
                         " (the EFG step) is outside (0, " + format_number(stability.stable_step) +
                         "): the coupled contact's stable step sqrt(2 / gamma) (sqrt(c^2 + 4 k mu) "
                         "- c) / (2 k), "
                         "mu = 1 / (1/m_disc + g), g = " +
                         format_number(stability.inverse_mass) +
                         " the plate's point inverse mass in one Newmark step at its node " +
                         std::to_string(plate.chain[std::size_t(stability.point)]));

    dem::Scene<2> scene;
    coupling::EfgBoundaryWall* plate_wall = nullptr;
    const std::vector<dem::Wall<2>*> walls =
        build_nine_disc_scene(s, scene, [&](dem::Scene<2>& sc) -> dem::Wall<2>* {
            auto& w = sc.add_wall(coupling::EfgBoundaryWall(
                boundary, coupling::contact_velocity_rule(ps.contact_velocity)));
            w.material = 1;
            if (ps.supports_move) w.velocity = Vec2(s.test.wall_speed, 0.0);
            plate_wall = &w;
            return &w;
        });
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(plate.stiffness.rows());
    dem::Solver<2, Model> solver(scene, model, nine_disc_solver_options(s));
    // The constructor takes cycle 0 (forces at level 0, the walls to level 1).
    coupling::StaggeredCoupling<Model> coupled(solver, 0, *plate_wall, newmark, zero, ps.substeps,
                                               zero, zero);
    auto energy = [&] {
        const auto& b = coupled.body_energy();
        return solver.energy().total() + b.kinetic + b.strain - b.interface_work;
    };
    auto record = [&](int cycle) {
        record_contact_c(solver, cycle, out);
        out.disc4_vertical.push_back(scene.particles.position[3].y() - s.layout.centre[3].y());
    };
    // The plate at the EFG step that ends at or first after cycles 10 and 40, and at the end.
    std::vector<int> snapshot_cycles = {10, 40, p.final_cycle};
    record(0);
    const double energy_0 = energy();
    const int steps = p.final_cycle / ps.substeps;
    Progress progress("nine-disc coupled run", double(steps), "EFG steps");
    for (int n = 1; n <= steps; ++n) {
        progress.tick(double(n));
        coupled.step(
            [&](long cycle) {
                if (cycle == s.test.loading_cycles) // the walls stop
                    for (auto* w : walls)
                        w->velocity.setZero();
            },
            [&](long cycle) { record(int(cycle)); });
        const int cycle = n * ps.substeps;
        if (!snapshot_cycles.empty() && cycle >= snapshot_cycles.front()) {
            out.plate_snapshots.push_back(plate_snapshot(plate, newmark.displacement(), cycle));
            while (!snapshot_cycles.empty() && cycle >= snapshot_cycles.front())
                snapshot_cycles.erase(snapshot_cycles.begin());
        }
    }
    record_final_contacts(solver, out);
    const double boundary_work = solver.energy().boundary_work;
    out.ledger_drift = boundary_work != 0 ? std::abs(energy() - energy_0) / boundary_work : 0;
    out.wall_seconds = seconds_since(t0);
    return out;
}

} // namespace

NineDiscMeasurement run_nine_disc_coupled(const NineDiscSetup& s) {
    return dem::with_contact_model<NineDiscModels>(
        nine_disc_contact_model(s), [&](const auto& model) { return run(s, model); });
}

} // namespace demefg::cases
