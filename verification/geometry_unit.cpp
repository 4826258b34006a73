// Unit tests of contact detection: properties of the narrow phase, the broad phase and the
// contact list's history that need no oracle (invariances, determinism, identities).
#define BOOST_TEST_MODULE geometry_unit
#include <boost/test/unit_test.hpp>

#include "dem/contact_list.hpp"
#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "geometry/broad_phase.hpp"
#include "geometry/narrow_phase.hpp"

#include <algorithm>
#include <random>

using namespace demefg;
using namespace demefg::geometry;

namespace {

template <int D> struct Cloud {
    std::vector<Vec<D>> x;
    std::vector<double> r;
    std::vector<unsigned char> fixed;
};

template <int D> Cloud<D> cloud(std::size_t n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> pos(0.0, 0.05), rad(1e-3, 3e-3), f(0.0, 1.0);
    Cloud<D> c;
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> p;
        for (int k = 0; k < D; ++k)
            p[k] = pos(rng);
        c.x.push_back(p);
        c.r.push_back(rad(rng));
        c.fixed.push_back(f(rng) < 0.2);
    }
    return c;
}

} // namespace

BOOST_AUTO_TEST_CASE(sphere_sphere_is_antisymmetric_in_its_normal,
                     *boost::unit_test::description(
                         "the normal points from the partner to the particle and swapping the pair "
                         "flips it while the overlap stays the same, bit for bit.")) {
    const Vec<3> a(0.1, 0.2, 0.3), b(0.1015, 0.2011, 0.2993);
    const auto g = sphere_sphere<3>(a, 1e-3, b, 2e-3), h = sphere_sphere<3>(b, 2e-3, a, 1e-3);
    BOOST_TEST(g.overlap == h.overlap);
    BOOST_TEST((g.normal + h.normal).norm() == 0.0);
    BOOST_TEST(g.normal.dot(a - b) > 0.0);
}

BOOST_AUTO_TEST_CASE(
    disc_centred_on_a_segment_gets_its_left_normal,
    *boost::unit_test::description(
        "a disc centred on a segment gets the segment's left-hand normal and overlap r.")) {
    const auto g = disc_segment(Vec<2>(0.5, 0.0), 0.1, Vec<2>(0.0, 0.0), Vec<2>(1.0, 0.0));
    BOOST_TEST(g.overlap == 0.1);
    BOOST_TEST(g.normal.y() == 1.0);
}

BOOST_AUTO_TEST_CASE(
    sphere_triangle_finds_face_edge_and_vertex_regions,
    *boost::unit_test::description(
        "a sphere over a triangle's face sees the face; beyond an edge, the edge.")) {
    const Vec<3> a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    const auto face = sphere_triangle(Vec<3>(0.2, 0.2, 0.05), 0.1, a, b, c);
    BOOST_TEST(std::abs(face.overlap - 0.05) < 1e-15); // 0.1 - 0.05, one rounding
    BOOST_TEST(face.normal.z() == 1.0);
    const auto edge = sphere_triangle(Vec<3>(0.5, -0.05, 0.0), 0.1, a, b, c);
    BOOST_TEST(std::abs(edge.overlap - 0.05) < 1e-15);
    BOOST_TEST(edge.normal.y() == -1.0);
    const auto vertex = sphere_triangle(Vec<3>(-0.03, -0.04, 0.0), 0.1, a, b, c);
    BOOST_TEST(std::abs(vertex.overlap - 0.05) < 1e-15); // distance 0.05 to a
    const auto flat = sphere_triangle(Vec<3>(0.5, 0.05, 0.0), 0.1, a, b, Vec<3>(2, 0, 0));
    BOOST_TEST(std::abs(flat.overlap - 0.05) < 1e-15); // degenerate: the segment [a, (2,0,0)]
}

