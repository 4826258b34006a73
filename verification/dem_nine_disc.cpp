// Verification: Cundall & Strack's nine-disc test (thesis §6.4.2; the oracle's reading of the
// set-up in oracles/nine_disc/cundall_strack_nine_disc.hpp: a 3 x 3 square lattice of
// touching discs r = 50 in a 300 x 300 box, four rigid frictionless walls moving inward,
// k_n = 1.35e9, dt = 0.01525, the stiffness-proportional contact dashpot c = 0.1 k). The
// kernel (2D, hooke + stiffness_proportional, frictionless) is run cycle by cycle and the
// normal force at contact C (discs 4 and 5) compared at every cycle 0 ... 150 of both tests
// with
//  - the same chain advanced by the central-difference scheme (the kernel's own
//    discretisation, chain_central_difference.hpp): to round-off, 1e-9 of the equilibrium
//    force (the lattice's rows are independent chains because the walls are frictionless and
//    the lattice square; the kernel sums forces of nine discs in another order);
//  - the exact chain solution (matrix exponential): the time-step error of the scheme. The
//    kernel's contacts act once they overlap, so C carries no force until cycle 2 where the
//    linear chain's dashpots act from t = 0 (7.7 % of F_eq at cycle 1); from cycle 3 the
//    first-order error of the scheme, largest where the walls stop (the oracle's header: 2.6 %
//    for the linear scheme), asserted within 5 %; at cycles 40, 120, 150 within 1e-3;
// and both tests end at the network-equilibrium force k_n travel/2 to 1e-4 (Test 2 is 2e-5
// from it at cycle 150 in the exact solution).
#define BOOST_TEST_MODULE dem_nine_disc
#include <boost/test/unit_test.hpp>

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "oracles/nine_disc/cundall_strack_nine_disc.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace demefg;
namespace nd = demefg::oracle::nine_disc;

