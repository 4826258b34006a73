// Benchmark (label bench; never run by default): the cost of one restitution run and of one
// contact step, and the saving of each thing a scene can skip — the dashpot of an elastic
// contact (damping::None instead of a zero-ratio viscous dashpot), the energy ledger, the
// stability guard. Prints a table; asserts nothing about time.
#define BOOST_TEST_MODULE bench_restitution
#include <boost/test/unit_test.hpp>

#include "cases/restitution/case.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"

#include <chrono>
#include <cstdio>

using namespace demefg;
using namespace demefg::cases;

namespace {

template <class F> double seconds_per_call(F&& f, int repetitions) {
    f(); // warm up
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < repetitions; ++i)
        f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
           repetitions;
}

// A sphere pressed on a rigid plane for `steps` steps (the contact stays closed); the
// sphere's material gives the contact k = `stiffness` and zeta = 0 (for a viscous model).
template <class Model> double seconds_per_step(double stiffness, bool energy, bool guard) {
    const long steps = 200000;
    return seconds_per_call(
               [&] {
                   dem::Scene<3> scene;
                   dem::Material bead, plane; // the plane rigid
                   bead.normal_stiffness = stiffness;
                   scene.materials = {bead, plane};
                   scene.gravity = Vec<3>(0, 0, -9.81);
                   scene.particles.add(Vec<3>(0, 0, 0.005 - 1e-6), Vec<3>::Zero(), 0.005, 1.36e-3);
                   scene.add_plane(Vec<3>::Zero(), Vec<3>::UnitZ(), Vec<3>::Zero(), 1);
                   dem::SolverOptions o;
                   o.dt = 1e-6;
                   o.track_energy = energy;
                   o.stability_guard = guard;
                   dem::Solver<3, Model> solver(scene, Model{}, o);
                   for (long n = 0; n < steps; ++n)
                       solver.step();
               },
               3) /
           double(steps);
}

} // namespace

BOOST_AUTO_TEST_CASE(restitution_run_and_step_costs) {
    std::printf("%-48s %12s\n", "what", "time");
    for (const char* model : {"linear", "hertz"}) {
        Parameters q = restitution_parameters();
        q.set("model", model);
        q.set("damping_ratio", "0.3");
        const RestitutionSetup s = restitution_setup(q);
        long steps = 0;
        const double run = seconds_per_call([&] { steps = run_restitution_dem(s).steps; }, 2000);
        const double ode = seconds_per_call([&] { run_restitution_oracle(s); }, 200);
        std::printf("%-48s %9.2f us (%ld steps, %.1f ns/step)\n",
                    (std::string("kernel run, ") + model + ", dt_fraction 0.01").c_str(), 1e6 * run,
                    steps, 1e9 * run / double(steps));
        std::printf("%-48s %9.2f us\n",
                    (std::string("oracle ODE, ") + model + ", rtol 1e-12").c_str(), 1e6 * ode);
    }
    using namespace dem;
    using Elastic = ContactModel<normal::Hooke, damping::None>;
    using Viscous = ContactModel<normal::Hooke, damping::Viscous>;
    const double k = 1.57e5;
    const double with_dashpot = seconds_per_step<Viscous>(k, true, true);
    const double no_dashpot = seconds_per_step<Elastic>(k, true, true);
    const double no_energy = seconds_per_step<Elastic>(k, false, true);
    const double no_guard = seconds_per_step<Elastic>(k, false, false);
    std::printf("%-48s %9.2f ns\n", "step, viscous dashpot zeta = 0, ledger, guard",
                1e9 * with_dashpot);
    std::printf("%-48s %9.2f ns\n", "step, no dashpot (elastic skip), ledger, guard",
                1e9 * no_dashpot);
    std::printf("%-48s %9.2f ns\n", "step, no dashpot, no ledger, guard", 1e9 * no_energy);
    std::printf("%-48s %9.2f ns\n", "step, no dashpot, no ledger, no guard", 1e9 * no_guard);
    BOOST_TEST(with_dashpot > 0.0); // the benchmark ran
}