BOOST_AUTO_TEST_CASE(
    grid_and_brute_force_give_identical_sorted_pairs,
    *boost::unit_test::description(
        "grid and brute force list the same pairs in the same (i, j) order, no pair of two fixed "
        "particles, each pair once with i < j, in 2D and 3D, with and without a skin.")) {
    for (double skin : {0.0, 5e-4}) {
        auto check = [&](const auto& c) {
            constexpr int D = std::decay_t<decltype(c.x[0])>::RowsAtCompileTime;
            BroadPhaseOptions g, b;
            g.skin = b.skin = skin;
            g.method = BroadPhaseMethod::cell_grid;
            b.method = BroadPhaseMethod::brute_force;
            BroadPhase<D> grid(g), brute(b);
            grid.build(c.x, c.r, c.fixed);
            brute.build(c.x, c.r, c.fixed);
            BOOST_TEST(grid.pairs().size() > 0u);
            BOOST_TEST((grid.pairs() == brute.pairs()));
            for (std::size_t q = 0; q < grid.pairs().size(); ++q) {
                const auto p = grid.pairs()[q];
                BOOST_TEST(p.i < p.j);
                BOOST_TEST(!(c.fixed[std::size_t(p.i)] && c.fixed[std::size_t(p.j)]));
                if (q > 0) {
                    const auto o = grid.pairs()[q - 1];
                    BOOST_TEST((o.i < p.i || (o.i == p.i && o.j < p.j)));
                }
            }
        };
        check(cloud<2>(3000, 1));
        check(cloud<3>(3000, 2));
    }
}

BOOST_AUTO_TEST_CASE(
    broad_phase_chooses_its_method_from_the_scene_size,
    *boost::unit_test::description(
        "`automatic` uses brute force for tiny scenes and the grid beyond the limit.")) {
    BroadPhase<2> bp;
    const auto tiny = cloud<2>(10, 3), large = cloud<2>(1000, 4);
    bp.build(tiny.x, tiny.r, tiny.fixed);
    BOOST_TEST((bp.method_used() == BroadPhaseMethod::brute_force));
    bp.build(large.x, large.r, large.fixed);
    BOOST_TEST((bp.method_used() == BroadPhaseMethod::cell_grid));
}

BOOST_AUTO_TEST_CASE(
    broad_phase_rebuild_allocates_nothing_once_warmed_up,
    *boost::unit_test::description("once warmed up, a rebuild of the same scene allocates nothing "
                                   "(capacities and buffer addresses unchanged).")) {
    const auto c = cloud<3>(5000, 5);
    BroadPhase<3> bp;
    bp.build(c.x, c.r, c.fixed);
    const std::size_t bytes = bp.memory_bytes();
    const auto* data = bp.pairs().data();
    for (int k = 0; k < 3; ++k)
        bp.build(c.x, c.r, c.fixed);
    BOOST_TEST(bp.memory_bytes() == bytes);
    BOOST_TEST(bp.pairs().data() == data);
}

BOOST_AUTO_TEST_CASE(
    disc_on_a_polyline_vertex_is_one_contact,
    *boost::unit_test::description(
        "a polyline vertex shared by two segments is one contact (thesis Fig. 6-4).")) {
    const std::vector<Vec<2>> roof = {{-1.0, 0.0}, {0.0, 0.5}, {1.0, 0.0}};
    int n = 0;
    PolylineFeature last;
    disc_polyline(Vec<2>(0.0, 0.59), 0.1, roof, [&](const auto&, PolylineFeature f) {
        ++n;
        last = f;
    });
    BOOST_TEST(n == 1);
    BOOST_TEST((last.kind == PolylineFeature::Kind::vertex));
    BOOST_TEST(last.index == 1);
}

BOOST_AUTO_TEST_CASE(
    disc_in_a_nearly_straight_concave_vertex_is_one_contact,
    *boost::unit_test::description(
        "a concave vertex turning by 1e-7 rad (a deformed boundary's nearly collinear points) is "
        "one contact, the deeper segment's; a 90-degree valley is two (a disc in a corner).")) {
    // The vertex (0, -1e-7 * 1): the polyline sags by 1e-7 m over 1 m on either side.
    const std::vector<Vec<2>> sag = {{-1.0, 0.0}, {0.0, -1e-7}, {1.0, 0.0}};
    const Vec<2> centre(1e-3, 0.099); // overlap about 1e-3 m with either segment
    int n = 0;
    PolylineFeature last;
    ContactGeometry<2> kept;
    disc_polyline(centre, 0.1, sag, [&](const auto& g, PolylineFeature f) {
        ++n;
        last = f;
        kept = g;
    });
    const auto left = disc_segment(centre, 0.1, sag[0], sag[1]);
    const auto right = disc_segment(centre, 0.1, sag[1], sag[2]);
    BOOST_TEST(left.overlap > 0.0);
    BOOST_TEST(right.overlap > 0.0);
    BOOST_TEST(n == 1);
    BOOST_TEST((last.kind == PolylineFeature::Kind::segment));
    // The centre is right of the vertex: the right segment is nearer, its overlap larger.
    BOOST_TEST(right.overlap > left.overlap);
    BOOST_TEST(last.index == 1);
    BOOST_TEST(kept.overlap == right.overlap);
    const std::vector<Vec<2>> valley = {{-1.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}};
    int corner = 0;
    disc_polyline(Vec<2>(0.0, 0.14), 0.1, valley, [&](const auto&, PolylineFeature) { ++corner; });
    BOOST_TEST(corner == 2);
}

