// Study — mass properties of 2D clumps: the kernel's area, centroid and polar moment of the
// union of member discs (core/dem/clump_mass.hpp, signed sector + triangle fans over the
// boundary arcs) against the oracle's (oracles/exact_geometry/clump_area.hpp, Green's theorem
// over its own arc selection), for two to seven members over overlaps 0 % (touching) to 90 %,
// overlap = 1 - d/(r1 + r2), and for random connected clumps; with the wall time of one
// evaluation on each side.
//
// Error model: both sides are exact up to round-off. Each is a sum over the O(n^2) arc ends of
// closed-form moments, each with a relative error of a few u = 2^-53, taken about a pole near
// the centroid (so the shift to the centroid, J_c = J_P - A |g - P|^2, cancels little). For
// n <= 7 members that is below 1e3 u = 1.1e-13; the band 1e-12 leaves a factor 9 of margin and
// still catches any wrong term (a missed lens is >= 1e-6 of the area here).
//
// Labels: verification. Sample runs:
//   demefg report --out /tmp/rep --filter 'dem.clump_mass'
//   ctest --test-dir build -R study.dem.clump_mass
#include "cases/framework/study.hpp"
#include "cases/kernel/dem/clump_layouts.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace demefg::cases {

namespace {

constexpr double mass_band = 1e-12; // relative; see the error model above

/// Wall time of one call of f [s]: the mean over repeated calls filling 1 ms, so that the
/// clock's resolution does not dominate a call of a few microseconds, and the least of five
/// such means, so that a core shared with other work does not either.
template <class F> double seconds_per_call(F&& f) {
    double best = 0.0;
    for (int window = 0; window < 5; ++window) {
        const auto t0 = std::chrono::steady_clock::now();
        long calls = 0;
        double elapsed = 0.0;
        do {
            f();
            ++calls;
            elapsed = seconds_since(t0);
        } while (elapsed < 1e-3);
        const double per_call = elapsed / double(calls);
        best = window == 0 ? per_call : std::min(best, per_call);
    }
    return best;
}

struct MassComparison {
    double area_error;     ///< |A_kernel - A_oracle| / A_oracle
    double centroid_error; ///< |g_kernel - g_oracle| / (largest member radius)
    double moment_error;   ///< |J_kernel - J_oracle| / J_oracle
    double kernel_seconds; ///< one union_moments call [s]
    double oracle_seconds; ///< one clump_mass_properties call [s]

    double worst() const { return std::max({area_error, centroid_error, moment_error}); }
};

MassComparison compare_mass(const std::vector<dem::ClumpMember>& members) {
    const dem::UnionMoments k = dem::union_moments(members);
    const auto discs = clump_to_oracle(members);
    const auto o = oracle::exact::clump_mass_properties(discs);
    double extent = 0.0;
    for (const auto& m : members)
        extent = std::max(extent, m.radius);
    MassComparison c;
    c.area_error = std::abs(k.area - o.area) / o.area;
    c.centroid_error = (k.centroid - Vec<2>(o.centroid.x(), o.centroid.y())).norm() / extent;
    c.moment_error = std::abs(k.polar_moment - o.polar_moment) / o.polar_moment;
    double sink = 0.0; // keeps the timed calls from being optimised away
    c.kernel_seconds = seconds_per_call([&] { sink += dem::union_moments(members).area; });
    c.oracle_seconds =
        seconds_per_call([&] { sink += oracle::exact::clump_mass_properties(discs).area; });
    if (!std::isfinite(sink)) throw std::runtime_error("clump mass: non-finite area");
    return c;
}

/// Random connected clumps: each new member overlaps a random earlier one by 0-90 %; two to
/// seven members. Records the smallest and largest overlap of each new member with its parent.
struct RandomClump {
    std::vector<dem::ClumpMember> members;
    double min_overlap = 1.0, max_overlap = 0.0;
};

std::vector<RandomClump> random_clumps(int count, const Vec<2>& at) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> radius(0.02, 0.1), overlap(0.0, 0.9),
        angle(0.0, 2 * std::numbers::pi);
    std::vector<RandomClump> out;
    for (int trial = 0; trial < count; ++trial) {
        RandomClump c;
        c.members.push_back({at, radius(rng)});
        const int n = 2 + trial % 6;
        for (int k = 1; k < n; ++k) {
            const auto& parent = c.members[std::size_t(rng() % c.members.size())];
            const double r = radius(rng), o = overlap(rng), d = (1.0 - o) * (parent.radius + r);
            const double a = angle(rng);
            c.min_overlap = std::min(c.min_overlap, o);
            c.max_overlap = std::max(c.max_overlap, o);
            c.members.push_back({parent.centre + d * Vec<2>(std::cos(a), std::sin(a)), r});
        }
        out.push_back(c);
    }
    return out;
}

} // namespace

