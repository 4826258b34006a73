// The packing case (cases/packing/) against statics, its determinism and its LAMMPS export's
// mapping (label verification):
//  - the columns' start is a static equilibrium built from the law (each grain on the one
//    below at the overlap carrying its weight and all above): the kernel must hold it, the
//    floor carrying the bed's weight sum m g (computed here from the radii, density and
//    g), the grains staying at rest;
//  - a pour from the lattice comes to rest with the walls carrying the weight;
//  - a run repeated gives the same numbers bit for bit;
//  - the export writes the masses and the contact constants the law gives (computed here from
//    the parameters, not read from the kernel), and refuses the viscous dashpot of constant
//    zeta on grains of unequal mass, which LAMMPS's gran/hooke cannot express.
#define BOOST_TEST_MODULE packing_case
#include <boost/test/unit_test.hpp>

#include "cases/packing/case.hpp"

#include <cmath>
#include <cstring>
#include <regex>
#include <sstream>
#include <string>

using namespace demefg::cases;

namespace {

Parameters with(std::initializer_list<std::pair<const char*, std::string>> settings) {
    Parameters p = packing_parameters();
    for (const auto& [name, value] : settings)
        p.set(name, value);
    p.check_applicability();
    return p;
}

/// The bed's weight from the parameters: the radii are the scene's (seeded), the mass is the
/// sphere's (4/3) pi r^3 rho or the disc's pi r^2 t rho, written out here.
double weight_of(const PackingSetup& s) {
    double w = 0;
    auto add = [&](const auto& scene) {
        for (double r : scene.particles.radius)
            w += s.gravity * s.density *
                 (s.dimension == 3 ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r * s.thickness);
    };
    if (s.dimension == 3)
        add(packing_scene<3>(s));
    else
        add(packing_scene<2>(s));
    return w;
}

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    columns_hold_their_static_equilibrium,
    *boost::unit_test::description(
        "the columns' start (3D and 2D, frictional and frictionless) run 1000 steps: the floor "
        "carries the weight sum m g to 1e-6, the side walls nothing, no grain moves faster "
        "than 1e-6 m/s.")) {
    for (const char* dimension : {"3", "2"})
        for (const char* tangential : {"linear_history", "none"}) {
            BOOST_TEST_CONTEXT("dimension " << dimension << ", " << tangential) {
                const PackingSetup s = packing_setup(with({{"dimension", dimension},
                                                           {"start", "columns"},
                                                           {"particles", "2000"},
                                                           {"tangential", tangential}}));
                const PackingMeasurement m = run_packing_dem(s, 0, "");
                const double w = weight_of(s);
                // Round-off: a grain's overlap is z_below + r_below + r - z, each z ~ 0.1 m
                // known to ulp ~ 1.4e-17 m, against the top grain's overlap m g / k ~ 7e-12 m:
                // 2e-6 relative there, 1/layers of it at the floor, whose contacts carry the
                // columns (40 layers): 5e-8. The bound 1e-6 leaves a factor 20.
                BOOST_TEST(std::abs(m.floor_force - w) <= 1e-6 * w);
                BOOST_TEST(std::abs(m.side_wall_force) <= 1e-6 * w);
                // Out of balance by at most 2e-6 of its weight, a grain moves at most
                // 2e-6 g t = 2.4e-9 m/s in the run's 1.2e-4 s; 1e-6 m/s is far above that and
                // far below any motion of a column that gave way (g t = 1.2e-3 m/s).
                BOOST_TEST(m.largest_speed <= 1e-6);
                BOOST_TEST(m.grain_contacts + m.wall_contacts >= long(s.particles));
            }
        }
}

BOOST_AUTO_TEST_CASE(
    a_pour_comes_to_rest_on_the_walls,
    *boost::unit_test::description(
        "120 discs poured from the lattice into a 30 mm box settle in 0.25 s: the floor and the "
        "side walls carry the weight sum m g to 1 %, the bed is denser than the lattice.")) {
    const PackingSetup s = packing_setup(with(
        {{"dimension", "2"}, {"particles", "120"}, {"box_width", "0.03"}, {"duration", "0.25"}}));
    const PackingMeasurement m = run_packing_dem(s, 0, "");
    const double w = weight_of(s);
    BOOST_TEST_MESSAGE("walls carry "
                       << (m.floor_force + m.side_wall_force) / w << " of the weight (floor "
                       << m.floor_force / w << "), largest speed " << m.largest_speed
                       << " m/s, solid fraction " << m.solid_fraction << ", coordination "
                       << m.coordination);
    // At rest the walls carry the weight exactly; what is left is sum m a of the grains still
    // moving. 1 % is the case's own warning level for "not at rest".
    BOOST_TEST(std::abs(m.floor_force + m.side_wall_force - w) <= 0.01 * w);
    // The lattice (2.2 r_max spacing vertically, 30/11 mm across) fills 0.4 of the plane;
    // a settled bed of discs fills 0.75-0.85.
    BOOST_TEST(m.solid_fraction > 0.7);
}