BOOST_AUTO_TEST_CASE(
    contact_history_persists_while_the_pair_stays_in_contact,
    *boost::unit_test::description(
        "a pair that stays in contact keeps its history slot and counts its steps; the pair list "
        "is rebuilt only when a particle moved more than half the skin.")) {
    using namespace demefg::dem;
    Scene<2> scene;
    // One material: k = 2e3 N/m per disc, so a pair's series k is 1e3 N/m; zeta = 0.
    Material grain;
    grain.normal_stiffness = 2e3;
    scene.materials = {grain};
    // A slow disc pressed against a fixed one: the contact persists for many steps.
    scene.particles.add(Vec<2>(0.0, 0.0), Vec<2>::Zero(), 1e-3, 1e-3, true);
    scene.particles.add(Vec<2>(1.999e-3, 0.0), Vec<2>(-1e-3, 0.0), 1e-3, 1e-3);
    for (int k = 0; k < 60; ++k) // more discs far away: the grid path is used
        scene.particles.add(Vec<2>(0.1 + 3e-3 * k, 0.1), Vec<2>::Zero(), 1e-3, 1e-3);
    SolverOptions o;
    o.dt = 1e-6;
    o.track_energy = false;
    using Model = ContactModel<normal::Hooke, damping::Viscous>;
    Solver<2, Model> solver(scene, Model{}, o);
    for (int n = 0; n < 50; ++n)
        solver.step();
    // The last step's force evaluation saw the pair for the 51st time (constructor + 50).
    BOOST_REQUIRE(solver.contacts().size() == 1u);
    BOOST_TEST(solver.contacts()[0].steps_in_contact == 51);
    BOOST_TEST(solver.pair_list_builds() == 1); // moved ~5e-8 m << skin/2 = 1e-4 m
}

BOOST_AUTO_TEST_CASE(
    verlet_skin_and_broad_phase_method_give_bitwise_the_same_run,
    *boost::unit_test::description(
        "the Verlet skin and the broad-phase method change nothing but the cost: a granular gas "
        "run with the pair list rebuilt only when needed, or rebuilt every step, built by brute "
        "force or by the cell grid -- four code paths -- ends bit for bit at the same positions, "
        "velocities and energy.")) {
    using namespace demefg::dem;
    using demefg::geometry::BroadPhaseMethod;
    struct Outcome {
        std::vector<Vec<2>> position, velocity;
        double energy = 0;
        long builds = 0;
    };
    auto run = [](double skin_fraction, BroadPhaseMethod method) {
        Scene<2> scene;
        // One material for discs and walls: k = 2e6 N/m each, so every contact (disc-disc and
        // disc-wall) has the series k = 1e6 N/m; zeta = 0.1.
        Material grain;
        grain.normal_stiffness = 2e6;
        grain.damping_ratio = 0.1;
        scene.materials = {grain};
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> jitter(-2e-4, 2e-4), speed(-0.5, 0.5);
        const double r = 1e-3, m = particle_mass<2>(2600.0, r);
        for (int i = 0; i < 20; ++i)
            for (int j = 0; j < 10; ++j)
                scene.particles.add(
                    Vec<2>(3e-3 * (i + 1) + jitter(rng), 3e-3 * (j + 1) + jitter(rng)),
                    Vec<2>(speed(rng), speed(rng)), r, m, j == 0 && i % 3 == 0);
        scene.add_plane(Vec<2>(0.0, 0.0), Vec<2>(0.0, 1.0));
        scene.add_plane(Vec<2>(0.0, 0.0), Vec<2>(1.0, 0.0));
        scene.add_plane(Vec<2>(0.063, 0.0), Vec<2>(-1.0, 0.0));
        scene.add_plane(Vec<2>(0.0, 0.033), Vec<2>(0.0, -1.0));
        scene.gravity = Vec<2>(0.0, -9.81);
        SolverOptions o;
        o.dt = 1e-5;
        o.skin_fraction = skin_fraction;
        o.broad_phase = method;
        using Model = ContactModel<normal::Hooke, damping::Viscous>;
        // k = 1e6 N/m: peak overlap v sqrt(m_c/k) ~ 0.1 mm at 1 m/s, dt_crit ~ 1e-4 s >> dt.
        Solver<2, Model> solver(scene, Model{}, o);
        std::size_t contacts = 0;
        for (int n = 0; n < 3000; ++n) {
            solver.step();
            contacts += solver.contacts().size();
        }
        BOOST_TEST(contacts > 1000u); // the gas collides: the test exercises contacts
        return Outcome{scene.particles.position, scene.particles.velocity, solver.energy().total(),
                       solver.pair_list_builds()};
    };
    const Outcome grid_skin = run(0.2, BroadPhaseMethod::cell_grid);
    const Outcome grid_every = run(0.0, BroadPhaseMethod::cell_grid);
    const Outcome brute_skin = run(0.2, BroadPhaseMethod::brute_force);
    const Outcome brute_every = run(0.0, BroadPhaseMethod::brute_force);
    // The constructor's build, then one per step but the first (positions not yet moved).
    BOOST_TEST(grid_every.builds == 3000);
    BOOST_TEST(grid_skin.builds < 3001 / 5); // skin 2e-4 m at <= ~1 m/s: a rebuild per ~20 steps
    for (const Outcome* other : {&grid_every, &brute_skin, &brute_every}) {
        BOOST_TEST((other->position == grid_skin.position)); // bit for bit
        BOOST_TEST((other->velocity == grid_skin.velocity));
        BOOST_TEST(other->energy == grid_skin.energy);
    }
}