namespace {

using Model = dem::ContactModel<dem::normal::Hooke, dem::damping::StiffnessProportional>;
using Undamped = dem::ContactModel<dem::normal::Hooke, dem::damping::None>;

struct KernelRun {
    std::vector<double> force_c; ///< at every cycle 0 ... final_cycle
    double ledger_drift = 0.0;   ///< |E_total(150) - E_total(0)| / boundary work
};

/// The kernel's run: contact dashpots c = 0.1 k (Model), or none with global damping alpha =
/// 0.1 (Undamped, global = true).
template <class M>
KernelRun kernel_contact_c(const nd::NineDiscParameters& p, const nd::NineDiscTest& t,
                           bool global = false) {
    const nd::SquareLattice lattice = nd::nine_disc_lattice(p);
    const double side = nd::lattice_box_side(lattice);
    dem::Scene<2> scene;
    dem::Material disc, wall; // per-body 2 k_n: every contact, disc-disc or disc-wall, has k_n
    disc.normal_stiffness = wall.normal_stiffness = 2.0 * p.normal_stiffness;
    disc.stiffness_damping = wall.stiffness_damping = p.damping_coefficient;
    scene.materials = {disc, wall};
    scene.thickness = p.thickness;
    const double mass = nd::nine_disc_mass(p);
    for (int row = 0; row < 3; ++row) // disc numbers 1..9 row by row from the top left
        for (int column = 0; column < 3; ++column)
            scene.particles.add(nd::lattice_disc_centre(lattice, row, column), Vec<2>::Zero(),
                                p.radius, mass);
    const double v = t.wall_speed;
    std::vector<dem::PlaneWall<2>*> walls = {
        &scene.add_plane(Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(v, 0), 1),      // left
        &scene.add_plane(Vec<2>(side, 0), Vec<2>(-1, 0), Vec<2>(-v, 0), 1), // right
        &scene.add_plane(Vec<2>(0, side), Vec<2>(0, -1), Vec<2>(0, -v), 1), // top
        &scene.add_plane(Vec<2>(0, 0), Vec<2>(0, 1), Vec<2>(0, v), 1)};     // bottom
    dem::SolverOptions o;
    o.dt = p.time_step;
    o.skin_fraction = 0.0;
    if (global) o.global_damping = p.damping_coefficient;
    dem::Solver<2, M> solver(scene, M{}, o);
    std::vector<double> force;
    double energy_0 = 0.0;
    for (int cycle = 0; cycle <= p.final_cycle; ++cycle) {
        if (cycle == t.loading_cycles)
            for (auto* w : walls)
                w->velocity.setZero();
        solver.step(); // forces at level `cycle`
        double f = 0.0;
        for (const auto& c : solver.contacts())
            if (c.kind == dem::PartnerKind::particle && c.particle == 3 && c.partner == 4)
                f = c.force.total;
        force.push_back(f);
        if (cycle == 0) energy_0 = solver.energy().total();
    }
    return {force, std::abs(solver.energy().total() - energy_0) / solver.energy().boundary_work};
}

void compare(const nd::NineDiscTest& t) {
    const nd::NineDiscParameters p;
    const auto reading = nd::DampingReading::contact_stiffness_proportional;
    const KernelRun run = kernel_contact_c<Model>(p, t);
    const auto& kernel = run.force_c;
    const auto own = nd::contact_c_forces(
        p, nd::nine_disc_history(p, t, reading, nd::TimeScheme::central_difference_detected));
    const auto exact =
        nd::contact_c_forces(p, nd::nine_disc_history(p, t, reading, nd::TimeScheme::exact));
    const double equilibrium = nd::nine_disc_equilibrium_force(p, t);
    BOOST_REQUIRE(kernel.size() == own.size());
    BOOST_REQUIRE(kernel.size() == exact.size());
    double worst_own = 0.0, worst_exact = 0.0;
    // Detected contacts close one cycle after they touch: at rest and touching at cycle 0, the
    // wall contacts close at cycle 1 and C at cycle 2, where the linear chain has had the
    // dashpots' force from t = 0. From cycle 3 the difference is the scheme's first-order
    // error (the largest where the walls stop and the wall dashpots' force jumps).
    const std::size_t first_closed_cycle = 3;
    for (std::size_t n = 0; n < kernel.size(); ++n) {
        worst_own = std::max(worst_own, std::abs(kernel[n] - own[n]));
        if (n >= first_closed_cycle)
            worst_exact = std::max(worst_exact, std::abs(kernel[n] - exact[n]));
    }
    // The loading and relaxation points the thesis's Fig. 6-13 shows (cycles 40, 120, 150).
    for (std::size_t n : {std::size_t(40), std::size_t(120), std::size_t(150)}) {
        BOOST_TEST_MESSAGE("  cycle " << n << ": kernel " << kernel[n] << ", exact " << exact[n]);
        BOOST_TEST(std::abs(kernel[n] - exact[n]) <= 1e-3 * equilibrium);
    }
    BOOST_TEST_MESSAGE(t.name << ": F_C(40) " << kernel[40] << ", F_C(120) " << kernel[120]
                              << ", F_C(150) " << kernel[150] << " (equilibrium " << equilibrium
                              << "); worst against the central-difference chain "
                              << worst_own / equilibrium << ", against the exact "
                              << worst_exact / equilibrium);
    BOOST_TEST(worst_own <= 1e-9 * equilibrium);
    BOOST_TEST(worst_exact <= 0.05 * equilibrium);
    BOOST_TEST(std::abs(kernel.back() - equilibrium) <= 1e-4 * equilibrium);
    BOOST_TEST_MESSAGE("  ledger drift / boundary work " << run.ledger_drift);
}

/// Global (mass-proportional) damping alpha = 0.1 instead of the contact dashpots: the kernel
/// against the chain with the same damping under its own scheme.
void compare_global(const nd::NineDiscTest& t) {
    const nd::NineDiscParameters p;
    const KernelRun run = kernel_contact_c<Undamped>(p, t, true);
    const auto own = nd::contact_c_forces(
        p, nd::nine_disc_history(p, t, nd::DampingReading::global_mass_proportional,
                                 nd::TimeScheme::central_difference_detected));
    const double equilibrium = nd::nine_disc_equilibrium_force(p, t);
    double worst = 0.0;
    for (std::size_t n = 0; n < own.size(); ++n)
        worst = std::max(worst, std::abs(run.force_c[n] - own[n]));
    BOOST_TEST_MESSAGE(t.name << ", global damping: worst against the central-difference chain "
                              << worst / equilibrium << "; ledger drift / boundary work "
                              << run.ledger_drift);
    BOOST_TEST(worst <= 1e-9 * equilibrium);
}

} // namespace

BOOST_AUTO_TEST_CASE(
    nine_discs_between_rigid_walls_follow_the_chain_oracle,
    *boost::unit_test::description(
        "Cundall & Strack's nine discs, both tests (walls at 0.12 for 40 cycles, 0.04 for 120), "
        "to cycle 150: the force at contact C equals the central-difference chain to 1e-9 of "
        "the equilibrium force at every cycle, the exact chain within the scheme's 5 % from cycle "
        "3 "
        "and 1e-3 at cycles 40, 120, 150, and ends "
        "at the network-equilibrium force k_n travel/2 to 1e-4.")) {
    compare(nd::nine_disc_test_1);
    compare(nd::nine_disc_test_2);
}

BOOST_AUTO_TEST_CASE(
    nine_discs_with_global_damping_follow_the_chain_oracle,
    *boost::unit_test::description(
        "the same lattice with Cundall & Strack's global (mass-proportional) damping alpha = 0.1 "
        "and no contact dashpots: the force at contact C equals the central-difference chain "
        "with the same damping to 1e-9 of the equilibrium force at every cycle, both tests.")) {
    compare_global(nd::nine_disc_test_1);
    compare_global(nd::nine_disc_test_2);
}