Study dem_clump_mass(const StudyOptions&) {
    Study s;
    s.title = "Clump mass properties: the union of member discs against the exact oracle";
    s.question = "Does the kernel give a clump the area, centroid and polar moment of the union "
                 "of its member discs, every overlap counted once, from touching members to "
                 "90 % overlap, holes included, and what does one evaluation cost?";
    s.oracle = "oracles/exact_geometry/clump_area.hpp: Green's theorem over the boundary arcs of "
               "the union (arcs selected on its own, closed-form arc integrals), exact up to "
               "round-off (its self-test holds it to 1e-13 against closed forms and an "
               "independent quadrature).";
    s.acceptance = "Every relative error of A, of the centroid (over the largest member radius) "
                   "and of J at most 1e-12: both sides are exact up to round-off, a few u per "
                   "closed-form term over O(n^2) arc ends, below 1e3 u = 1.1e-13 for n <= 7, a "
                   "margin of 9; a missed lens would be >= 1e-6 of the area.";
    Table t;
    t.name = "dem_clump_mass";
    t.columns = {
        "shape",       "members",         "overlap",       "A_rel_error",  "centroid_error [r_max]",
        "J_rel_error", "worst_rel_error", "kernel_wall_s", "oracle_wall_s"};
    struct Shape {
        std::string name;
        std::vector<dem::ClumpMember> (*make)(double overlap, const Vec<2>& at);
    };
    const Shape shapes[] = {
        {"two equal", [](double o, const Vec<2>& at) { return clump_pair(0.1, 0.1, o, 0.4, at); }},
        {"two unequal",
         [](double o, const Vec<2>& at) { return clump_pair(0.1, 0.04, o, -2.0, at); }},
        {"three bent",
         [](double o, const Vec<2>& at) {
             return clump_chain({0.1, 0.07, 0.12}, o, 1.1, at);
         }},
        {"four zigzag",
         [](double o, const Vec<2>& at) {
             return clump_chain({0.05, 0.08, 0.05, 0.08}, o, -1.9, at);
         }},
        {"ring of six", [](double o, const Vec<2>& at) { return clump_ring(6, 0.05, o, at); }},
        {"ring and hub", [](double o, const Vec<2>& at) {
             auto m = clump_ring(6, 0.05, o, at);
             m.push_back({at, 0.03}); // a hub that may or may not fill the hole
             return m;
         }}};
    const Vec<2> at(0.37, -1.2);
    double worst = 0.0, kernel_total = 0.0, oracle_total = 0.0;
    long clumps = 0, above = 0, exact_zero = 0;
    auto tally = [&](const MassComparison& c) {
        worst = std::max(worst, c.worst());
        if (!(c.worst() <= mass_band)) ++above;
        if (c.worst() == 0.0) ++exact_zero;
        kernel_total += c.kernel_seconds;
        oracle_total += c.oracle_seconds;
        ++clumps;
    };
    for (const Shape& shape : shapes) {
        for (int percent = 0; percent <= 90; percent += 10) {
            const double overlap = percent / 100.0;
            const auto members = shape.make(overlap, at);
            const MassComparison c = compare_mass(members);
            tally(c);
            t.add_row({shape.name, (long long)members.size(), overlap, c.area_error,
                       c.centroid_error, c.moment_error, c.worst(), c.kernel_seconds,
                       c.oracle_seconds});
        }
    }
    s.tables.push_back(t);

    Table random;
    random.name = "dem_clump_mass_random";
    random.columns = {"trial",       "members",       "min_overlap",
                      "max_overlap", "A_rel_error",   "centroid_error [r_max]",
                      "J_rel_error", "kernel_wall_s", "oracle_wall_s"};
    const auto randoms = random_clumps(40, at);
    for (std::size_t trial = 0; trial < randoms.size(); ++trial) {
        const auto& rc = randoms[trial];
        const MassComparison c = compare_mass(rc.members);
        tally(c);
        random.add_row({(long long)trial, (long long)rc.members.size(), rc.min_overlap,
                        rc.max_overlap, c.area_error, c.centroid_error, c.moment_error,
                        c.kernel_seconds, c.oracle_seconds});
    }
    s.tables.push_back(random);

    for (const Table* table : {&t, &random}) {
        for (const char* column : {"A_rel_error", "centroid_error [r_max]", "J_rel_error"}) {
            const auto e = table->column(column);
            const double m = *std::max_element(e.begin(), e.end());
            const long failing =
                std::count_if(e.begin(), e.end(), [](double x) { return !(x <= mass_band); });
            s.check(std::string(column) + " of every clump in " + table->name + " is <= 1e-12",
                    failing == 0,
                    "largest " + fmt(m) + ", " + std::to_string(failing) + " of " +
                        std::to_string(e.size()) + " clumps above 1e-12");
        }
    }

    Figure f;
    f.name = "dem_clump_mass";
    f.title = "Clump mass properties: largest relative error of A, centroid, J against the oracle";
    f.xlabel = "overlap 1 - d/(r_1 + r_2)";
    f.ylabel = "largest relative error";
    f.log_y = true;
    for (const Shape& shape : shapes)
        f.curves.push_back(
            {t.name, "overlap", "worst_rel_error", shape.name, "linespoints", "shape", shape.name});
    s.figures.push_back(f);

    std::ostringstream d;
    d << "Over " << clumps << " clumps (" << t.rows.size() << " regular, " << random.rows.size()
      << " random) the largest relative error of A, centroid or J is " << fmt(worst) << " = "
      << fmt(worst / 0x1p-53, "%.1f") << " u; " << above << " above 1e-12. " << exact_zero
      << " clumps agree to the last bit in all three (the figure's log axis leaves them out). "
      << "One mass-property evaluation takes " << fmt(1e6 * kernel_total / double(clumps))
      << " us in the kernel and " << fmt(1e6 * oracle_total / double(clumps))
      << " us in the oracle on average (per clump the least of five means over 1 ms of "
         "repeated calls). The kernel "
         "evaluates it once per clump in Scene::add_clump, so its cost is no concern for a run.";
    s.discussion = d.str();
    return s;
}

} // namespace demefg::cases