BOOST_AUTO_TEST_CASE(
    a_run_repeated_gives_the_same_numbers_bit_for_bit,
    *boost::unit_test::description(
        "a 3D pour of 200 grains run twice for 3000 steps: bed height, kinetic energy, floor "
        "force, contacts identical bit for bit.")) {
    const PackingSetup s = packing_setup(with({{"particles", "200"}, {"duration", "3.6e-4"}}));
    const PackingMeasurement a = run_packing_dem(s, 0, ""), b = run_packing_dem(s, 0, "");
    BOOST_TEST(same_bits(a.bed_height, b.bed_height));
    BOOST_TEST(same_bits(a.kinetic_energy, b.kinetic_energy));
    BOOST_TEST(same_bits(a.floor_force, b.floor_force));
    BOOST_TEST(a.grain_contacts == b.grain_contacts);
    BOOST_TEST(a.kinetic_energy > 0.0);
}

BOOST_AUTO_TEST_CASE(
    the_export_writes_the_laws_constants_and_masses,
    *boost::unit_test::description(
        "export of equal grains with the viscous dashpot: gamma_n = 2 zeta sqrt(k/m_eff) with "
        "k the series stiffness and m_eff = m/2 (pairs), m (walls); every grain's LAMMPS mass "
        "density (4/3) pi r^3 equals the sphere's or the disc's mass; unequal grains with the "
        "viscous dashpot refused naming damping.")) {
    for (const char* dimension : {"3", "2"}) {
        const Parameters p = with({{"dimension", dimension},
                                   {"particles", "100"},
                                   {"radius_min", "0.00125"},
                                   {"radius_max", "0.00125"}});
        const auto files = packing_lammps_export(p);
        BOOST_REQUIRE(files.size() == 2u);
        const double r = 0.00125, rho = 2650, zeta = 0.7, t = 2.5e-3;
        const double m =
            dimension[0] == '3' ? 4.0 / 3.0 * M_PI * r * r * r * rho : M_PI * r * r * t * rho;
        const double k_pair = 5.9e7 / 2, k_wall = 1.0 / (1.0 / 5.9e7 + 1.0 / 1e8);
        std::smatch match;
        const std::regex pair("pair_style +gran/hooke/history ([^ ]+) ([^ ]+) ([^ ]+) ([^ ]+) "
                              "([^ ]+)");
        BOOST_REQUIRE(std::regex_search(files[0].text, match, pair));
        BOOST_TEST(std::stod(match[1]) == k_pair, boost::test_tools::tolerance(1e-15));
        BOOST_TEST(std::stod(match[2]) == k_pair, boost::test_tools::tolerance(1e-15));
        // the masses here and the kernel's differ in round-off only
        BOOST_TEST(std::stod(match[3]) == 2 * zeta * std::sqrt(k_pair / (m / 2)),
                   boost::test_tools::tolerance(1e-14));
        BOOST_TEST(std::stod(match[5]) == 0.55, boost::test_tools::tolerance(1e-15));
        const std::regex floor("fix +floor all wall/gran hooke/history ([^ ]+) ([^ ]+) ([^ ]+) "
                               "[^ ]+ ([^ ]+)");
        BOOST_REQUIRE(std::regex_search(files[0].text, match, floor));
        BOOST_TEST(std::stod(match[1]) == k_wall, boost::test_tools::tolerance(1e-15));
        BOOST_TEST(std::stod(match[3]) == 2 * zeta * std::sqrt(k_wall / m),
                   boost::test_tools::tolerance(1e-14));
        BOOST_TEST(std::stod(match[4]) == 0.2, boost::test_tools::tolerance(1e-15));
        // data: "id type diameter density x y z"
        std::istringstream data(files[1].text.substr(files[1].text.find("Atoms # sphere")));
        std::string line;
        std::getline(data, line);
        int atoms = 0;
        while (std::getline(data, line)) {
            if (line.empty()) continue;
            std::istringstream row(line);
            int id, type;
            double diameter, density;
            row >> id >> type >> diameter >> density;
            BOOST_TEST(diameter == 2 * r, boost::test_tools::tolerance(1e-15));
            BOOST_TEST(density * 4.0 / 3.0 * M_PI * r * r * r == m,
                       boost::test_tools::tolerance(1e-14));
            ++atoms;
        }
        BOOST_TEST(atoms == 100);
    }
    BOOST_CHECK_EXCEPTION(packing_lammps_export(with({{"particles", "100"}})), UsageError,
                          [](const UsageError& e) {
                              return std::string(e.what()).find("damping") != std::string::npos;
                          });
}
