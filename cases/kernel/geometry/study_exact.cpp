// Study — contact detection against exact geometry. For each random scene the kernel's broad
// phase (cell grid or brute force, skin 0) and narrow phase (sphere_sphere, contact when
// overlap > 0) are compared with an oracle that shares no code with them: candidate boxes
// from CGAL::box_self_intersection_d, the touching decision from CGAL's exact kernel, overlap
// and normal from 256-bit MPFR (oracles/exact_geometry/exact_contact.cpp).
//
// Classification of a pair touching within round-off. The broad phase has no round-off
// excuse: every pair with an exact d^2 <= (r_i + r_j)^2 (touching exactly included) must be
// a candidate, whatever the scene — a miss there is a failure. The narrow phase decides
// "contact" by its floating overlap > 0, whose error is at most 5u(r_i + r_j) (u = 2^-53:
// u(r_i + r_j) for the radius sum, (D + 3)/2 u d for the distance, u for the difference;
// d ~ r_i + r_j near contact). A pair whose exact overlap lies within the band
// |delta| <= 8u(r_i + r_j) may be classified either way, and is counted; every force law of
// the kernel is zero at delta = 0 and continuous, so the force there is at most k 8u(r_i + r_j),
// round-off itself. An exactly touching pair (delta = 0) is a candidate but not a contact.
// Outside the band the decision must equal the exact one: a difference is a failure.
#include "cases/framework/study.hpp"
#include "cases/kernel/geometry/scenes.hpp"
#include "oracles/exact_geometry/exact_contact.hpp"

#include "geometry/broad_phase.hpp"
#include "geometry/narrow_phase.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace demefg::cases {

namespace {

constexpr double unit_roundoff = 0x1p-53;
constexpr double band_ulps = 8.0; // the classification band, in u (r_i + r_j); see above

struct ExactRow {
    long long candidates = 0, box_pairs = 0, touching = 0, overlapping = 0, contacts = 0;
    long long missed_candidates = 0, outside_boxes = 0, outside_boxes_beyond_band = 0;
    long long in_band = 0, outside_band = 0, fixed_fixed = 0;
    long long grid_equals_brute = -1; // 1 equal, 0 different, -1 not run
    double overlap_error_u = 0.0, normal_error_u = 0.0, kernel_s = 0.0, oracle_s = 0.0;
    std::string method;
};

template <int D> ExactRow compare_with_exact(const SphereSet<D>& s, bool run_brute) {
    ExactRow row;
    geometry::BroadPhase<D> grid;
    auto t0 = std::chrono::steady_clock::now();
    grid.build(s.centres, s.radii, s.fixed);
    std::vector<char> kernel_contact(grid.pairs().size());
    for (std::size_t q = 0; q < grid.pairs().size(); ++q) {
        const auto [i, j] = grid.pairs()[q];
        const auto g =
            geometry::sphere_sphere<D>(s.centres[std::size_t(i)], s.radii[std::size_t(i)],
                                       s.centres[std::size_t(j)], s.radii[std::size_t(j)]);
        kernel_contact[q] = g.overlap > 0.0;
    }
    row.kernel_s = seconds_since(t0);
    row.method =
        grid.method_used() == geometry::BroadPhaseMethod::cell_grid ? "cell grid" : "brute force";
    const auto& cand = grid.pairs();
    row.candidates = (long long)cand.size();
    if (run_brute) {
        geometry::BroadPhaseOptions o;
        o.method = geometry::BroadPhaseMethod::brute_force;
        geometry::BroadPhase<D> brute(o);
        brute.build(s.centres, s.radii, s.fixed);
        row.grid_equals_brute = brute.pairs() == cand ? 1 : 0;
    }

    t0 = std::chrono::steady_clock::now();
    const auto boxes = oracle::exact::box_pairs<D>(s.centres, s.radii, s.fixed, 0.0);
    row.box_pairs = (long long)boxes.size();
    auto reach = [&](int i, int j) { return s.radii[std::size_t(i)] + s.radii[std::size_t(j)]; };
    // Exactly touching or overlapping pairs (the set the broad phase must contain).
    std::vector<std::pair<int, int>> touching;
    for (const auto& [i, j] : boxes) {
        const int sign =
            oracle::exact::gap_sign<D>(s.centres[std::size_t(i)], s.radii[std::size_t(i)],
                                       s.centres[std::size_t(j)], s.radii[std::size_t(j)]);
        if (sign <= 0) touching.emplace_back(i, j);
        if (sign == 0) ++row.touching;
        if (sign < 0) ++row.overlapping;
    }
    // Merge the sorted lists: touching \ candidates (misses), candidates \ boxes.
    {
        std::size_t q = 0;
        for (const auto& t : touching) {
            while (q < cand.size() && std::make_pair(cand[q].i, cand[q].j) < t)
                ++q;
            if (q == cand.size() || std::make_pair(cand[q].i, cand[q].j) != t)
                ++row.missed_candidates;
        }
    }
    std::size_t b = 0;
    for (std::size_t q = 0; q < cand.size(); ++q) {
        const auto [i, j] = cand[q];
        const std::size_t ui = std::size_t(i), uj = std::size_t(j);
        if (s.fixed[ui] && s.fixed[uj]) ++row.fixed_fixed;
        while (b < boxes.size() && boxes[b] < std::make_pair(i, j))
            ++b;
        const bool in_boxes = b < boxes.size() && boxes[b] == std::make_pair(i, j);
        double delta = 0.0;
        Vec<D> normal;
        oracle::exact::overlap_and_normal<D>(s.centres[ui], s.radii[ui], s.centres[uj], s.radii[uj],
                                             delta, normal);
        const double band = band_ulps * unit_roundoff * reach(i, j);
        if (!in_boxes) {
            ++row.outside_boxes;
            if (delta < -band) ++row.outside_boxes_beyond_band;
        }
        const int sign =
            oracle::exact::gap_sign<D>(s.centres[ui], s.radii[ui], s.centres[uj], s.radii[uj]);
        const bool exact_contact = sign < 0;
        if (kernel_contact[q]) ++row.contacts;
        if (bool(kernel_contact[q]) != exact_contact) {
            if (std::abs(delta) <= band)
                ++row.in_band;
            else
                ++row.outside_band;
        }
        if (sign <= 0 || kernel_contact[q]) {
            const auto g =
                geometry::sphere_sphere<D>(s.centres[ui], s.radii[ui], s.centres[uj], s.radii[uj]);
            row.overlap_error_u = std::max(row.overlap_error_u, std::abs(g.overlap - delta) /
                                                                    (unit_roundoff * reach(i, j)));
            if (normal.squaredNorm() > 0.0) // coincident centres: any unit normal is right
                row.normal_error_u = std::max(
                    row.normal_error_u,
                    (g.normal - normal).template lpNorm<Eigen::Infinity>() / unit_roundoff);
        }
    }
    // An exact contact outside the candidate list is a missed contact too.
    row.outside_band += row.missed_candidates;
    row.oracle_s = seconds_since(t0);
    return row;
}

} // namespace

