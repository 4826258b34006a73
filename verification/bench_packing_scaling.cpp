// Benchmark (label bench; never run by default): how the kernel's cost and memory scale with
// the number of particles, on the packing case's settled columns (cases/packing/, start=columns,
// the thesis Table 3-1 law with the mass_velocity dashpot, frictional, 3D, dt = 5e-8 s), from
// 1e3 to 1e6 spheres (the box widens with sqrt(N), the bed keeps its height). Each count runs
// about 2e7 particle-steps (at least 20 steps); three repetitions, medians. Prints per count the
// particle-steps per second of the step loop, the contacts per particle and the memory per
// particle (the particle arrays plus the solver's lists), and writes them to
// bench_packing_scaling.csv in the working folder. A flat cost per particle-step is the aim;
// the contact working set leaves the 32 MiB L3 cache near 1e5 spheres here. Asserts nothing
// about time.
#define BOOST_TEST_MODULE bench_packing_scaling
#include <boost/test/unit_test.hpp>

#include "cases/packing/case.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <vector>

using namespace demefg::cases;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

BOOST_AUTO_TEST_CASE(packing_cost_and_memory_from_1e3_to_1e6_spheres) {
    std::ofstream csv("bench_packing_scaling.csv");
    csv << "particles,steps,particle_steps_per_second,contacts_per_particle,bytes_per_particle,"
           "loop_seconds\n";
    std::printf("%9s %7s %22s %12s %14s\n", "spheres", "steps", "particle-steps/s (med)",
                "contacts/N", "bytes/sphere");
    for (double n : {1e3, 3e3, 1e4, 3e4, 1e5, 3e5, 1e6}) {
        const long steps = std::max(20L, long(2e7 / n));
        Parameters p = packing_parameters();
        p.set("start", "columns");
        p.set("damping", "mass_velocity");
        p.set("particles", n);
        p.set("time_step", 5e-8);
        p.set("duration", 5e-8 * double(steps));
        const PackingSetup s = packing_setup(p);
        std::vector<double> rate, loop;
        PackingMeasurement m;
        for (int rep = 0; rep < 3; ++rep) {
            m = run_packing_dem(s, 0, "");
            rate.push_back(double(s.particles) * double(s.steps) / m.loop_seconds);
            loop.push_back(m.loop_seconds);
        }
        const double contacts = double(m.grain_contacts + m.wall_contacts) / double(s.particles);
        const double bytes = (m.particle_bytes + m.solver_bytes) / double(s.particles);
        std::printf("%9d %7ld %22.3e %12.2f %14.0f\n", s.particles, s.steps, median(rate), contacts,
                    bytes);
        std::fflush(stdout);
        csv << s.particles << "," << s.steps << "," << median(rate) << "," << contacts << ","
            << bytes << "," << median(loop) << "\n";
    }
    BOOST_TEST(true);
}
