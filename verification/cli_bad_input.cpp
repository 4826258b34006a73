// Bad input to the demefg program: every case gets one line on stderr naming the parameter,
// its value and the allowed range, exit status 2, and no output written.
#define BOOST_TEST_MODULE cli_bad_input
#include <boost/test/unit_test.hpp>

#include "verification/support/cli_runner.hpp"

#include <string>

namespace {

using demefg::verification::CliOutcome;
using demefg::verification::expect_refused;
using demefg::verification::run_demefg;

} // namespace

BOOST_AUTO_TEST_CASE(unknown_case_is_refused_with_the_list_of_cases,
                     *boost::unit_test::description(
                         "an unknown case or command is refused, naming it and the known ones.")) {
    expect_refused("run no_such_case", "no_such_case");
    expect_refused("oracle no_such_case", "restitution");
}

BOOST_AUTO_TEST_CASE(
    unknown_parameter_or_option_is_refused,
    *boost::unit_test::description("an unknown parameter or option is refused, naming it.")) {
    expect_refused("run restitution --set no_such_parameter=1", "no_such_parameter");
    expect_refused("run restitution --set radius", "radius");
    expect_refused("run restitution --frobnicate", "--frobnicate");
    expect_refused("run restitution --vtk -3", "--vtk");
    expect_refused("run restitution --vtk 10 --set radius=-1", "radius");
}

BOOST_AUTO_TEST_CASE(
    malformed_numbers_are_refused,
    *boost::unit_test::description("a malformed number is refused with the allowed range.")) {
    for (const char* v : {"abc", "1e", "0.005m", "nan", "inf", ""})
        expect_refused(std::string("run restitution --set radius=") + v, "radius");
}

BOOST_AUTO_TEST_CASE(
    lenient_number_forms_are_refused,
    *boost::unit_test::description(
        "hexadecimal, leading or trailing white space, a decimal comma, an overflow and an "
        "underflow are refused naming the parameter (one grammar for every number); --vtk takes "
        "decimal digits only.")) {
    expect_refused("run cantilever-efg --set nodes_x=0x10", "nodes_x");
    expect_refused("run restitution --set 'radius= 0.005'", "not a decimal number");
    expect_refused("run restitution --set 'radius=0.005 '", "not a decimal number");
    expect_refused("run restitution --set radius=0,005", "radius");
    expect_refused("run restitution --set density=1e400", "overflows");
    expect_refused("run restitution --set radius=1e-400", "underflows");
    expect_refused("run restitution --vtk ' 3'", "--vtk");
    expect_refused("run restitution --vtk 0x3", "--vtk");
}

BOOST_AUTO_TEST_CASE(
    non_positive_radius_and_density_are_refused,
    *boost::unit_test::description("radius <= 0 and density <= 0 are outside (0, inf).")) {
    expect_refused("run restitution --set radius=0", "(0, inf)");
    expect_refused("run restitution --set radius=-0.005", "radius");
    expect_refused("oracle restitution --set density=0", "density");
    expect_refused("run restitution --set density=-2600", "density");
}

BOOST_AUTO_TEST_CASE(
    damping_ratio_outside_its_range_is_refused,
    *boost::unit_test::description(
        "damping_ratio < 0 is refused; with tension=full the damping ratio must stay below the "
        "value at which the contact never separates (1 linear, sqrt(5/6) Hertz tangent).")) {
    expect_refused("run restitution --set damping_ratio=-0.1", "damping_ratio");
    expect_refused("run restitution --set damping_ratio=1", "[0, 1)");
    expect_refused("oracle restitution --set model=hertz --set damping_ratio=0.95", "0.912");
    const CliOutcome ok =
        run_demefg("run restitution --set damping_ratio=1.5 --set tension=no_tension");
    BOOST_TEST(ok.status == 0);
}

BOOST_AUTO_TEST_CASE(
    poisson_ratio_outside_its_range_is_refused_and_one_half_accepted,
    *boost::unit_test::description(
        "poisson_ratio outside (-1, 0.5] is refused; 0.5 (incompressible) is valid.")) {
    expect_refused("run restitution --set model=hertz --set poisson_ratio=0.6", "(-1, 0.5]");
    expect_refused("run restitution --set model=hertz --set poisson_ratio=-1", "poisson_ratio");
    const CliOutcome ok = run_demefg("run restitution --set model=hertz --set poisson_ratio=0.5");
    BOOST_TEST(ok.status == 0);
    BOOST_TEST(ok.wrote_output);
}

BOOST_AUTO_TEST_CASE(
    time_step_above_the_stable_limit_is_refused,
    *boost::unit_test::description(
        "a time step above the central-difference limit is refused before running.")) {
    // Linear, zeta = 0.1: dt_crit / (pi sqrt(m/k)) = (2/pi)(sqrt(1.01) - 0.1) = 0.573.
    expect_refused("run restitution --set dt_fraction=0.6", "dt_fraction");
    expect_refused("run restitution --set dt_fraction=1.5", "dt_fraction");
    const CliOutcome ok = run_demefg("run restitution --set dt_fraction=0.5");
    BOOST_TEST(ok.status == 0);
}

