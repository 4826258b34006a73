// The packing's LAMMPS export run by LAMMPS against the kernel on the same scene, grain by
// grain (crosscode_packing_export, one process; bench_lammps_mpi_forces, under MPI). The
// columns' scene (start=columns, damping=mass_velocity, frictional) is exported, its gravity
// raised by `gravity_factor` in the deck and in the kernel's copy of the scene alike, so the
// columns are no longer in equilibrium: they sink, oscillate and are damped, exercising the
// springs (grain pairs and the floor), the dashpots, the masses and gravity. After `steps`
// steps every grain's contact force in LAMMPS (its dumped f less m g) is compared with the
// kernel's. Both integrate the same way (LAMMPS's velocity Verlet gives the leapfrog's
// positions, and both dashpots see the half-step velocity), so the forces agree to round-off
// unless a constant is mapped wrongly: k_n off by the series factor 2 changes them by order one.
#pragma once

#include "verification/support/lammps_installed.hpp"
#include "verification/support/scratch.hpp"

#include "cases/packing/case.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"

#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace demefg::verification {

/// What the comparison found (largest over the grains).
struct PackingGaps {
    double largest_force = 0; ///< LAMMPS's largest contact force on a grain [N]
    double largest_gap = 0;   ///< largest |F_kernel - F_LAMMPS| [N]
    double motion = 0;        ///< largest unbalanced vertical force (the run is not static) [N]
    double position_gap = 0;  ///< [m]
    double velocity_gap = 0;  ///< [m/s]
    /// The force gap the state gaps allow: each grain touches at most 2 others and the floor
    /// in a column (side neighbours do not touch), each contact's force moves by at most
    /// k 2 dx + c 2 dv (both sides moved), plus the sums' round-off [N].
    double bound = 0;
};

namespace packing_lammps {

using Model = dem::ContactModel<dem::normal::Hooke, dem::damping::MassVelocity,
                                dem::tangential::LinearHistory>;

/// The dumped "id x y z vx vy vz fx fy fz" rows, by id.
inline std::map<int, std::array<double, 9>> read_dump(const std::filesystem::path& file) {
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

} // namespace packing_lammps

/// Runs the comparison; `launcher` prefixes the LAMMPS command ("" for one process, e.g.
/// "mpirun -np 2 --allow-run-as-root" for MPI); damping_ratio is the case's zeta (0.7, Table
/// 3-1). The codes start the dashpot differently: LAMMPS's first force sees v(0), the kernel's
/// leapfrog the lagged v^{-1/2} = v(0) - (dt/2) a(0), so with a dashpot the first kick differs
/// by ~ gamma_n dt/2 of dt a(0), a gap that the dashpots then damp; without one (zeta = 0) the
/// runs part by round-off alone.
template <int D>
PackingGaps packing_against_lammps(int particles, long steps, double gravity_factor,
                                   const std::string& launcher, double damping_ratio = 0.7) {
    using namespace demefg::cases;
    namespace fs = std::filesystem;
    using packing_lammps::Model;
    Parameters p = packing_parameters();
    p.set("dimension", std::to_string(D));
    p.set("start", "columns");
    p.set("particles", double(particles));
    p.set("damping", "mass_velocity");
    p.set("damping_ratio", damping_ratio);
    const PackingSetup s = packing_setup(p);
    p.set("duration", s.dt * double(steps));
    const PackingSetup run_setup = packing_setup(p);
    BOOST_REQUIRE(run_setup.steps == steps);

    const fs::path dir = scratch_folder("packing_against_lammps");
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
        (launcher.empty() ? "" : launcher + " ") +
        crosscode::shell_quoted(lammps()->executable.string()) + " -in in.packing -log none " +
        "-var dump_every " + std::to_string(steps));
    const auto dumped =
        packing_lammps::read_dump(dir / ("forces." + std::to_string(steps) + ".txt"));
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
    PackingGaps r;
    double &largest_force = r.largest_force, &largest_gap = r.largest_gap, &motion = r.motion;
    double &position_gap = r.position_gap, &velocity_gap = r.velocity_gap;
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
    const double k = std::max(s.pair_normal_stiffness(), s.wall_contact_normal_stiffness());
    double c = 0;
    for (double m : q.mass)
        c = std::max(c, std::max(s.grain_gamma, s.wall_gamma) * m);
    // + the round-off of the force sums themselves, ordered differently in the two codes (a few
    // terms of up to a few times the largest force, and the dump's f less m g of the same
    // size): 1e-13 of the largest force, ~450 ulps, far below a wrong constant's order one.
    r.bound = 3.0 * (k * 2.0 * position_gap + c * 2.0 * velocity_gap) + 1e-13 * largest_force;
    return r;
}

} // namespace demefg::verification
