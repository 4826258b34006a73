// Bad input to the asperity case (label stress): every rejection is one line naming the
// parameter, its value and the allowed range; a surface too short for the travel is an error,
// never a rest position.
#define BOOST_TEST_MODULE asperity_bad_input
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "cases/asperity/case.hpp"
#include "oracles/asperity/event_driven.hpp"

#include <functional>
#include <string>
#include <vector>

using namespace demefg;
using namespace demefg::cases;
using demefg::verification::rejects;

namespace {

void setup_with(const std::string& name, const std::string& value) {
    Parameters p = asperity_parameters();
    p.set(name, value);
    asperity_setup(p);
}

} // namespace

BOOST_AUTO_TEST_CASE(
    non_physical_parameters_are_rejected_naming_the_range,
    *boost::unit_test::description(
        "negative radii, gap_ratio < 0 and e outside [0, 1] are refused naming the range.")) {
    rejects<UsageError>([] { setup_with("radius", "-0.3"); }, {"radius", "-0.3", "(0, inf)"});
    rejects<UsageError>([] { setup_with("base_radius", "-0.05"); },
                        {"base_radius", "-0.05", "(0, inf)"});
    rejects<UsageError>([] { setup_with("gap_ratio", "-0.1"); }, {"gap_ratio", "-0.1", "[0, inf)"});
    rejects<UsageError>([] { setup_with("restitution_coefficient", "1.5"); },
                        {"restitution_coefficient", "1.5", "[0, 1]"});
    rejects<UsageError>([] { setup_with("damping_ratio", "0.95"); }, {"damping_ratio", "0.95"});
    rejects<UsageError>([] { setup_with("dt", "0.01"); }, {"dt", "0.01", "central-difference"});
}

BOOST_AUTO_TEST_CASE(too_few_base_discs_are_rejected,
                     *boost::unit_test::description(
                         "fewer than three base discs, or a fractional count, is refused.")) {
    rejects<UsageError>([] { setup_with("base_count", "2"); }, {"base_count", "2", "[3, 1e+05]"});
    rejects<UsageError>([] { setup_with("base_count", "7.5"); }, {"base_count", "7.5"});
}

BOOST_AUTO_TEST_CASE(
    travel_past_the_last_base_disc_is_reported,
    *boost::unit_test::description(
        "a surface too short for the travel (6 base discs at v0 = 0.5 m/s) is the outcome "
        "'leaves' from both engines, with the time it passes the last base disc, not a rest "
        "position; both see it at the same time to within the DEM's overlap error (5 %).")) {
    Parameters p = asperity_parameters();
    p.set("base_count", "6");
    const AsperitySetup s = asperity_setup(p);
    const AsperityMeasurement o = run_asperity_oracle(s), d = run_asperity_dem(s);
    BOOST_TEST((o.outcome == TravelOutcome::leaves));
    BOOST_TEST((d.outcome == TravelOutcome::leaves));
    BOOST_TEST(o.rest_x >= s.base_radius + 5 * s.spacing); // the top of the last disc
    // The DEM differs from the hard disc by its overlaps and contact durations: its RMS vx
    // error at G = 100 GPa is 0.012 m/s over the first second (asperity.overlap_convergence),
    // 2.4 % of v0 = 0.5 m/s, so the travel time to the end differs by a few per cent; 5 %
    // allowed (measured: 1.118 s DEM, 1.095 s oracle, 2.1 %).
    BOOST_TEST(std::abs(o.time_to_rest - d.time_to_rest) < 0.05 * o.time_to_rest);
}

BOOST_AUTO_TEST_CASE(
    start_overlapping_a_base_disc_is_rejected,
    *boost::unit_test::description(
        "a start that overlaps a base disc is refused by the oracle, naming the disc.")) {
    Parameters p = asperity_parameters();
    oracle::AsperityInput in = asperity_oracle_input(asperity_setup(p));
    in.start_y -= 1e-3;
    rejects<std::invalid_argument>([&] { oracle::solve_asperity_event_driven(in); },
                                   {"start", "overlaps base disc 0"});
}

BOOST_AUTO_TEST_CASE(
    mixed_surface_parameters_are_checked,
    *boost::unit_test::description(
        "a distribution parameter with surface=even, a fractional or negative seed and a negative "
        "deviation are refused naming the parameter; the same seed gives the same surface.")) {
    rejects<UsageError>([] { setup_with("seed", "3"); }, {"seed", "3", "surface=mixed only"});
    rejects<UsageError>([] { setup_with("gap_ratio_sd", "0.1"); },
                        {"gap_ratio_sd", "0.1", "surface=mixed only"});
    const auto mixed_with = [](const std::string& name, const std::string& value) {
        Parameters p = asperity_parameters();
        p.set("surface", "mixed");
        p.set(name, value);
        return asperity_setup(p);
    };
    rejects<UsageError>([&] { mixed_with("seed", "2.5"); }, {"seed", "2.5", "integers"});
    rejects<UsageError>([&] { mixed_with("seed", "-1"); }, {"seed", "-1"});
    rejects<UsageError>([&] { mixed_with("base_radius_sd", "-0.001"); },
                        {"base_radius_sd", "-0.001", "[0, inf)"});
    const AsperitySetup a = mixed_with("seed", "11"), b = mixed_with("seed", "11"),
                        c = mixed_with("seed", "12");
    BOOST_TEST(a.surface.centre_x == b.surface.centre_x);
    BOOST_TEST(a.surface.radius == b.surface.radius);
    BOOST_TEST(a.surface.radius != c.surface.radius);
}
