// Benchmark (label bench; never run by default; needs LAMMPS and Open MPI's mpirun, and says
// so and passes when either is absent): a packing past what a desktop run is for, exported and
// run by LAMMPS under MPI (`mpirun -np 2 lmp`), every grain's force after the first steps
// against the kernel's on the same scene (verification/support/packing_lammps_comparison.hpp):
// 200,000 spheres in columns (box 0.35 m), gravity x 3 so the scene moves, 20 steps, with the
// case's dashpot (zeta 0.7) and without. Prints the largest relative force difference; the
// forces must agree within what the two runs' state gaps allow (the domain decomposition
// reorders LAMMPS's sums: round-off), and to 1e-12 without a dashpot (with one, the two codes'
// first kicks differ: packing_lammps_comparison.hpp). Set
// DEMEFG_MPI_PARTICLES to change the count, DEMEFG_MPI_PROCESSES the processes (2).
#define BOOST_TEST_MODULE bench_lammps_mpi_forces
#include <boost/test/unit_test.hpp>

#include "verification/support/packing_lammps_comparison.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

BOOST_AUTO_TEST_CASE(a_200000_sphere_packing_in_lammps_under_mpi_has_the_kernels_forces) {
    if (!demefg::verification::lammps() || std::system("command -v mpirun > /dev/null 2>&1") != 0) {
        std::printf("LAMMPS (lmp) or mpirun is not installed: comparison skipped (apt-get install "
                    "lammps)\n");
        return;
    }
    const char* count = std::getenv("DEMEFG_MPI_PARTICLES");
    const int particles = count ? std::atoi(count) : 200000;
    const char* np = std::getenv("DEMEFG_MPI_PROCESSES");
    const int processes = np ? std::atoi(np) : 2;
    constexpr long steps = 20;
    for (double zeta : {0.7, 0.0}) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = demefg::verification::packing_against_lammps<3>(
            particles, steps, 3.0,
            "mpirun -np " + std::to_string(processes) + " --allow-run-as-root --oversubscribe",
            zeta);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%d spheres, zeta %.1f, %ld steps at 3 g, LAMMPS on %d MPI processes: largest "
                    "contact force %.6g N, largest force difference %.3g N (%.3g relative), "
                    "positions within %.3g m, velocities within %.3g m/s; bound from the state "
                    "gaps %.3g N (%.1f s)\n",
                    particles, zeta, steps, processes, r.largest_force, r.largest_gap,
                    r.largest_gap / r.largest_force, r.position_gap, r.velocity_gap, r.bound,
                    seconds);
        BOOST_TEST(r.motion > 1e-3 * r.largest_force);
        BOOST_TEST(r.position_gap <= 1e-13); // as crosscode_packing_export
        BOOST_TEST(r.largest_gap <= r.bound);
        if (zeta == 0.0) BOOST_TEST(r.largest_gap <= 1e-12 * r.largest_force);
    }
}