BOOST_AUTO_TEST_CASE(
    contact_merge_carries_surviving_history_and_zeroes_new_contacts,
    *boost::unit_test::description(
        "the contact list order puts a particle's walls before its particle partners; from one "
        "step to the next the solver's merge carries the history (shear spring, steps in "
        "contact) of every contact present in both lists, starts new contacts from zero and "
        "hands ended ones over with their last state.")) {
    using namespace demefg::dem;
    using Model = ContactModel<normal::Hooke, damping::None, tangential::LinearHistory>;
    // The list order (the merge relies on it): by particle, walls first, then partner index.
    {
        std::vector<Contact<2, Model>> keys(4);
        auto set = [](Contact<2, Model>& c, int i, PartnerKind k, int j) {
            c.particle = i;
            c.kind = k;
            c.partner = j;
        };
        set(keys[0], 0, PartnerKind::wall, 0);
        set(keys[1], 0, PartnerKind::particle, 4);
        set(keys[2], 1, PartnerKind::particle, 2);
        set(keys[3], 2, PartnerKind::particle, 3);
        for (std::size_t a = 0; a < keys.size(); ++a)
            for (std::size_t b = 0; b < keys.size(); ++b)
                BOOST_TEST(contact_before(keys[a], keys[b]) == (a < b));
    }
    // Discs so heavy (1e30 kg) that the contact forces change their velocities by less than
    // round-off: each keeps its start velocity, so a contact's tangential relative velocity
    // v_t is known and, on the plane y = 0 (normal exactly +y), its shear spring grows by
    // exactly dt v_t a step (no rounding in the rotation into the tangent plane).
    Scene<2> scene;
    Material grain, floor;
    grain.normal_stiffness = grain.shear_stiffness = 1e3;
    grain.friction = floor.friction = 0.5; // the Coulomb cap mu N is never reached (below)
    scene.materials = {grain, floor};
    // At 1e-3 m/s and dt = 1e-6 s a disc moves 1e-9 m a step: the leaving disc (overlap
    // 1.005e-7 m) lets go after 100 steps, the landing one (gap 5.05e-8 m) touches after 51.
    // Their tangential speeds keep the shear force below mu N to the last (first) step of
    // contact, where the overlap is 0.5e-9 m: k_t |u| <= 1e-7 N < mu k delta = 2.5e-7 N.
    const double r = 1e-3, m = 1e30, overlap = 1e-4;
    scene.particles.add(Vec<2>(0.00, r - overlap), Vec<2>(1e-3, 0.0), r, m);    // moves along
    scene.particles.add(Vec<2>(0.01, r - 1.005e-7), Vec<2>(1e-6, 1e-3), r, m);  // leaves
    scene.particles.add(Vec<2>(0.02, r + 5.05e-8), Vec<2>(-1e-4, -1e-3), r, m); // lands
    // A pair moving side by side: in contact throughout, no tangential motion (zero spring).
    scene.particles.add(Vec<2>(0.05, 0.05), Vec<2>(0.0, 1e-3), r, m);
    scene.particles.add(Vec<2>(0.05 + 2 * r - overlap, 0.05), Vec<2>(0.0, 1e-3), r, m);
    scene.add_plane(Vec<2>::Zero(), Vec<2>(0.0, 1.0), Vec<2>::Zero(), 1);
    SolverOptions o;
    o.dt = 1e-6;
    o.track_energy = false;
    Solver<2, Model> solver(scene, Model{}, o);
    auto same_key = [](const auto& a, const auto& b) {
        return !contact_before(a, b) && !contact_before(b, a);
    };
    int carried = 0, opened = 0, ended = 0, carried_zero = 0;
    for (int n = 0; n < 200; ++n) {
        const ContactList<2, Model> previous = solver.contacts();
        const std::vector<Vec<2>> v = scene.particles.velocity; // v^{n-1/2}, what step n sees
        solver.step();
        for (const auto& c : solver.contacts()) {
            // The step's increment dt v_t of the shear spring.
            Vec<2> v_rel = v[std::size_t(c.particle)];
            if (c.kind == PartnerKind::particle) v_rel -= v[std::size_t(c.partner)];
            const Vec<2> increment = o.dt * Vec<2>(v_rel - v_rel.dot(c.normal) * c.normal);
            const auto before = std::find_if(previous.begin(), previous.end(),
                                             [&](const auto& p) { return same_key(p, c); });
            if (before != previous.end()) { // survives: carried, then advanced one step
                BOOST_TEST(c.steps_in_contact == before->steps_in_contact + 1);
                BOOST_TEST((c.history.tangential.spring ==
                            Vec<2>(before->history.tangential.spring + increment)));
                if (before->history.tangential.spring.norm() > 0.0)
                    ++carried;
                else
                    ++carried_zero;
            } else { // new: from a zero spring
                BOOST_TEST(c.steps_in_contact == 1);
                BOOST_TEST((c.history.tangential.spring == increment));
                ++opened;
            }
        }
        int ended_now = 0;
        for (const auto& p : previous) {
            const bool kept = std::any_of(solver.contacts().begin(), solver.contacts().end(),
                                          [&](const auto& c) { return same_key(p, c); });
            if (kept) continue;
            ++ended;
            ++ended_now;
            const auto& gone = solver.ended_contacts();
            const auto last = std::find_if(gone.begin(), gone.end(),
                                           [&](const auto& c) { return same_key(p, c); });
            BOOST_REQUIRE(last != gone.end());
            BOOST_TEST(last->steps_in_contact == p.steps_in_contact);
            BOOST_TEST((last->history.tangential.spring == p.history.tangential.spring));
        }
        BOOST_TEST(solver.ended_contacts().size() == std::size_t(ended_now));
    }
    BOOST_TEST(carried > 0);      // the sliding disc's spring, carried over
    BOOST_TEST(carried_zero > 0); // the side-by-side pair: survives with a zero spring
    BOOST_TEST(opened == 1);      // the landing disc
    BOOST_TEST(ended == 1);       // the disc that leaves
}