Study geometry_detection_exact(const StudyOptions& options) {
    Study s;
    s.title = "Contact detection against exact geometry (CGAL)";
    s.question = "Does the broad phase list every touching pair and the narrow phase decide "
                 "contact, overlap and normal as exact arithmetic does, for uniform, clustered, "
                 "polydisperse, 1:100, exactly touching and near-touching scenes in 2D and 3D, "
                 "N = 1e2 ... 1e5, also 1e6 m from the origin?";
    s.oracle = "CGAL 5.5: box_self_intersection_d (closed boxes, bounds rounded outwards) for "
               "candidates; Exact_predicates_exact_constructions_kernel for d^2 <= (r_i+r_j)^2 "
               "on the given doubles; 256-bit MPFR for overlap and normal.";
    s.acceptance = "No touching pair missed by the broad phase and no fixed-fixed pair listed, "
                   "at any N. Contact decisions equal the exact ones outside the round-off band "
                   "|delta| <= 8u(r_i+r_j) (inside it either is accepted and counted). Overlap "
                   "error <= 8u(r_i+r_j) and normal error <= 8u per component (error model: "
                   "<= 5u, see the study source). Grid and brute force give identical pair "
                   "lists.";
    Table t;
    t.name = "geometry_detection_exact";
    t.columns = {"series",
                 "scene",
                 "dimension",
                 "N",
                 "method",
                 "candidates",
                 "box_pairs",
                 "exact_touching",
                 "exact_overlapping",
                 "kernel_contacts",
                 "missed_candidates",
                 "candidates_outside_boxes",
                 "decisions_in_band",
                 "decisions_outside_band",
                 "fixed_fixed_listed",
                 "grid_equals_brute",
                 "max_overlap_error [u(ri+rj)]",
                 "max_normal_error [u]",
                 "kernel_s",
                 "oracle_s"};
    const std::vector<SceneKind> large = {SceneKind::uniform, SceneKind::far_from_origin,
                                          SceneKind::polydisperse};
    const std::vector<SceneKind> small = {SceneKind::clustered, SceneKind::ratio_100,
                                          SceneKind::lattice, SceneKind::near_touching};
    const std::size_t n_large = options.quick ? 10000 : 100000;
    const std::size_t n_small = options.quick ? 1000 : 10000;
    long long missed = 0, outside_band = 0, fixed_fixed = 0, outside_boxes = 0, in_band = 0,
              brute_diff = 0, touching_exact = 0;
    double overlap_err = 0.0, normal_err = 0.0;
    auto run = [&](auto dim_tag, SceneKind kind, std::size_t n) {
        constexpr int D = decltype(dim_tag)::value;
        const auto scene = make_scene<D>(kind, n, 42);
        const ExactRow r = compare_with_exact<D>(scene, scene.size() <= 10000);
        t.add_row({scene.name + " " + std::to_string(D) + "D",
                   scene.name,
                   (long long)D,
                   (long long)scene.size(),
                   r.method,
                   r.candidates,
                   r.box_pairs,
                   r.touching,
                   r.overlapping,
                   r.contacts,
                   r.missed_candidates,
                   r.outside_boxes,
                   r.in_band,
                   r.outside_band,
                   r.fixed_fixed,
                   r.grid_equals_brute,
                   r.overlap_error_u,
                   r.normal_error_u,
                   r.kernel_s,
                   r.oracle_s});
        missed += r.missed_candidates;
        outside_band += r.outside_band;
        fixed_fixed += r.fixed_fixed;
        outside_boxes += r.outside_boxes_beyond_band;
        in_band += r.in_band;
        touching_exact += r.touching;
        brute_diff += r.grid_equals_brute == 0 ? 1 : 0;
        overlap_err = std::max(overlap_err, r.overlap_error_u);
        normal_err = std::max(normal_err, r.normal_error_u);
    };
    for (std::size_t n = 100; n <= n_large; n *= 10)
        for (SceneKind kind : large) {
            run(std::integral_constant<int, 2>{}, kind, n);
            run(std::integral_constant<int, 3>{}, kind, n);
        }
    for (std::size_t n = 100; n <= n_small; n *= 10)
        for (SceneKind kind : small) {
            run(std::integral_constant<int, 2>{}, kind, n);
            run(std::integral_constant<int, 3>{}, kind, n);
        }
    s.tables.push_back(t);
    auto str = [](auto v) {
        std::ostringstream o;
        o << v;
        return o.str();
    };
    s.check("no pair touching or overlapping in exact arithmetic is missed by the broad phase",
            missed == 0, str(missed) + " missed over all scenes");
    s.check("no fixed-fixed pair is ever listed", fixed_fixed == 0, str(fixed_fixed) + " listed");
    s.check("every contact decision outside the round-off band equals the exact decision",
            outside_band == 0,
            str(outside_band) + " differ outside the band; " + str(in_band) +
                " inside it (accepted); " + str(touching_exact) + " pairs touch exactly");
    s.check("every candidate outside CGAL's boxes is within the round-off band of touching",
            outside_boxes == 0, str(outside_boxes) + " beyond the band");
    s.check("overlap error <= 8u (r_i + r_j)", overlap_err <= 8.0,
            "max " + str(overlap_err) + " u(r_i+r_j)");
    s.check("normal error <= 8u per component", normal_err <= 8.0, "max " + str(normal_err) + " u");
    s.check("cell grid and brute force list identical pairs in identical order", brute_diff == 0,
            str(brute_diff) + " scenes differ (all scenes with N <= 1e4 compared)");
    s.figures.push_back(
        {"geometry_detection_exact_time",
         "Detection and oracle wall time (uniform scenes)",
         "N",
         "wall time [s]",
         true,
         true,
         {{t.name, "N", "kernel_s", "kernel 2D", "linespoints", "series", "uniform 2D"},
          {t.name, "N", "kernel_s", "kernel 3D", "linespoints", "series", "uniform 3D"},
          {t.name, "N", "oracle_s", "CGAL oracle 2D", "linespoints", "series", "uniform 2D"},
          {t.name, "N", "oracle_s", "CGAL oracle 3D", "linespoints", "series", "uniform 3D"}}});
    s.discussion = "Largest overlap error " + str(overlap_err) + " u(r_i+r_j), normal error " +
                   str(normal_err) + " u; " + str(in_band) +
                   " contact decisions fell inside the round-off band and " + str(touching_exact) +
                   " pairs touched exactly (listed as candidates, not contacts: zero force).";
    return s;
}

} // namespace demefg::cases
