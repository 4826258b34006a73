// The packing's LAMMPS export run by LAMMPS (label crosscode; skipped when LAMMPS is absent):
// the exported deck and data file reproduce the kernel's scene and law. The columns' scene
// (start=columns, damping=mass_velocity, frictional), 3D and 2D, is exported, its gravity
// raised threefold in the deck and in the kernel's copy of the scene alike, so the columns
// are no longer in equilibrium: they sink, oscillate and are damped, exercising the springs
// (grain pairs and the floor), the dashpots, the masses and gravity. After 400 steps every
// grain's contact force in LAMMPS (its dumped f less m g) is compared with the kernel's.
// Both integrate the same way (LAMMPS's velocity Verlet gives the leapfrog's positions, and
// both dashpots see the half-step velocity), so the forces agree to round-off unless a
// constant is mapped wrongly: k_n off by the series factor 2 changes them by order one.
#define BOOST_TEST_MODULE crosscode_packing_export
#include <boost/test/unit_test.hpp>

#include "verification/support/lammps_installed.hpp"
#include "verification/support/scratch.hpp"

#include "cases/packing/case.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace {

using namespace demefg;
using namespace demefg::cases;
namespace utf = boost::unit_test;
namespace fs = std::filesystem;

using demefg::verification::AnnounceAbsentLammps;
using demefg::verification::lammps;
BOOST_TEST_GLOBAL_FIXTURE(AnnounceAbsentLammps);

constexpr long steps = 400;
constexpr double gravity_factor = 3.0;

using Model = dem::ContactModel<dem::normal::Hooke, dem::damping::MassVelocity,
                                dem::tangential::LinearHistory>;

/// The dumped "id x y z vx vy vz fx fy fz" rows, by id.
std::map<int, std::array<double, 9>> read_dump(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
    }
    std::map<int, std::array<double, 9>> rows;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        int id;
        std::array<double, 9> v;
        row >> id;
        for (double& x : v)
            row >> x;
        if (row) rows[id] = v;
    }
    return rows;
}

