// Benchmark (label bench; never run by default): the settled packing of the LAMMPS
// comparison (6,000 spheres 2.4-2.6 mm in a 60 x 60 mm box, k_n = 5.9e7 N/m, normal damping
// ratio 0.7, dt = 5e-8 s; 2D: 5,000 discs in a 270 mm box), frictionless (hooke/viscous) and
// frictional (+ linear_history, k_t = k_n, mu = 0.55, thesis Table 3-1), in particle-steps per
// second. The two models run side by side, interleaved, five repetitions each, medians; what
// the frictionless scene skips (shear history, spins, torques) is the difference. Also the
// bytes of one contact record under each model. Asserts nothing about time.
#define BOOST_TEST_MODULE bench_packing
#include <boost/test/unit_test.hpp>

#include "verification/support/column_packing.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace demefg;

namespace {

using Frictionless = dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous>;
using Frictional =
    dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous, dem::tangential::LinearHistory>;

struct Measurement {
    double particle_steps_per_second = 0;
    std::size_t contacts = 0, listed = 0;
    long builds = 0;
};

template <int D, class Model> Measurement run(int count, double width, long steps) {
    verification::ColumnPacking c;
    c.count = count;
    c.width = width;
    auto scene = verification::column_packing<D>(c);
    for (auto& m : scene.materials) {
        m.damping_ratio = 0.7;
        m.friction = 0.55;
    }
    for (auto& m : scene.materials) // k_t = k_n per contact, as k_n (column_packing)
        m.shear_stiffness = 2.0 * c.normal_stiffness;
    dem::SolverOptions o;
    o.dt = 5e-8;
    o.track_energy = false;
    dem::Solver<D, Model> solver(scene, Model{}, o);
    for (int n = 0; n < 100; ++n) // warm-up: lists grown to their working size
        solver.step();
    const auto t0 = std::chrono::steady_clock::now();
    for (long n = 0; n < steps; ++n)
        solver.step();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Measurement m;
    m.particle_steps_per_second = double(count) * double(steps) / seconds;
    m.contacts = solver.contacts().size();
    m.listed = solver.broad_phase().pairs().size();
    m.builds = solver.pair_list_builds();
    return m;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

template <int D> void compare(int count, double width) {
    std::vector<double> frictionless, frictional;
    Measurement a, b;
    for (int rep = 0; rep < 5; ++rep) {
        a = run<D, Frictionless>(count, width, 1000);
        b = run<D, Frictional>(count, width, 1000);
        frictionless.push_back(a.particle_steps_per_second);
        frictional.push_back(b.particle_steps_per_second);
    }
    std::printf("%dD, %d particles: %zu touching contacts, %zu listed pairs, %ld list builds\n", D,
                count, a.contacts, a.listed, a.builds);
    std::printf("  frictionless hooke/viscous        %10.3e particle-steps/s (median of 5)\n",
                median(frictionless));
    std::printf("  frictional + linear_history       %10.3e particle-steps/s (median of 5)\n",
                median(frictional));
    std::printf("  frictional / frictionless cost    %10.3f\n",
                median(frictionless) / median(frictional));
    std::printf("  contact record: %zu bytes frictionless, %zu bytes frictional\n",
                sizeof(dem::Contact<D, Frictionless>), sizeof(dem::Contact<D, Frictional>));
}

} // namespace

BOOST_AUTO_TEST_CASE(settled_packing_frictionless_and_frictional) {
    compare<3>(6000, 0.060);
    compare<2>(5000, 0.270);
}