BOOST_AUTO_TEST_CASE(
    inconsistent_settings_are_refused,
    *boost::unit_test::description("inconsistent geometry and stiffness settings are refused.")) {
    expect_refused("run restitution --set drop_height=0.004", "drop_height");
    expect_refused("run restitution --set normal_stiffness=1e5 --set effective_modulus=1e7",
                   "normal_stiffness");
    expect_refused("run restitution --set model=maxwell", "model");
    // A unit-thickness disc with G = 3e7 Pa: elastic peak overlap 2.8 mm > r/2 = 2.5 mm.
    expect_refused("run restitution --set dimension=2 --set model=hertz --set damping_ratio=0",
                   "shear_modulus");
}

BOOST_AUTO_TEST_CASE(
    parameters_that_do_not_apply_are_refused,
    *boost::unit_test::description(
        "a parameter that the chosen model would ignore is refused naming it and the model it "
        "belongs to: model=hertz with normal_stiffness or effective_modulus, linear with "
        "shear_modulus, dimension=3 with thickness, a viscous dashpot with stiffness_damping, "
        "drop_height with impact_velocity; for cantilever-efg dt or newmark_beta with "
        "analysis=static, nitsche_factor with penalty enforcement.")) {
    expect_refused("run restitution --set model=hertz --set normal_stiffness=1e5",
                   "normal_stiffness applies only with model=linear");
    expect_refused("run restitution --set model=hertz --set effective_modulus=1e7", "model=linear");
    expect_refused("oracle restitution --set shear_modulus=3e7", "model=hertz");
    expect_refused("run restitution --set thickness=0.01", "dimension=2");
    expect_refused("run restitution --set stiffness_damping=1e-4",
                   "dashpot=stiffness_proportional");
    expect_refused("run restitution --set impact_velocity=1 --set drop_height=0.3", "drop_height");
    expect_refused("run restitution --set normal_stiffness=1e5 --set effective_modulus=1e7",
                   "effective_modulus");
    expect_refused("run cantilever-efg --set dt=1e-4", "analysis=dynamic");
    expect_refused("run cantilever-efg --set analysis=modal --set newmark_beta=0.3",
                   "newmark_beta");
    expect_refused("run cantilever-efg --set nitsche_factor=50", "enforcement=nitsche");
}

BOOST_AUTO_TEST_CASE(
    the_nine_disc_plate_refuses_what_its_coupling_cannot_run,
    *boost::unit_test::description(
        "nine-disc with the EFG plate: average acceleration with the contact dashpot, an EFG "
        "step above the coupled contact's estimate (E = 1e10 at the thesis's step), substeps "
        "that do not divide the run, the perturbed layout, too few plate nodes: refused naming "
        "the parameter.")) {
    expect_refused("run nine-disc --set left_wall=efg_plate --set newmark=average", "newmark");
    expect_refused("run nine-disc --set left_wall=efg_plate --set newmark=dissipative "
                   "--set newmark_gamma=0.55",
                   "newmark");
    expect_refused("run nine-disc --set left_wall=efg_plate --set plate_youngs_modulus=1e10",
                   "time_step x substeps");
    expect_refused("run nine-disc --set left_wall=efg_plate --set substeps=7", "substeps");
    expect_refused("run nine-disc --set left_wall=efg_plate --set layout=perturbed", "left_wall");
    expect_refused("run nine-disc --set left_wall=efg_plate --set plate_nodes_x=1",
                   "plate_nodes_x");
    expect_refused("oracle nine-disc --set left_wall=efg_plate --set plate_supports=fixed",
                   "plate_supports");
}

BOOST_AUTO_TEST_CASE(
    packing_and_its_lammps_export_refuse_bad_input,
    *boost::unit_test::description(
        "packing: a count above the memory cap (with its estimate), a time step at the stable "
        "limit, radius_max below radius_min, a box narrower than one grain; export: a case "
        "without one, a target other than lammps, the viscous dashpot on unequal grains; the "
        "restitution export: the viscous dashpot on a Hertz spring.")) {
    expect_refused("run packing --set particles=1e8", "GiB");
    expect_refused("run packing --set time_step=1e-6", "time_step");
    expect_refused("run packing --set radius_max=1e-3", "radius_max");
    expect_refused("run packing --set box_width=0.002", "box_width");
    expect_refused("run packing --set particles=10", "particles");
    expect_refused("export lammps asperity", "cases with one: restitution, packing");
    expect_refused("export lammps restitution --set model=hertz", "dashpot");
    expect_refused("export vtk packing", "lammps");
    expect_refused("export lammps packing", "damping");
    expect_refused("export lammps packing --set particles=2.5", "particles");
    const CliOutcome ok =
        run_demefg("export lammps packing --set damping=mass_velocity --set particles=50");
    BOOST_TEST(ok.status == 0);
    BOOST_TEST(ok.wrote_output);
    const CliOutcome hertz =
        run_demefg("export lammps restitution --set model=hertz --set "
                   "dashpot=stiffness_proportional --set stiffness_damping=1e-6");
    BOOST_TEST(hertz.status == 0);
    BOOST_TEST(hertz.wrote_output);
}