BOOST_AUTO_TEST_CASE(
    hashed_cells_of_a_sparse_scene_give_the_brute_force_pairs,
    *boost::unit_test::description(
        "a sparse scene (two clusters 1 km apart: the dense grid would need ~1e11 cells) goes "
        "through the hashed cells and still lists exactly the brute-force pairs.")) {
    for (int d : {2, 3}) {
        auto check = [&](auto c) {
            constexpr int D = std::decay_t<decltype(c.x[0])>::RowsAtCompileTime;
            BroadPhaseOptions g, b;
            g.method = BroadPhaseMethod::cell_grid;
            b.method = BroadPhaseMethod::brute_force;
            BroadPhase<D> grid(g), brute(b);
            grid.build(c.x, c.r, c.fixed);
            const std::size_t tests_together = grid.distance_tests();
            for (std::size_t i = 0; i < c.x.size(); i += 2)
                c.x[i] += Vec<D>::Constant(1e3); // every other particle to the far cluster
            grid.build(c.x, c.r, c.fixed);
            brute.build(c.x, c.r, c.fixed);
            BOOST_TEST(grid.pairs().size() > 0u);
            BOOST_TEST((grid.pairs() == brute.pairs()));
            // Two clusters of half the density cost no more than the one dense cluster: the
            // hashed cells are as small as the dense grid's, not one huge cell.
            BOOST_TEST(grid.distance_tests() <= tests_together);
        };
        if (d == 2)
            check(cloud<2>(4000, 6));
        else
            check(cloud<3>(4000, 7));
    }
}
