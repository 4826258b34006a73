// Study — the narrow phase in its degenerate cases, each against an exact statement: CGAL's
// exact predicates and 256-bit MPFR constructions (oracles/exact_geometry/exact_contact.hpp), or an
// identity that holds exactly on the doubles (an exactly touching lattice pair has overlap 0).
#include "cases/framework/study.hpp"
#include "cases/kernel/geometry/scenes.hpp"
#include "oracles/exact_geometry/exact_contact.hpp"

#include "geometry/narrow_phase.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace demefg::cases {

namespace {

constexpr double u = 0x1p-53;

std::string str(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

/// Largest overlap and normal errors of sphere_sphere against MPFR over `pairs` random
/// near-touching pairs with radii r1, r2 around `origin` (in u(r1 + r2) and u).
template <int D>
std::pair<double, double> sphere_pair_errors(double r1, double r2, double origin, int pairs,
                                             std::uint64_t seed) {
    Random rng(seed);
    double e_overlap = 0.0, e_normal = 0.0;
    for (int p = 0; p < pairs; ++p) {
        Vec<D> xi, dir;
        for (int k = 0; k < D; ++k) {
            xi[k] = origin + rng.uniform(0.0, 1e-2);
            dir[k] = rng.normal();
        }
        dir.normalize();
        // Overlaps from 1e-12 to 1e-2 of the radius sum, either side of touching.
        const double rel = std::pow(10.0, rng.uniform(-12.0, -2.0)) * (p % 2 ? 1.0 : -1.0);
        const Vec<D> xj = xi + (r1 + r2) * (1.0 - rel) * dir;
        double delta;
        Vec<D> normal;
        oracle::exact::overlap_and_normal<D>(xi, r1, xj, r2, delta, normal);
        const auto g = geometry::sphere_sphere<D>(xi, r1, xj, r2);
        e_overlap = std::max(e_overlap, std::abs(g.overlap - delta) / (u * (r1 + r2)));
        e_normal = std::max(e_normal, (g.normal - normal).template lpNorm<Eigen::Infinity>() / u);
    }
    return {e_overlap, e_normal};
}

} // namespace

Study geometry_narrow_phase(const StudyOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Study s;
    s.title = "Narrow phase in degenerate cases";
    s.question = "Are overlap, normal and the contact decision right for coincident centres, "
                 "exact touching, zero-length segments, coordinates 1e6 m from the origin with "
                 "1e-3 m radii, radius ratios 1:100, a disc at a polyline vertex (thesis Fig. "
                 "6-4) and spheres against triangles?";
    s.oracle = "CGAL Epeck exact predicates (squared distance to point, segment, triangle "
               "against r^2) and 256-bit MPFR overlap and normal; exact identities on the "
               "doubles.";
    s.acceptance =
        "Overlap error <= 8u(r_i+r_j), normal error <= 8u (error model 5u, see "
        "cases/kernel/geometry/study_exact.cpp); decisions equal the exact ones outside a "
        "round-off band of 32u times the scene scale (disc-segment, sphere-triangle: "
        "closest point from ~20 operations on differences, each within u of the "
        "scale); one contact at a convex polyline vertex.";
    Table t;
    t.name = "geometry_narrow_phase";
    t.columns = {"case", "measured", "bound", "unit", "passed"};
    auto row = [&](const std::string& name, double measured, double bound, const std::string& unit,
                   bool ok) {
        t.add_row({name, measured, bound, unit, (long long)(ok ? 1 : 0)});
        s.check(name, ok, "measured " + str(measured) + " " + unit + ", bound " + str(bound));
    };
    const int pairs = options.quick ? 2000 : 20000;

    // Coincident centres: overlap r1 + r2, a unit normal (+x, fixed for determinism).
    {
        const auto g2 = geometry::sphere_sphere<2>(Vec<2>(1e6, 1e6), 1e-3, Vec<2>(1e6, 1e6), 2e-3);
        const auto g3 = geometry::sphere_sphere<3>(Vec<3>::Zero(), 1e-3, Vec<3>::Zero(), 2e-3);
        const double err =
            std::max({std::abs(g2.overlap - 3e-3), std::abs(g3.overlap - 3e-3),
                      std::abs(g2.normal.norm() - 1.0), std::abs(g3.normal.norm() - 1.0)});
        row("coincident centres give overlap r1 + r2 and a unit normal", err, 0.0, "m or 1",
            err == 0.0);
    }
    // Exact touching 1e6 m from the origin: d = r1 + r2 exactly on the doubles.
    {
        const double r = 0x1p-10;
        const Vec<3> a(1e6, 1e6, 1e6), b(1e6 + 2.0 * r, 1e6, 1e6);
        const auto g = geometry::sphere_sphere<3>(a, r, b, r);
        const int sign = oracle::exact::gap_sign<3>(a, r, b, r);
        row("an exactly touching pair 1e6 m out has overlap exactly 0 (no contact), as CGAL says",
            std::abs(g.overlap), 0.0, "m", g.overlap == 0.0 && sign == 0);
    }
    // Zero-length segment: the same contact as the point, and CGAL agrees on the decision.
    {
        const Vec<2> a(1e6 + 0.25e-3, 1e6), c(1e6, 1e6);
        const auto gs = geometry::disc_segment(c, 1e-3, a, a);
        const auto gp = geometry::disc_point(c, 1e-3, a);
        const double diff = std::abs(gs.overlap - gp.overlap) + (gs.normal - gp.normal).norm();
        const int sign = oracle::exact::disc_segment_gap_sign(c, 1e-3, a, a);
        row("a zero-length segment is a point (same overlap and normal, CGAL: overlapping)", diff,
            0.0, "m", diff == 0.0 && sign < 0 && gs.overlap > 0.0);
    }
    // Far from the origin and radius ratios: errors against MPFR.
    {
        const auto [o2, n2] = sphere_pair_errors<2>(1e-3, 1e-3, 1e6, pairs, 1);
        const auto [o3, n3] = sphere_pair_errors<3>(1e-3, 1e-3, 1e6, pairs, 2);
        row("1e6 m from the origin, 1e-3 m radii: overlap error", std::max(o2, o3), 8.0, "u(r1+r2)",
            std::max(o2, o3) <= 8.0);
        row("1e6 m from the origin, 1e-3 m radii: normal error", std::max(n2, n3), 8.0, "u",
            std::max(n2, n3) <= 8.0);
        const auto [p2, m2] = sphere_pair_errors<2>(1e-3, 1e-5, 0.0, pairs, 3);
        const auto [p3, m3] = sphere_pair_errors<3>(1e-3, 1e-5, 0.0, pairs, 4);
        row("radius ratio 1:100: overlap error", std::max(p2, p3), 8.0, "u(r1+r2)",
            std::max(p2, p3) <= 8.0);
        row("radius ratio 1:100: normal error", std::max(m2, m3), 8.0, "u",
            std::max(m2, m3) <= 8.0);
    }
    // Thesis Fig. 6-4: a disc on a polyline vertex is one contact, not two.
    {
        auto count = [](const Vec<2>& c, double r, const std::vector<Vec<2>>& v, bool& exact_ok) {
            int n = 0;
            exact_ok = true;
            geometry::disc_polyline(c, r, v, [&](const auto& g, geometry::PolylineFeature f) {
                ++n;
                const std::size_t k = std::size_t(f.index);
                const Vec<2> a = v[k];
                Vec<2> b = a;
                if (f.kind == geometry::PolylineFeature::Kind::segment)
                    for (std::size_t q = k + 1; q < v.size(); ++q)
                        if (v[q] != a) {
                            b = v[q];
                            break;
                        }
                exact_ok = exact_ok && g.overlap > 0.0 &&
                           oracle::exact::disc_segment_gap_sign(c, r, a, b) < 0;
            });
            return n;
        };
        bool e1, e2, e3, e4;
        const std::vector<Vec<2>> roof = {{-1.0, 0.0}, {0.0, 0.5}, {1.0, 0.0}};
        const int convex = count(Vec<2>(0.0, 0.59), 0.1, roof, e1);
        const std::vector<Vec<2>> flat = {{-1.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}};
        const int straight = count(Vec<2>(0.0, 0.09), 0.1, flat, e2);
        const std::vector<Vec<2>> valley = {{-1.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}};
        const int concave = count(Vec<2>(0.0, 0.14), 0.1, valley, e3);
        const int end_point = count(Vec<2>(1.05, 0.0), 0.1, flat, e4);
        // Two separate disc_segment calls would give 2 contacts at the roof's apex.
        const int naive =
            (geometry::disc_segment(Vec<2>(0.0, 0.59), 0.1, roof[0], roof[1]).overlap > 0) +
            (geometry::disc_segment(Vec<2>(0.0, 0.59), 0.1, roof[1], roof[2]).overlap > 0);
        row("a disc on a convex polyline vertex is one contact (two disc-segment tests give " +
                std::to_string(naive) + ")",
            convex, 1.0, "contacts", convex == 1 && e1);
        row("a disc on a vertex of a straight polyline with a repeated vertex is one contact",
            straight, 1.0, "contacts", straight == 1 && e2);
        row("a disc in a concave corner touching both segment interiors is two contacts", concave,
            2.0, "contacts", concave == 2 && e3);
        row("a disc beyond the last vertex is one end-point contact", end_point, 1.0, "contacts",
            end_point == 1 && e4);
    }
    // Random disc-segment and sphere-triangle decisions against CGAL, far from the origin too.
    {
        Random rng(5);
        long long wrong2 = 0, wrong3 = 0;
        for (int q = 0; q < pairs; ++q) {
            const double origin = q % 2 ? 1e6 : 0.0, r = rng.uniform(1e-5, 1e-3);
            auto p2 = [&]() { return Vec<2>(origin + rng.uniform(0, 2e-3), rng.uniform(0, 2e-3)); };
            auto p3 = [&]() {
                return Vec<3>(origin + rng.uniform(0, 2e-3), rng.uniform(0, 2e-3),
                              rng.uniform(0, 2e-3));
            };
            const Vec<2> c2 = p2(), a2 = p2(), b2 = q % 7 == 0 ? a2 : p2();
            const auto g2 = geometry::disc_segment(c2, r, a2, b2);
            const double scale2 = r + (c2 - a2).norm() + (b2 - a2).norm();
            if (std::abs(g2.overlap) > 32.0 * u * scale2 &&
                (g2.overlap > 0.0) != (oracle::exact::disc_segment_gap_sign(c2, r, a2, b2) < 0))
                ++wrong2;
            const Vec<3> c3 = p3(), a3 = p3(), b3 = p3();
            // Every 5th triangle degenerate (c on the line ab).
            const Vec<3> t3 = q % 5 == 0 ? Vec<3>(a3 + 0.5 * (b3 - a3)) : p3();
            const auto g3 = geometry::sphere_triangle(c3, r, a3, b3, t3);
            const double scale3 = r + (c3 - a3).norm() + (b3 - a3).norm() + (t3 - a3).norm();
            if (std::abs(g3.overlap) > 32.0 * u * scale3 &&
                (g3.overlap > 0.0) !=
                    (oracle::exact::sphere_triangle_gap_sign(c3, r, a3, b3, t3) < 0))
                ++wrong3;
        }
        row("disc-segment decisions equal CGAL's outside the round-off band", double(wrong2), 0.0,
            "wrong decisions", wrong2 == 0);
        row("sphere-triangle decisions equal CGAL's outside the round-off band (incl. degenerate "
            "triangles)",
            double(wrong3), 0.0, "wrong decisions", wrong3 == 0);
    }
    s.tables.push_back(t);
    s.discussion = "All degenerate cases are handled by construction: differences are formed "
                   "before any product (full precision 1e6 m out), coincident centres and "
                   "zero-length features get fixed fallback normals, and polyline vertices are "
                   "owned by the vertex, not by both segments.";
    s.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
}

} // namespace demefg::cases
