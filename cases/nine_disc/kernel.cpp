// The nine-disc test in the DEM kernel (case nine-disc): the layout's discs between four
// plane walls moving inward at the test's speed for its loading cycles, then at rest.
#include "cases/framework/progress.hpp"
#include "cases/framework/study.hpp"
#include "cases/nine_disc/case.hpp"
#include "cases/nine_disc/scene.hpp"

#include "dem/contact_model/dispatch.hpp"
#include "dem/solver.hpp"

#include <chrono>
#include <cmath>

namespace demefg::cases {

namespace nd = oracle::nine_disc;

namespace {

template <class Model> NineDiscMeasurement run(const NineDiscSetup& s, const Model& model) {
    const auto t0 = std::chrono::steady_clock::now();
    const nd::NineDiscParameters& p = s.block;
    dem::Scene<2> scene;
    const std::vector<dem::Wall<2>*> walls =
        build_nine_disc_scene(s, scene, [&](dem::Scene<2>& sc) { return add_left_plane(s, sc); });
    const dem::SolverOptions o = nine_disc_solver_options(s);
    dem::Solver<2, Model> solver(scene, model, o);
    NineDiscMeasurement out;
    double energy_0 = 0.0;
    Progress progress("nine-disc kernel run", double(p.final_cycle));
    for (int cycle = 0; cycle <= p.final_cycle; ++cycle) {
        progress.tick(double(cycle));
        if (cycle == s.test.loading_cycles) // the walls stop
            for (auto* w : walls)
                w->velocity.setZero();
        solver.step(); // forces at level `cycle`
        record_contact_c(solver, cycle, out);
        out.disc4_vertical.push_back(scene.particles.position[3].y() - s.layout.centre[3].y());
        if (cycle == 0) energy_0 = solver.energy().total();
    }
    record_final_contacts(solver, out);
    const double boundary = solver.energy().boundary_work;
    out.ledger_drift = boundary != 0 ? std::abs(solver.energy().total() - energy_0) / boundary : 0;
    out.wall_seconds = seconds_since(t0);
    return out;
}

} // namespace

NineDiscMeasurement run_nine_disc_dem(const NineDiscSetup& s) {
    return dem::with_contact_model<NineDiscModels>(
        nine_disc_contact_model(s), [&](const auto& model) { return run(s, model); });
}

} // namespace demefg::cases
