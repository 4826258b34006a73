// Study — the cost of one detection pass (broad phase + narrow phase on its candidates): cell
// grid against brute force over N, time and distance tests per particle, memory; and the
// saving from never testing fixed-fixed pairs on the asperity scene (thesis §5.3: a row of
// fixed base discs r_j = 0.05 m edge to edge under one moving disc r = 0.3 m). Wall times are
// reported, never asserted; the checks are on the deterministic counts.
#include "cases/kernel/geometry/detection_cost.hpp"
#include "cases/kernel/geometry/scenes.hpp"

#include "geometry/broad_phase.hpp"
#include "geometry/narrow_phase.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>

namespace demefg::cases {

namespace {

struct Pass {
    double seconds = 0.0; ///< best of the repetitions, warmed up
    std::size_t tests = 0, pairs = 0, contacts = 0, bytes = 0;
};

/// Time a warmed-up detection pass: broad phase, then the narrow phase on every candidate.
template <int D>
Pass time_pass(const SphereSet<D>& s, geometry::BroadPhaseOptions options, int repetitions) {
    geometry::BroadPhase<D> bp(options);
    bp.build(s.centres, s.radii, s.fixed); // warm-up: buffers reach their working size
    Pass p;
    p.seconds = 1e300;
    for (int k = 0; k < repetitions; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        bp.build(s.centres, s.radii, s.fixed);
        std::size_t contacts = 0;
        for (const auto& [i, j] : bp.pairs())
            contacts +=
                geometry::sphere_sphere<D>(s.centres[std::size_t(i)], s.radii[std::size_t(i)],
                                           s.centres[std::size_t(j)], s.radii[std::size_t(j)])
                    .overlap > 0.0;
        p.seconds =
            std::min(p.seconds,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        p.contacts = contacts;
    }
    p.tests = bp.distance_tests();
    p.pairs = bp.pairs().size();
    p.bytes = bp.memory_bytes();
    return p;
}

/// The asperity scene: `base` fixed discs r_j = 0.05 m edge to edge along x, one moving disc
/// r = 0.3 m resting on the first.
SphereSet<2> asperity_scene(std::size_t base) {
    SphereSet<2> s;
    s.name = "asperity";
    const double rj = 0.05, r = 0.3;
    for (std::size_t j = 0; j < base; ++j) {
        s.centres.push_back(Vec<2>(rj + 2.0 * rj * double(j), 0.0)); // thesis eq. 5.5
        s.radii.push_back(rj);
        s.fixed.push_back(1);
    }
    s.centres.push_back(Vec<2>(rj, r + rj - 1e-4));
    s.radii.push_back(r);
    s.fixed.push_back(0);
    return s;
}

std::string str(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

} // namespace

Study geometry_detection_cost_sweep(std::size_t max_discs, std::size_t max_spheres,
                                    std::size_t max_brute, std::size_t max_base) {
    const auto start = std::chrono::steady_clock::now();
    Study s;
    s.title = "Cost of contact detection";
    s.question = "How does a full detection pass scale with N for polydisperse discs and "
                 "spheres, how does the cell grid compare with brute force, what memory does it "
                 "take, and what does skipping fixed-fixed pairs save on the asperity scene?";
    s.oracle = "None (cost study); the same passes are verified in geometry.detection_exact.";
    s.acceptance = "Distance tests per particle stay bounded as N grows (linear scaling); "
                   "the fixed-fixed skip reduces the tests on the asperity scene to those of "
                   "the moving disc. Times are reported, not asserted (target: 1e5 discs under "
                   "20 ms on one core).";
    Table t;
    t.name = "geometry_detection_cost";
    t.columns = {"series",          "dimension",          "N",          "method",   "pass_s",
                 "ns_per_particle", "tests_per_particle", "candidates", "contacts", "memory_bytes"};
    std::vector<double> tests_per_particle;
    auto sweep = [&](auto dim_tag, std::size_t max_n) {
        constexpr int D = decltype(dim_tag)::value;
        for (std::size_t n = 1000; n <= max_n; n *= 10) {
            const auto scene = make_scene<D>(SceneKind::polydisperse, n, 7);
            for (auto method :
                 {geometry::BroadPhaseMethod::cell_grid, geometry::BroadPhaseMethod::brute_force}) {
                if (method == geometry::BroadPhaseMethod::brute_force && n > max_brute) continue;
                geometry::BroadPhaseOptions o;
                o.method = method;
                const Pass p = time_pass<D>(scene, o, n >= 1000000 ? 2 : 5);
                const bool grid = method == geometry::BroadPhaseMethod::cell_grid;
                const std::string name = grid ? "cell grid" : "brute force";
                t.add_row({name + " " + std::to_string(D) + "D", (long long)D, (long long)n, name,
                           p.seconds, 1e9 * p.seconds / double(n), double(p.tests) / double(n),
                           (long long)p.pairs, (long long)p.contacts, (long long)p.bytes});
                if (grid && D == 2) tests_per_particle.push_back(double(p.tests) / double(n));
            }
        }
    };
    sweep(std::integral_constant<int, 2>{}, max_discs);
    sweep(std::integral_constant<int, 3>{}, max_spheres);
    s.tables.push_back(t);

    Table f;
    f.name = "geometry_fixed_pairs";
    f.columns = {"base_discs", "method",         "skip_fixed_fixed",
                 "pass_s",     "distance_tests", "candidates"};
    bool saving = true;
    for (std::size_t base = 100; base <= max_base; base *= 10) {
        const auto scene = asperity_scene(base);
        for (auto method :
             {geometry::BroadPhaseMethod::cell_grid, geometry::BroadPhaseMethod::brute_force}) {
            if (method == geometry::BroadPhaseMethod::brute_force && base > max_brute) continue;
            std::size_t tests[2] = {0, 0};
            for (int skip = 1; skip >= 0; --skip) {
                geometry::BroadPhaseOptions o;
                o.method = method;
                o.skip_fixed_pairs = skip == 1;
                const Pass p = time_pass<2>(scene, o, 3);
                tests[skip] = p.tests;
                f.add_row(
                    {(long long)base,
                     std::string(method == geometry::BroadPhaseMethod::cell_grid ? "cell grid"
                                                                                 : "brute force"),
                     (long long)skip, p.seconds, (long long)p.tests, (long long)p.pairs});
            }
            // With the skip, only the moving disc's pairs are tested: at most `base` of them.
            saving = saving && tests[1] <= base && tests[1] < tests[0];
        }
    }
    s.tables.push_back(f);
    const double growth = tests_per_particle.size() >= 2
                              ? tests_per_particle.back() / tests_per_particle.front()
                              : 1.0;
    s.check("cell-grid distance tests per disc stay bounded as N grows (ratio largest/smallest "
            "N <= 1.5)",
            growth <= 1.5, "ratio " + str(growth));
    s.check("skipping fixed-fixed pairs leaves only the moving disc's tests on the asperity scene",
            saving, saving ? "yes, for every base size and both methods" : "no");
    s.figures.push_back({"geometry_detection_cost",
                         "One detection pass (polydisperse sand/rubber)",
                         "N",
                         "time per particle [ns]",
                         true,
                         true,
                         {{t.name, "N", "ns_per_particle", "cell grid, discs", "linespoints",
                           "series", "cell grid 2D"},
                          {t.name, "N", "ns_per_particle", "cell grid, spheres", "linespoints",
                           "series", "cell grid 3D"},
                          {t.name, "N", "ns_per_particle", "brute force, discs", "linespoints",
                           "series", "brute force 2D"},
                          {t.name, "N", "ns_per_particle", "brute force, spheres", "linespoints",
                           "series", "brute force 3D"}}});
    s.discussion = "Distance tests per disc grow by a factor " + str(growth) +
                   " over the sweep: the grid's pass is linear in N; brute force is quadratic.";
    s.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
}

Study geometry_detection_cost(const StudyOptions& options) {
    return options.quick ? geometry_detection_cost_sweep(10000, 10000, 10000, 1000)
                         : geometry_detection_cost_sweep(100000, 100000, 10000, 10000);
}

} // namespace demefg::cases
