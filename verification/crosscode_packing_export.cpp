// The packing's LAMMPS export run by LAMMPS (label crosscode; skipped when LAMMPS is absent):
// the exported deck and data file reproduce the kernel's scene and law, grain by grain
// (verification/support/packing_lammps_comparison.hpp says how): 400 steps at 3 g, one process.
#define BOOST_TEST_MODULE crosscode_packing_export
#include <boost/test/unit_test.hpp>

#include "verification/support/packing_lammps_comparison.hpp"

namespace {

namespace utf = boost::unit_test;
using demefg::verification::AnnounceAbsentLammps;
BOOST_TEST_GLOBAL_FIXTURE(AnnounceAbsentLammps);

constexpr long steps = 400;

template <int D> void compare(int particles, double damping_ratio) {
    const auto r =
        demefg::verification::packing_against_lammps<D>(particles, steps, 3.0, "", damping_ratio);
    BOOST_TEST_MESSAGE(D << "D, " << particles << " grains, zeta " << damping_ratio << ", " << steps
                         << " steps at 3 g: "
                         << "largest contact force " << r.largest_force << " N, largest gap "
                         << r.largest_gap << " N (" << r.largest_gap / r.largest_force
                         << " of it), positions within " << r.position_gap << " m, velocities "
                         << r.velocity_gap << " m/s, largest unbalanced force " << r.motion
                         << " N; force gap bound from the state gaps " << r.bound << " N");
    // The scene is out of balance by 2 m g per grain at the start: the run is not static.
    BOOST_TEST(r.motion > 1e-3 * r.largest_force);
    // The two runs part by round-off only (positions ~0.1 m known to ~1e-17 m, the two
    // integrators' sums ordered differently): 400 steps leave them far below the smallest
    // overlap (m g / k ~ 7e-12 m for the top grain), 1e-13 m is still 1/70 of it; a wrong
    // constant (k_n, gamma_n, a mass, g) moves the grains by a fraction of the overlaps.
    BOOST_TEST(r.position_gap <= 1e-13);
    // The forces are then the law's at positions and velocities that differ by those gaps.
    BOOST_TEST(r.largest_gap <= r.bound);
    // Without a dashpot the two start alike (packing_lammps_comparison.hpp): the forces agree
    // to the round-off of the sums (observed 1e-15 of the largest force; 1e-12 allows other
    // summation orders, under MPI too, and is 1e12 below a wrong constant).
    if (damping_ratio == 0.0) BOOST_TEST(r.largest_gap <= 1e-12 * r.largest_force);
}

} // namespace

BOOST_AUTO_TEST_CASE(the_exported_columns_move_in_lammps_as_in_the_kernel,
                     *utf::description("3D 500 spheres and 2D 300 discs, 400 steps at 3 g: "
                                       "positions within 1e-13 m, every grain's contact force "
                                       "within what the position and velocity gaps allow") *
                         utf::precondition(demefg::verification::lammps_installed)) {
    compare<3>(500, 0.7);
    compare<2>(300, 0.7);
    compare<3>(500, 0.0);
    compare<2>(300, 0.0);
}
