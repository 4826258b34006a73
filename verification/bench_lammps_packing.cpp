// Benchmark (label bench; never run by default; needs LAMMPS, `lmp` on PATH, and says so and
// passes when it is absent): demefg against LAMMPS on the same scene, the settled packing of
// the case `packing` (start=columns: 6,000 spheres 2.4-2.6 mm in the 60 x 60 mm box, 5,000
// discs in 270 mm; thesis Table 3-1 law with LAMMPS's gran/hooke dashpot, damping=
// mass_velocity) exported by `demefg export lammps` (cases/packing/lammps_export.cpp), at the
// same dt = 5e-8 s and the same number of steps, one process and one thread each
// (OMP_NUM_THREADS=1), frictional (gran/hooke/history) and frictionless (gran/hooke), 3D and
// 2D. Repetitions interleaved (demefg, LAMMPS, demefg, ...), nine each, medians; the step
// loops alone on both sides (LAMMPS's "Loop time", demefg's step loop). Prints the ratio
// demefg / LAMMPS in particle-steps per second. Asserts nothing about time.
#define BOOST_TEST_MODULE bench_lammps_packing
#include <boost/test/unit_test.hpp>

#include "cases/crosscode/lammps_driver.hpp"
#include "cases/crosscode/peer_program.hpp"
#include "cases/packing/case.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

using namespace demefg::cases;
namespace fs = std::filesystem;

namespace {

constexpr long steps = 2000;
constexpr int repetitions = 9; // five were too few on a shared machine (ratios moved +-30 %)

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

Parameters scene_parameters(int dimension, bool friction) {
    Parameters p = packing_parameters();
    p.set("dimension", std::to_string(dimension));
    p.set("start", "columns");
    p.set("damping", "mass_velocity");
    p.set("tangential", friction ? "linear_history" : "none");
    p.set("time_step", 5e-8);
    p.set("duration", 5e-8 * double(steps));
    return p;
}

/// LAMMPS's loop time [s] for the deck in `dir`, or a negative number when the run failed.
double lammps_loop_seconds(const crosscode::PeerProgram& lmp, const fs::path& dir) {
    const std::string out = crosscode::command_output(
        "cd " + crosscode::shell_quoted(dir.string()) + " && OMP_NUM_THREADS=1 " +
        crosscode::shell_quoted(lmp.executable.string()) + " -in in.packing -log none");
    std::smatch m;
    static const std::regex loop("Loop time of ([0-9.eE+-]+) on 1 procs for ([0-9]+) steps");
    if (!std::regex_search(out, m, loop)) {
        std::printf("LAMMPS run failed:\n%s\n",
                    out.substr(out.size() > 2000 ? out.size() - 2000 : 0).c_str());
        return -1.0;
    }
    return std::stod(m[1]);
}

void compare(const crosscode::PeerProgram& lmp, int dimension, bool friction) {
    const Parameters p = scene_parameters(dimension, friction);
    const PackingSetup s = packing_setup(p);
    const fs::path dir = crosscode::scratch_folder("bench_lammps_packing");
    fs::create_directories(dir);
    for (const auto& f : packing_lammps_export(p))
        std::ofstream(dir / f.name) << f.text;
    std::vector<double> ours, theirs;
    PackingMeasurement m;
    for (int rep = 0; rep < repetitions; ++rep) {
        m = run_packing_dem(s, 0, "");
        ours.push_back(double(s.particles) * double(s.steps) / m.loop_seconds);
        const double t = lammps_loop_seconds(lmp, dir);
        if (t < 0) return;
        theirs.push_back(double(s.particles) * double(s.steps) / t);
    }
    fs::remove_all(dir);
    std::printf("%dD %s, %d grains, %ld steps of %.3g s: %ld grain and %ld wall contacts, %ld "
                "listed pairs\n",
                dimension, friction ? "frictional  " : "frictionless", s.particles, s.steps, s.dt,
                m.grain_contacts, m.wall_contacts, m.listed_pairs);
    std::printf("  demefg %10.3e, LAMMPS %10.3e particle-steps/s (medians of %d); demefg / LAMMPS "
                "= %.2f\n",
                median(ours), median(theirs), repetitions, median(ours) / median(theirs));
    // What one step moves through memory: each contact reads its predecessor's record and
    // writes its own, and reads and writes two particles' state (position, velocity, spin,
    // radius, mass, force, torque); the sum over the contacts per step against the run's rate.
    const double contacts = double(m.grain_contacts + m.wall_contacts);
    const double per_particle = m.particle_bytes / double(s.particles);
    const double per_contact = 2.0 * m.contact_record_bytes + 2.0 * per_particle;
    const double steps_per_second = median(ours) / double(s.particles);
    std::printf("  memory: %.0f B per particle (arrays), %.0f B per contact record, solver lists "
                "%.2f MB (%.0f B per particle); the contact loop moves ~%.0f B per contact, "
                "%.2f GB/s at this rate\n",
                per_particle, m.contact_record_bytes, m.solver_bytes / 1e6,
                m.solver_bytes / double(s.particles), per_contact,
                per_contact * contacts * steps_per_second / 1e9);
}

/// The machine's memory bandwidth for a copy far beyond the caches (2 x 256 MB, read + write
/// counted), best of three [GB/s]: the bound the contact loop's traffic is measured against.
double copy_bandwidth() {
    const std::size_t n = std::size_t(1) << 25; // 32 Mi doubles = 256 MB
    std::vector<double> a(n, 1.0), b(n, 0.0);
    double best = 0;
    for (int rep = 0; rep < 3; ++rep) {
        const auto t0 = std::chrono::steady_clock::now();
        std::copy(a.begin(), a.end(), b.begin());
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        best = std::max(best, 2.0 * double(n * sizeof(double)) / t / 1e9);
        a[rep] = b[n - 1 - std::size_t(rep)]; // keep the copies observable
    }
    return best;
}

} // namespace

BOOST_AUTO_TEST_CASE(settled_packing_demefg_against_lammps) {
    const auto lmp = crosscode::find_lammps();
    if (!lmp) {
        std::printf("LAMMPS (lmp) is not installed: comparison skipped (apt-get install lammps)\n");
        return;
    }
    std::printf("LAMMPS %s (%s), one process, one thread\n", lmp->version.c_str(),
                lmp->executable.c_str());
    std::printf("memory bandwidth (copy of 256 MB, best of 3): %.1f GB/s\n", copy_bandwidth());
    for (int dimension : {3, 2})
        for (bool friction : {true, false})
            compare(*lmp, dimension, friction);
    BOOST_TEST(true);
}
