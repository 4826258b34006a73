// Unit tests of the wall interface: a triangle mesh counts one contact per physical contact
// (flat face near a diagonal, convex ridge and apex, concave crease), refuses degenerate
// triangles; walls are in the broad phase (a far particle is not listed, an approaching wall
// is found the step it touches, as by testing every wall every step); a rotating wall's
// material velocity; a polyline wall through the solver.
#define BOOST_TEST_MODULE dem_walls
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"

#include <cmath>

using namespace demefg;
using namespace demefg::dem;
using demefg::verification::within;

namespace {

std::size_t mesh_contacts(const TriangleMeshWall& mesh, const Vec<3>& centre, double radius) {
    std::vector<WallContact<3>> out;
    mesh.touch(centre, radius, out);
    return out.size();
}

} // namespace

BOOST_AUTO_TEST_CASE(
    a_triangle_mesh_counts_each_physical_contact_once,
    *boost::unit_test::description(
        "a sphere on a square of two triangles near their shared diagonal touches once; on a "
        "convex ridge (two faces at 160 degrees) once, with the normal from the ridge; at the apex "
        "of a six-triangle pyramid once; in a concave crease (faces at 90 degrees) twice, one "
        "contact per face.")) {
    const double r = 0.01;
    // Flat square z = 0, split along the diagonal x = y.
    const TriangleMeshWall square(
        {Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(1, 1, 0), Vec<3>(0, 1, 0)},
        {{0, 1, 2}, {0, 2, 3}});
    BOOST_TEST(mesh_contacts(square, Vec<3>(0.5, 0.503, 0.009), r) == 1u);
    BOOST_TEST(mesh_contacts(square, Vec<3>(0.5, 0.5, 0.009), r) == 1u);
    // Convex ridge along y at x = 0, faces sloping down by 10 degrees either side.
    const double s = std::tan(10.0 * M_PI / 180.0);
    const TriangleMeshWall ridge({Vec<3>(-1, 0, -s), Vec<3>(0, 0, 0), Vec<3>(0, 1, 0),
                                  Vec<3>(-1, 1, -s), Vec<3>(1, 0, -s), Vec<3>(1, 1, -s)},
                                 {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}});
    std::vector<WallContact<3>> out;
    ridge.touch(Vec<3>(0, 0.5, 0.009), r, out);
    BOOST_TEST(out.size() == 1u);
    if (!out.empty()) BOOST_TEST(within(out[0].geometry.normal.z(), 1.0, 1e-12));
    // Apex of a hexagonal pyramid.
    std::vector<Vec<3>> v = {Vec<3>(0, 0, 0.2)};
    std::vector<std::array<int, 3>> t;
    for (int k = 0; k < 6; ++k)
        v.push_back(Vec<3>(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0));
    for (int k = 0; k < 6; ++k)
        t.push_back({0, 1 + k, 1 + (k + 1) % 6});
    const TriangleMeshWall pyramid(v, t);
    BOOST_TEST(mesh_contacts(pyramid, Vec<3>(0, 0, 0.2 + 0.009), r) == 1u);
    // Concave crease: floor z = 0 (x > 0) and wall x = 0 (z > 0).
    const TriangleMeshWall crease({Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(1, 1, 0),
                                   Vec<3>(0, 1, 0), Vec<3>(0, 0, 1), Vec<3>(0, 1, 1)},
                                  {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}});
    BOOST_TEST(mesh_contacts(crease, Vec<3>(0.009, 0.5, 0.009), r) == 2u);
}

