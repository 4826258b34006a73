// Bad input to the demefg program: every case gets one line on stderr naming the parameter,
// its value and the allowed range, exit status 2, and no output written.
#define BOOST_TEST_MODULE cli_bad_input
#include <boost/test/unit_test.hpp>

#include "verification/support/cli_runner.hpp"

#include <string>

namespace {

using demefg::verification::CliOutcome;
using demefg::verification::line_count;
using demefg::verification::run_demefg;

// One line naming `expected` (the parameter or the token at fault), status 2, nothing written.
void expect_rejected(const std::string& args, const std::string& expected) {
    const CliOutcome o = run_demefg(args);
    BOOST_TEST_CONTEXT("demefg " << args << " -> " << o.stderr_text) {
        BOOST_TEST(o.status == 2);
        BOOST_TEST(line_count(o.stderr_text) == 1u);
        BOOST_TEST(o.stderr_text.find(expected) != std::string::npos);
        BOOST_TEST(!o.wrote_output);
    }
}

} // namespace

// Requirement: an unknown case or command is refused, naming it and the known ones.
BOOST_AUTO_TEST_CASE(unknown_case_is_refused_with_the_list_of_cases) {
    expect_rejected("run no_such_case", "no_such_case");
    expect_rejected("oracle no_such_case", "restitution");
}

// Requirement: an unknown parameter or option is refused, naming it.
BOOST_AUTO_TEST_CASE(unknown_parameter_or_option_is_refused) {
    expect_rejected("run restitution --set no_such_parameter=1", "no_such_parameter");
    expect_rejected("run restitution --set radius", "radius");
    expect_rejected("run restitution --frobnicate", "--frobnicate");
    expect_rejected("run restitution --vtk -3", "--vtk");
    expect_rejected("run restitution --vtk 10 --set radius=-1", "radius");
}

// Requirement: a malformed number is refused with the allowed range.
BOOST_AUTO_TEST_CASE(malformed_numbers_are_refused) {
    for (const char* v : {"abc", "1e", "0.005m", "nan", "inf", ""})
        expect_rejected(std::string("run restitution --set radius=") + v, "radius");
}

// Requirement: radius <= 0 and density <= 0 are outside (0, inf).
BOOST_AUTO_TEST_CASE(non_positive_radius_and_density_are_refused) {
    expect_rejected("run restitution --set radius=0", "(0, inf)");
    expect_rejected("run restitution --set radius=-0.005", "radius");
    expect_rejected("oracle restitution --set density=0", "density");
    expect_rejected("run restitution --set density=-2600", "density");
}

// Requirement: damping_ratio < 0 is refused; with tension=full the damping ratio must stay
// below the value at which the contact never separates (1 linear, sqrt(5/6) Hertz tangent).
BOOST_AUTO_TEST_CASE(damping_ratio_outside_its_range_is_refused) {
    expect_rejected("run restitution --set damping_ratio=-0.1", "damping_ratio");
    expect_rejected("run restitution --set damping_ratio=1", "[0, 1)");
    expect_rejected("oracle restitution --set model=hertz --set damping_ratio=0.95", "0.912");
    const CliOutcome ok =
        run_demefg("run restitution --set damping_ratio=1.5 --set tension=no_tension");
    BOOST_TEST(ok.status == 0);
}

// Requirement: poisson_ratio outside (-1, 0.5] is refused; 0.5 (incompressible) is valid.
BOOST_AUTO_TEST_CASE(poisson_ratio_outside_its_range_is_refused_and_one_half_accepted) {
    expect_rejected("run restitution --set model=hertz --set poisson_ratio=0.6", "(-1, 0.5]");
    expect_rejected("run restitution --set model=hertz --set poisson_ratio=-1", "poisson_ratio");
    const CliOutcome ok = run_demefg("run restitution --set model=hertz --set poisson_ratio=0.5");
    BOOST_TEST(ok.status == 0);
    BOOST_TEST(ok.wrote_output);
}

// Requirement: a time step above the central-difference limit is refused before running.
BOOST_AUTO_TEST_CASE(time_step_above_the_stable_limit_is_refused) {
    // Linear, zeta = 0.1: dt_crit / (pi sqrt(m/k)) = (2/pi)(sqrt(1.01) - 0.1) = 0.573.
    expect_rejected("run restitution --set dt_fraction=0.6", "dt_fraction");
    expect_rejected("run restitution --set dt_fraction=1.5", "dt_fraction");
    const CliOutcome ok = run_demefg("run restitution --set dt_fraction=0.5");
    BOOST_TEST(ok.status == 0);
}

// Requirement: inconsistent geometry and stiffness settings are refused.
BOOST_AUTO_TEST_CASE(inconsistent_settings_are_refused) {
    expect_rejected("run restitution --set drop_height=0.004", "drop_height");
    expect_rejected("run restitution --set normal_stiffness=1e5 --set effective_modulus=1e7",
                    "normal_stiffness");
    expect_rejected("run restitution --set model=maxwell", "model");
    // A unit-thickness disc with G = 3e7 Pa: elastic peak overlap 2.8 mm > r/2 = 2.5 mm.
    expect_rejected("run restitution --set dimension=2 --set model=hertz --set damping_ratio=0",
                    "shear_modulus");
}
