// Stress test of the coupled scheme's stability (coupling/staggered_step.hpp): the thesis's
// cantilever-disc run with the refusal off, at EFG steps around the explicit contact
// element's estimate sqrt(2 / gamma) / sqrt(k (1/m_disc + g)) (coupling/interface_stability.hpp),
// with one DEM substep per EFG step: frictionless and with friction for average acceleration,
// frictionless for the thesis's Newmark 1.5 / 0.8. A run is stable when it ends
// without a blow-up and its coupled energy drift stays below 1e-3 of m g w_max (the stable
// runs drift 1e-5 at the thesis's step; an unstable one rattles and gains energy by orders).
// Checked: every step at or below 0.95 of the estimate is stable, and the measured limit (the
// largest stable step of a geometric sweep in ratios of 2^(1/32)) is reported and lies within
// a factor 2 above the estimate (a much larger limit would mean the estimate refuses steps
// needlessly, a smaller one that it lets unstable steps through).
#define BOOST_TEST_MODULE coupling_stability
#include <boost/test/unit_test.hpp>

#include "cases/cantilever_disc/case.hpp"
#include "dem/stability.hpp"

#include <cmath>
#include <cstdio>

using namespace demefg;

namespace {

bool stable(cases::CantileverDiscSetup s, double dt) {
    s.efg_time_step = dt;
    s.substeps = 1;
    s.check_interface_stability = false;
    try {
        const auto m = cases::run_cantilever_disc(s);
        return std::isfinite(m.energy_drift) && std::abs(m.energy_drift) < 1e-3;
    } catch (const dem::InstabilityError&) {
        return false;
    }
}

void sweep(double friction, bool thesis_newmark = false) {
    cases::CantileverDiscSetup s =
        cases::cantilever_disc_setup(cases::cantilever_disc_parameters());
    s.friction = friction;
    if (thesis_newmark) {
        s.newmark_gamma = 1.5;
        s.newmark_beta = 0.8;
    }
    s.end_time = 0.05;
    s.efg_time_step = 1e-4;
    const double estimate = cases::run_cantilever_disc(s).interface_stable_step;
    BOOST_TEST_REQUIRE(estimate > 0.0);
    for (double ratio : {0.5, 0.8, 0.95})
        BOOST_TEST(stable(s, ratio * estimate),
                   "friction " << friction << ": dt = " << ratio << " x estimate is stable");
    double largest = 0.0;
    for (int k = -32; k <= 32; ++k) {
        const double ratio = std::pow(2.0, k / 32.0);
        if (!stable(s, ratio * estimate)) {
            if (largest > 0.0) break;
            continue;
        }
        largest = ratio;
    }
    std::printf("friction %.2f, gamma %.2f: estimate %.4g s, largest stable step %.3f x estimate\n",
                friction, s.newmark_gamma, estimate, largest);
    BOOST_TEST(largest >= 1.0 / std::pow(2.0, 0.25));
    BOOST_TEST(largest < 2.0);
}

} // namespace

BOOST_AUTO_TEST_CASE(
    the_frictionless_contact_is_stable_below_the_estimate,
    *boost::unit_test::description("frictionless disc on the EFG cantilever: stable at 0.5, 0.8 "
                                   "and 0.95 of the estimate; the limit within [0.84, 2) of it")) {
    sweep(0.0);
}

BOOST_AUTO_TEST_CASE(
    the_frictional_contact_is_stable_below_the_estimate,
    *boost::unit_test::description("the same with friction 0.5 (the shear spring k_s = k_n)")) {
    sweep(0.5);
}

BOOST_AUTO_TEST_CASE(
    the_thesis_newmark_parameters_keep_the_limit,
    *boost::unit_test::description("frictionless, with the thesis's gamma = 1.5, beta = 0.8")) {
    sweep(0.0, true);
}