BOOST_AUTO_TEST_CASE(
    degenerate_walls_are_refused_naming_the_feature,
    *boost::unit_test::description(
        "a triangle with collinear vertices, a vertex index out of range, a polyline of one "
        "vertex and a plane with a non-unit normal are refused, naming the triangle, the index "
        "or the wall.")) {
    auto what = [](auto&& make) -> std::string {
        try {
            make();
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "";
    };
    BOOST_TEST(
        what([] {
            TriangleMeshWall({Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(2, 0, 0)}, {{0, 1, 2}});
        }).find("triangle 0 is degenerate") != std::string::npos);
    BOOST_TEST(
        what([] {
            TriangleMeshWall({Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(0, 1, 0)}, {{0, 1, 3}});
        }).find("vertex index 3") != std::string::npos);
    BOOST_TEST(what([] { PolylineWall({Vec<2>(0, 0)}); }).find("at least 2") != std::string::npos);
    BOOST_TEST(what([] { PlaneWall<3>(Vec<3>::Zero(), Vec<3>(0, 0, 2)); }).find("unit length") !=
               std::string::npos);
}

BOOST_AUTO_TEST_CASE(
    walls_are_in_the_broad_phase,
    *boost::unit_test::description(
        "a particle far from every wall is not listed against any; a wall moving towards a "
        "particle triggers list builds and the contact opens at the same step, with the same "
        "overlap, as with a zero skin (every wall tested at every step).")) {
    auto run = [](double skin_fraction, long& builds, std::size_t& far_listed) {
        Scene<3> scene;
        Material grain, wall;
        grain.normal_stiffness = 1e5;
        scene.materials = {grain, wall};
        scene.particles.add(Vec<3>(0, 0, 0.05), Vec<3>::Zero(), 0.005, 1e-3);
        scene.particles.add(Vec<3>(0.5, 0, 0.5), Vec<3>::Zero(), 0.005, 1e-3); // far away
        scene.add_plane(Vec<3>::Zero(), Vec<3>::UnitZ(), Vec<3>(0, 0, 0.2), 1);
        SolverOptions o;
        o.dt = 1e-5;
        o.skin_fraction = skin_fraction;
        Solver<3, ContactModel<normal::Hooke, damping::None>> solver(scene, {}, o);
        long touch = -1;
        double overlap = 0;
        for (int n = 0; n < 40000 && touch < 0; ++n) {
            solver.step();
            far_listed = 0;
            for (const auto& [i, w] : solver.wall_pairs())
                far_listed += i == 1 ? 1u : 0u;
            if (!solver.contacts().empty()) {
                touch = solver.step_count();
                overlap = solver.contacts()[0].overlap;
            }
        }
        builds = solver.pair_list_builds();
        return std::pair<long, double>(touch, overlap);
    };
    long builds_skin = 0, builds_zero = 0;
    std::size_t far_skin = 0, far_zero = 0;
    const auto with_skin = run(0.2, builds_skin, far_skin);
    const auto every_step = run(0.0, builds_zero, far_zero);
    BOOST_TEST(with_skin.first > 0);
    BOOST_TEST(with_skin.first == every_step.first);
    BOOST_TEST(with_skin.second == every_step.second);
    BOOST_TEST(far_skin == 0u);
    BOOST_TEST(builds_skin > 1);
    BOOST_TEST(builds_skin < builds_zero);
}

BOOST_AUTO_TEST_CASE(
    a_rotating_wall_moves_its_points_rigidly,
    *boost::unit_test::description(
        "a segment turning at omega about its centre: velocity_at(x) = omega x (x - c); after a "
        "quarter turn in 1000 steps its end points are rotated by 90 degrees to 1e-12 m.")) {
    SegmentWall seg(Vec<2>(-1, 0), Vec<2>(1, 0));
    seg.angular_velocity = 2.0;
    seg.rotation_centre = Vec<2>::Zero();
    const Vec<2> v = seg.velocity_at(Vec<2>(0.5, 0));
    BOOST_TEST(within(v.y(), 1.0, 1e-15));
    BOOST_TEST(std::abs(v.x()) <= 1e-15);
    const double dt = (M_PI / 2) / 2.0 / 1000;
    for (int n = 0; n < 1000; ++n)
        seg.advance(dt);
    BOOST_TEST((seg.a() - Vec<2>(0, -1)).norm() <= 1e-12);
    BOOST_TEST((seg.b() - Vec<2>(0, 1)).norm() <= 1e-12);
}

BOOST_AUTO_TEST_CASE(
    a_disc_at_a_convex_polyline_vertex_has_one_contact,
    *boost::unit_test::description(
        "through the solver, a disc resting on the apex of a polyline roof has one contact "
        "(thesis Fig. 6-4), with the normal from the vertex.")) {
    Scene<2> scene;
    Material grain, wall;
    grain.normal_stiffness = 1e5;
    scene.materials = {grain, wall};
    scene.particles.add(Vec<2>(0, 0.1 + 0.0099), Vec<2>::Zero(), 0.01, 1e-3);
    scene.add_wall(PolylineWall({Vec<2>(-1, 0), Vec<2>(0, 0.1), Vec<2>(1, 0)})).material = 1;
    SolverOptions o;
    o.dt = 1e-6;
    Solver<2, ContactModel<normal::Hooke, damping::None>> solver(scene, {}, o);
    solver.step();
    BOOST_TEST(solver.contacts().size() == 1u);
    if (!solver.contacts().empty()) {
        BOOST_TEST(solver.contacts()[0].feature == 3); // vertex 1
        BOOST_TEST(within(solver.contacts()[0].normal.y(), 1.0, 1e-12));
    }
}
