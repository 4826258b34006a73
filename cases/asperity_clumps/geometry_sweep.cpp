// The clump geometry against the thesis's claims; see cases/asperity_clumps/geometry_sweep.hpp.
#include "cases/asperity_clumps/geometry_sweep.hpp"

#include "cases/asperity_clumps/case.hpp"
#include "cases/framework/parallel_runs.hpp"
#include "cases/framework/settings.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <exception>
#include <string>
#include <vector>

namespace demefg::cases {

namespace {

struct Geometry {
    double ratio;
    int count_b, count_c;
};

// The five runs of a geometry: moving clump, rotation.
constexpr std::array<std::pair<const char*, const char*>, 5> runs_of_a_geometry{
    {{"A", "fixed"}, {"B", "fixed"}, {"C", "fixed"}, {"B", "free"}, {"C", "free"}}};

struct Outcome {
    double travel = 0;  ///< [m]
    double balance = 0; ///< max |E_t(t) - E_t(0)| / E_k(0)
    std::string refused;
};

} // namespace

ClumpGeometrySweep clump_geometry_sweep(bool quick) {
    const auto start = std::chrono::steady_clock::now();
    // Quick: the geometry of the full grid where the most claims hold (the study's other runs
    // are the case's default geometry).
    std::vector<Geometry> grid;
    if (quick)
        grid = {{0.3, 12, 24}};
    else
        for (double ratio : {0.05, 0.1, 0.2, 0.3})
            for (auto [b, c] : {std::pair{4, 8}, std::pair{8, 16}, std::pair{12, 24}})
                grid.push_back({ratio, b, c});
    const std::array<const char*, 2> starts{"trough", "peak"};
    // Run i: geometry i / (2 per), start (i / per) % 2, model i % per; then A1A2 per start.
    const std::size_t per = runs_of_a_geometry.size();
    const std::size_t cells = grid.size() * starts.size() * per;
    std::vector<Outcome> out(cells + starts.size());
    parallel_runs(out.size(), [&](std::size_t i) {
        const bool a1a2 = i >= cells;
        const Geometry& g = a1a2 ? grid.front() : grid[i / (starts.size() * per)];
        const char* where = a1a2 ? starts[i - cells] : starts[(i / per) % starts.size()];
        const auto [moving, rotation] =
            a1a2 ? std::pair{"A", "fixed"} : runs_of_a_geometry[i % per];
        try {
            Parameters p = with(asperity_clumps_parameters(),
                                {{"moving_clump", std::string(moving)},
                                 {"base_clump", std::string(a1a2 ? "A" : "B")},
                                 {"rotation", std::string(rotation)},
                                 {"start", std::string(where)},
                                 {"sub_ratio_b", g.ratio},
                                 {"sub_ratio_c", g.ratio},
                                 {"sub_count_b", double(g.count_b)},
                                 {"sub_count_c", double(g.count_c)},
                                 // finer sub-discs take more steps to rest than the default
                                 {"max_particle_steps", 1e11}});
            p.check_applicability();
            const ClumpTravel run = run_clump_travel(asperity_clumps_setup(p), 0.01);
            out[i].travel = run.travel_distance;
            out[i].balance = run.energy_balance_error;
        } catch (const std::exception& e) {
            out[i].refused = e.what();
        }
    });

    ClumpGeometrySweep sw;
    sw.table.name = "asperity_clumps_geometry_sweep";
    sw.table.columns = {"sub_ratio",
                        "sub_count_B",
                        "sub_count_C",
                        "start",
                        "A1A2_fixed [m]",
                        "A1B2_fixed [m]",
                        "B1B2_fixed [m]",
                        "C1B2_fixed [m]",
                        "B1B2_free [m]",
                        "C1B2_free [m]",
                        "C1B2/A1A2_fixed",
                        "denser_shorter_fixed",
                        "B1B2_much_farther_than_C1B2_fixed",
                        "C1B2_about_a_tenth",
                        "C1B2_farther_free",
                        "refused"};
    // Distances compared to 1e-3 m (a static overlap, ~1e-5 m, against a valley of 0.1 m);
    // "much farther" read as at least twice; "about a tenth" as within [0.05, 0.2].
    constexpr double same = 1e-3;
    std::string all_hold;
    int ordering = 0, much = 0, tenth = 0, free_claim = 0, rows_run = 0;
    for (std::size_t k = 0; k < grid.size() * starts.size(); ++k) {
        const Geometry& g = grid[k / starts.size()];
        const std::string where = starts[k % starts.size()];
        const Outcome& a1a2 = out[cells + k % starts.size()];
        std::string refused = a1a2.refused;
        for (std::size_t r = 0; r < per; ++r)
            if (!out[k * per + r].refused.empty()) refused = out[k * per + r].refused;
        if (!refused.empty()) {
            sw.table.add_row({g.ratio, (long long)g.count_b, (long long)g.count_c, where, "-", "-",
                              "-", "-", "-", "-", "-", "-", "-", "-", "-", refused});
            continue;
        }
        ++rows_run;
        sw.worst_balance = std::max(sw.worst_balance, a1a2.balance);
        for (std::size_t r = 0; r < per; ++r)
            sw.worst_balance = std::max(sw.worst_balance, out[k * per + r].balance);
        const double d_aa = a1a2.travel, a1b2 = out[k * per].travel, b1b2 = out[k * per + 1].travel,
                     c1b2 = out[k * per + 2].travel, b_free = out[k * per + 3].travel,
                     c_free = out[k * per + 4].travel;
        const double ratio = c1b2 / d_aa;
        const bool c1 = d_aa > a1b2 + same && a1b2 > b1b2 + same && b1b2 + same >= c1b2;
        const bool c2 = b1b2 > 2.0 * c1b2 + same;
        const bool c3 = ratio >= 0.05 && ratio <= 0.2;
        const bool c4 = c_free > b_free + same;
        ordering += c1;
        much += c2;
        tenth += c3;
        free_claim += c4;
        const auto yes = [](bool b) { return std::string(b ? "yes" : "no"); };
        sw.table.add_row({g.ratio, (long long)g.count_b, (long long)g.count_c, where, d_aa, a1b2,
                          b1b2, c1b2, b_free, c_free, ratio, yes(c1), yes(c2), yes(c3), yes(c4),
                          std::string("-")});
        if (c1 && c2 && c3 && c4)
            all_hold += (all_hold.empty() ? "" : "; ") + fmt(g.ratio) + " with " +
                        std::to_string(g.count_b) + "/" + std::to_string(g.count_c) + " from the " +
                        where;
    }
    sw.geometries = int(grid.size());
    sw.rows_run = rows_run;
    sw.rows_refused = int(grid.size() * starts.size()) - rows_run;
    const std::string of = " of " + std::to_string(rows_run);
    sw.finding = "Over " + std::to_string(sw.geometries) +
                 " clump geometries, each from the trough and from the peak at 0.5 m/s (" +
                 std::to_string(sw.rows_refused) +
                 " of these refused by the case: sub-discs too small for the Hertz overlap): "
                 "denser travels shorter with the rotation fixed on " +
                 std::to_string(ordering) + of +
                 "; B1B2 at least twice as far as C1B2 (the thesis's 'much farther', Fig. "
                 "5-21) on " +
                 std::to_string(much) + of + "; C1B2 about a tenth of A1A2 on " +
                 std::to_string(tenth) + of + "; C1B2 farther than B1B2 with free rotation on " +
                 std::to_string(free_claim) + of + ". All four together: " +
                 (all_hold.empty() ? std::string("on none") : "at ratio " + all_hold) + ".";
    sw.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return sw;
}

} // namespace demefg::cases
