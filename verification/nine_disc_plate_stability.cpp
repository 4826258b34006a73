// Stress test of the coupled contact on the nine-disc plate (cases/nine_disc/coupled_run.cpp),
// the evidence behind two refusals of the case:
// 1. Newmark without numerical damping (gamma = 1/2) with the contact dashpot c = 0.1 k: the
//    plate's unresolved modes (omega Dt >> 1) keep their amplitude, the dashpot reads their
//    acceleration through the wall's velocity and the run grows; gamma = 0.55 still grows on
//    the softest plate run; gamma = 0.6 and the thesis's 1.5 stay with the rigid-wall run.
//    Without the dashpot average acceleration is stable. "Grows": the force at C departs
//    from the rigid-wall run by more than F_eq within 1200 cycles (measured 6 to 54 F_eq);
//    "stays": within 0.1 of F_eq (the plate's compliance alone is 0.05 of F_eq at E = 2.1e12
//    undamped and 0.02 damped, falling as 1/E: nine_disc.deformable).
// 2. The coupled contact's estimate (coupling/interface_stability.hpp, the point inverse mass
//    of one Newmark step with the dashpot): E = 1e10 at the thesis's step lies above it and,
//    run anyway, its energy ledger fails; below the estimate it balances. (The soft plate
//    deflects more than the walls travel, so its force at C is not the rigid-wall one.)
#define BOOST_TEST_MODULE nine_disc_plate_stability
#include <boost/test/unit_test.hpp>

#include "cases/nine_disc/case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace demefg;
namespace nd = demefg::oracle::nine_disc;

namespace {

cases::NineDiscSetup plate(double youngs_modulus, double gamma, double beta, int cycles) {
    cases::NineDiscSetup s;
    s.layout = cases::square_nine_disc_layout(s.block.radius);
    s.left_wall = cases::NineDiscLeftWall::efg_plate;
    s.plate.plate.youngs_modulus = youngs_modulus;
    s.plate.newmark_gamma = gamma;
    s.plate.newmark_beta = beta;
    s.plate.check_interface_stability = false;
    s.block.final_cycle = cycles;
    return s;
}

/// max over cycles |F_C(plate) - F_C(rigid)| / F_eq.
double departure(const cases::NineDiscSetup& s) {
    cases::NineDiscSetup rigid = s;
    rigid.left_wall = cases::NineDiscLeftWall::rigid;
    const auto r = cases::run_nine_disc_dem(rigid);
    const auto m = cases::run_nine_disc_coupled(s);
    return cases::largest_difference(m.force_c, r.force_c) /
           nd::nine_disc_equilibrium_force(s.block, s.test);
}

double dissipative_beta(double gamma) {
    return 0.25 * (gamma + 0.5) * (gamma + 0.5);
}

} // namespace

BOOST_AUTO_TEST_CASE(
    average_acceleration_grows_with_the_contact_dashpot,
    *boost::unit_test::description("gamma = 1/2 with c = 0.1 k departs by > F_eq at E = "
                                   "2.1e12, 2.1e13, 2.1e14 within 1200 cycles; gamma = 0.55 at "
                                   "2.1e12; without the dashpot gamma = 1/2 stays")) {
    for (double E : {2.1e12, 2.1e13, 2.1e14}) {
        const double d = departure(plate(E, 0.5, 0.25, 1200));
        std::printf("E %.3g, gamma 0.5, c = 0.1 k: departure %.3g of F_eq\n", E, d);
        BOOST_TEST(d > 1.0, "E = " << E << ": " << d);
        auto undamped = plate(E, 0.5, 0.25, 1200);
        undamped.damping = cases::NineDiscDamping::none;
        undamped.block.damping_coefficient = 0.0;
        const double u = departure(undamped);
        std::printf("E %.3g, gamma 0.5, no dashpot: departure %.3g of F_eq\n", E, u);
        BOOST_TEST(u < 0.1, "E = " << E << " undamped: " << u);
    }
    const double d = departure(plate(2.1e12, 0.55, dissipative_beta(0.55), 1200));
    std::printf("E 2.1e12, gamma 0.55: departure %.3g of F_eq\n", d);
    BOOST_TEST(d > 1.0);
}

BOOST_AUTO_TEST_CASE(
    numerical_damping_keeps_the_coupled_run_with_the_rigid_wall,
    *boost::unit_test::description("gamma = 0.6 and the thesis's 1.5 / 0.8 stay within 0.1 of "
                                   "F_eq of the rigid-wall run for 1200 cycles, E = 2.1e12 to "
                                   "1e16")) {
    for (double E : {2.1e12, 2.1e13, 2.1e14, 1e16}) {
        const double a = departure(plate(E, 0.6, dissipative_beta(0.6), 1200));
        const double b = departure(plate(E, 1.5, 0.8, 1200));
        std::printf("E %.3g: departure gamma 0.6 %.3g, thesis %.3g of F_eq\n", E, a, b);
        BOOST_TEST(a < 0.1, "E = " << E << ", gamma 0.6: " << a);
        BOOST_TEST(b < 0.1, "E = " << E << ", thesis: " << b);
    }
}

BOOST_AUTO_TEST_CASE(
    the_soft_plate_is_unstable_above_the_estimate,
    *boost::unit_test::description("E = 1e10, thesis Newmark: the thesis's step lies above the "
                                   "estimate and the run's energy ledger fails by more than 0.2 "
                                   "of the walls' work; at 0.9 of the estimate's fixed point "
                                   "(the estimate depends on the step), the same wall travel, "
                                   "it balances within 0.1 (the DEM dashpot's own first-order "
                                   "imbalance is 0.02-0.04)")) {
    auto s = plate(1e10, 1.5, 0.8, 150);
    const auto above = cases::run_nine_disc_coupled(s);
    BOOST_TEST(*above.interface_stable_step < s.block.time_step);
    // The fixed point dt < estimate(dt): g_eff grows as the step shrinks.
    auto below = s;
    double dt = s.block.time_step;
    for (int k = 0; k < 40; ++k) {
        below.block.time_step = dt;
        below.block.final_cycle = 1;
        const double estimate = *cases::run_nine_disc_coupled(below).interface_stable_step;
        if (dt < estimate) break;
        dt = 0.9 * estimate;
    }
    const double travel = s.test.wall_speed * s.test.loading_cycles * s.block.time_step;
    below.block.time_step = dt;
    below.test.loading_cycles = int(std::ceil(travel / (s.test.wall_speed * dt)));
    below.test.wall_speed = travel / (below.test.loading_cycles * dt);
    below.block.final_cycle = int(std::ceil(150 * s.block.time_step / dt));
    const auto inside = cases::run_nine_disc_coupled(below);
    std::printf("E 1e10: dt %.4g (estimate %.4g) ledger %.3g; dt %.4g (estimate %.4g) ledger "
                "%.3g\n",
                s.block.time_step, *above.interface_stable_step, *above.ledger_drift, dt,
                *inside.interface_stable_step, *inside.ledger_drift);
    BOOST_TEST(dt < *inside.interface_stable_step);
    BOOST_TEST(*above.ledger_drift > 0.2);
    BOOST_TEST(*inside.ledger_drift < 0.1);
}