template <int D> void compare(int particles) {
    Parameters p = packing_parameters();
    p.set("dimension", std::to_string(D));
    p.set("start", "columns");
    p.set("particles", double(particles));
    p.set("damping", "mass_velocity");
    const PackingSetup s = packing_setup(p);
    p.set("duration", s.dt * double(steps));
    const PackingSetup run_setup = packing_setup(p);
    BOOST_REQUIRE(run_setup.steps == steps);

    const fs::path dir = demefg::verification::scratch_folder("crosscode_packing_export");
    fs::create_directories(dir);
    for (auto f : packing_lammps_export(p)) {
        if (f.name == "in.packing") { // gravity x 3 in the deck
            const std::string key = "fix             gravity all gravity ";
            const auto at = f.text.find(key);
            BOOST_REQUIRE(at != std::string::npos);
            const auto end = f.text.find(' ', at + key.size());
            std::ostringstream g;
            g.precision(17);
            g << gravity_factor * s.gravity;
            f.text.replace(at + key.size(), end - at - key.size(), g.str());
        }
        std::ofstream(dir / f.name) << f.text;
    }
    const std::string out = crosscode::command_output(
        "cd " + crosscode::shell_quoted(dir.string()) + " && OMP_NUM_THREADS=1 " +
        crosscode::shell_quoted(lammps()->executable.string()) + " -in in.packing -log none " +
        "-var dump_every " + std::to_string(steps));
    const auto dumped = read_dump(dir / ("forces." + std::to_string(steps) + ".txt"));
    BOOST_REQUIRE_MESSAGE(dumped.size() == std::size_t(particles), "LAMMPS said:\n" << out);

    dem::Scene<D> scene = packing_scene<D>(run_setup);
    scene.gravity *= gravity_factor;
    dem::SolverOptions o;
    o.dt = run_setup.dt;
    o.track_energy = false;
    o.skin_fraction = run_setup.skin_fraction;
    dem::Solver<D, Model> solver(scene, Model{}, o);
    for (long n = 0; n <= steps; ++n) // the last call evaluates the forces at x^steps
        solver.step();
    const auto& q = scene.particles;
    double largest_force = 0, largest_gap = 0, motion = 0;
    double position_gap = 0, velocity_gap = 0; // largest over the grains [m], [m/s]
    for (std::size_t i = 0; i < q.size(); ++i) {
        const auto& row = dumped.at(int(i) + 1);
        Vec<D> f_lammps, x_lammps, v_lammps;
        for (int d = 0; d < D; ++d) {
            x_lammps[d] = row[std::size_t(d)];
            v_lammps[d] = row[3 + std::size_t(d)];
            f_lammps[d] = row[6 + std::size_t(d)] - q.mass[i] * scene.gravity[d];
        }
        largest_force = std::max(largest_force, f_lammps.norm());
        // After the last call the kernel holds x^{steps+1} and v^{steps+1/2}; LAMMPS dumped
        // x^steps and v^steps = v^{steps+1/2} - (dt/2) a^steps.
        const Vec<D> x_kernel = q.position[i] - o.dt * q.velocity[i];
        const Vec<D> v_kernel =
            q.velocity[i] - 0.5 * o.dt * (q.force[i] / q.mass[i] + scene.gravity);
        position_gap = std::max(position_gap, (x_kernel - x_lammps).norm());
        velocity_gap = std::max(velocity_gap, (v_kernel - v_lammps).norm());
        largest_gap = std::max(largest_gap, (q.force[i] - f_lammps).norm());
        motion = std::max(motion, std::abs(q.force[i][D - 1] + q.mass[i] * scene.gravity[D - 1]));
    }
    fs::remove_all(dir);
    BOOST_TEST_MESSAGE(D << "D, " << particles << " grains, " << steps << " steps at 3 g: "
                         << "largest contact force " << largest_force << " N, largest gap "
                         << largest_gap << " N (" << largest_gap / largest_force
                         << " of it), positions within " << position_gap << " m, velocities "
                         << velocity_gap << " m/s, largest unbalanced force " << motion << " N");
    // The scene is out of balance by 2 m g per grain at the start: the run is not static.
    BOOST_TEST(motion > 1e-3 * largest_force);
    // The two runs part by round-off only (positions ~0.1 m known to ~1e-17 m, the two
    // integrators' sums ordered differently): 400 steps leave them far below the smallest
    // overlap (m g / k ~ 7e-12 m for the top grain), 1e-13 m is still 1/70 of it; a wrong
    // constant (k_n, gamma_n, a mass, g) moves the grains by a fraction of the overlaps.
    BOOST_TEST(position_gap <= 1e-13);
    // The forces are then the law's at positions and velocities that differ by those gaps:
    // each grain touches at most 2 others and the floor in a column (side neighbours do not
    // touch), each contact's force moves by at most k 2 dx + c 2 dv (both sides moved).
    const double k = std::max(s.pair_normal_stiffness(), s.wall_contact_normal_stiffness());
    double c = 0;
    for (double m : q.mass)
        c = std::max(c, std::max(s.grain_gamma, s.wall_gamma) * m);
    const double bound = 3.0 * (k * 2.0 * position_gap + c * 2.0 * velocity_gap);
    BOOST_TEST_MESSAGE("  force gap bound from the state gaps: " << bound << " N");
    BOOST_TEST(largest_gap <= bound);
}

} // namespace

BOOST_AUTO_TEST_CASE(the_exported_columns_move_in_lammps_as_in_the_kernel,
                     *utf::description("3D 500 spheres and 2D 300 discs, 400 steps at 3 g: "
                                       "positions within 1e-13 m, every grain's contact force "
                                       "within what the position and velocity gaps allow") *
                         utf::precondition(demefg::verification::lammps_installed)) {
    compare<3>(500);
    compare<2>(300);
}
