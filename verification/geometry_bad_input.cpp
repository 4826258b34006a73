// Bad input to contact detection: a clear std::invalid_argument naming the particle, the
// value and the allowed range — never a silent empty contact list.
#define BOOST_TEST_MODULE geometry_bad_input
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "geometry/broad_phase.hpp"

#include <limits>
#include <string>

using namespace demefg;

namespace {

/// Building the broad phase throws std::invalid_argument with a one-line message containing
/// every one of `words`.
void rejects_build(std::vector<Vec<2>> x, std::vector<double> r, std::vector<std::string> words) {
    std::vector<unsigned char> fixed(x.size(), 0);
    geometry::BroadPhase<2> bp;
    demefg::verification::rejects([&] { bp.build(x, r, fixed); }, words);
}

const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

} // namespace

BOOST_AUTO_TEST_CASE(
    non_finite_coordinates_are_rejected_by_name,
    *boost::unit_test::description(
        "a non-finite centre coordinate is rejected naming particle, value and range.")) {
    rejects_build({{0, 0}, {not_a_number, 0}}, {1e-3, 1e-3}, {"particle 1", "nan", "finite"});
    rejects_build({{0, 0}, {0, infinity}}, {1e-3, 1e-3}, {"particle 1", "inf", "finite"});
}

BOOST_AUTO_TEST_CASE(
    bad_radii_are_rejected_by_name,
    *boost::unit_test::description(
        "non-finite or non-positive radii are rejected naming particle, value, range.")) {
    rejects_build({{0, 0}, {1, 0}}, {1e-3, 0.0}, {"particle 1", "radius 0", "> 0"});
    rejects_build({{0, 0}, {1, 0}}, {-2e-3, 1e-3}, {"particle 0", "-0.002", "> 0"});
    rejects_build({{0, 0}, {1, 0}}, {not_a_number, 1e-3}, {"particle 0", "nan", "finite"});
    rejects_build({{0, 0}, {1, 0}}, {infinity, 1e-3}, {"particle 0", "inf", "finite"});
}

BOOST_AUTO_TEST_CASE(mismatched_arrays_are_rejected,
                     *boost::unit_test::description(
                         "arrays of different lengths are rejected, not read out of bounds.")) {
    rejects_build({{0, 0}, {1, 0}}, {1e-3}, {"2 centres", "1 radii"});
}

BOOST_AUTO_TEST_CASE(
    large_scenes_reject_a_single_bad_particle,
    *boost::unit_test::description(
        "the grid path rejects bad input too (a large scene, one bad particle late).")) {
    std::vector<Vec<2>> x;
    std::vector<double> r;
    for (int i = 0; i < 5000; ++i) {
        x.push_back(Vec<2>(1e-3 * i, 0.0));
        r.push_back(1e-3);
    }
    r[4321] = -1.0;
    rejects_build(x, r, {"particle 4321", "radius -1"});
}

BOOST_AUTO_TEST_CASE(solver_refuses_a_scene_with_a_bad_particle,
                     *boost::unit_test::description(
                         "the solver refuses a scene with a bad particle at construction.")) {
    using namespace demefg::dem;
    Scene<3> scene;
    // A valid material (k = 2e3 N/m per sphere, a pair's series k 1e3 N/m; zeta = 0), so only
    // the bad particle can be refused.
    Material grain;
    grain.normal_stiffness = 2e3;
    scene.materials = {grain};
    scene.particles.add(Vec<3>::Zero(), Vec<3>::Zero(), 1e-3, 1e-3);
    scene.particles.add(Vec<3>(not_a_number, 0, 0), Vec<3>::Zero(), 1e-3, 1e-3);
    SolverOptions o;
    o.dt = 1e-6;
    using Model = ContactModel<normal::Hooke, damping::Viscous>;
    bool named = false;
    try {
        Solver<3, Model> solver(scene, Model{}, o);
    } catch (const std::invalid_argument& e) {
        named = std::string(e.what()).find("particle 1") != std::string::npos;
    }
    BOOST_TEST(named);
}
