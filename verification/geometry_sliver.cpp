// The narrow phase on sliver and near-degenerate triangles and segments against CGAL's exact
// squared distance (labels geometry, verification). The geometry.narrow_phase study's
// degenerate triangles are exactly flat (c on the line ab); a sliver, whose apex lies a
// relative 1e-18 ... 1e-12 off that line, is where a face test in floating point divides
// round-off by round-off, so it is the case that decides whether the degenerate branch's
// threshold is where it must be.
#define BOOST_TEST_MODULE geometry_sliver
#include <boost/test/unit_test.hpp>

#include "geometry/narrow_phase.hpp"
#include "oracles/exact_geometry/exact_contact.hpp"

#include <cmath>
#include <limits>
#include <random>

using namespace demefg;
using demefg::Vec;

namespace {

constexpr double u = std::numeric_limits<double>::epsilon();
constexpr unsigned seed = 20261216; // fixed: the layouts are reproducible

/// A unit vector perpendicular to v (v != 0).
Vec<3> perpendicular(const Vec<3>& v, std::mt19937& rng) {
    std::uniform_real_distribution<double> any(-1.0, 1.0);
    Vec<3> w(any(rng), any(rng), any(rng));
    w -= w.dot(v) / v.squaredNorm() * v;
    return w.normalized();
}

} // namespace

BOOST_AUTO_TEST_CASE(
    sphere_sliver_triangle_decisions_equal_cgal,
    *boost::unit_test::description(
        "20000 spheres near sliver triangles (apex a relative 1e-18 ... 1e-12 of the edge off "
        "the line of its base, edges 1e-3 m, near the origin and 1e6 m out): the narrow "
        "phase's overlap decision equals CGAL's exact one wherever |overlap| exceeds the "
        "round-off band 32 u (r + |x - a| + the edges + the distance from the origin)")) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    long wrong = 0, decided = 0, overlapping = 0;
    for (int q = 0; q < 20000; ++q) {
        const double origin = q % 2 ? 1e6 : 0.0, edge = 1e-3;
        const Vec<3> a(origin + edge * unit(rng), edge * unit(rng), edge * unit(rng));
        const Vec<3> ab = edge * perpendicular(Vec<3>(unit(rng), unit(rng), 1.0), rng);
        const Vec<3> b = a + ab;
        const double lift = std::pow(10.0, -18.0 + 6.0 * unit(rng)); // relative apex height
        const Vec<3> c = a + (-0.5 + 2.0 * unit(rng)) * ab + lift * edge * perpendicular(ab, rng);
        // A centre near the sliver, its radius about its distance so that about half overlap.
        const Vec<3> along = a + (-0.3 + 1.6 * unit(rng)) * ab;
        const Vec<3> off = perpendicular(ab, rng);
        const double distance = 2e-4 * unit(rng);
        const Vec<3> centre = along + distance * off;
        const double r = distance * (0.5 + unit(rng)) + 1e-6;
        const auto g = geometry::sphere_triangle(centre, r, a, b, c);
        const double band =
            32.0 * u * (r + (centre - a).norm() + (b - a).norm() + (c - a).norm() + origin);
        if (std::abs(g.overlap) <= band) continue;
        ++decided;
        const bool exact_overlap = oracle::exact::sphere_triangle_gap_sign(centre, r, a, b, c) < 0;
        overlapping += exact_overlap;
        if ((g.overlap > 0.0) != exact_overlap) ++wrong;
    }
    BOOST_TEST_MESSAGE(decided << " decided, " << overlapping << " overlapping, " << wrong
                               << " wrong");
    BOOST_TEST(decided > 15000);
    BOOST_TEST(overlapping > 3000); // both outcomes are exercised
    BOOST_TEST(wrong == 0);
}

BOOST_AUTO_TEST_CASE(
    disc_near_degenerate_segment_decisions_equal_cgal,
    *boost::unit_test::description(
        "20000 discs against segments of length 1e-18 ... 1e-3 m (down to zero length at "
        "round-off), near the origin and 1e6 m out: the overlap decision equals CGAL's exact "
        "one outside the round-off band 32 u (r + |x - a| + |b - a| + the distance from the "
        "origin)")) {
    std::mt19937 rng(seed + 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0), angle(0.0, 6.283185307179586);
    long wrong = 0, decided = 0;
    for (int q = 0; q < 20000; ++q) {
        const double origin = q % 2 ? 1e6 : 0.0;
        const Vec<2> a(origin + 1e-3 * unit(rng), 1e-3 * unit(rng));
        const double length = std::pow(10.0, -18.0 + 15.0 * unit(rng)), t = angle(rng);
        const Vec<2> b = a + length * Vec<2>(std::cos(t), std::sin(t));
        const double s = angle(rng), distance = 2e-4 * unit(rng);
        const Vec<2> centre = a + distance * Vec<2>(std::cos(s), std::sin(s));
        const double r = distance * (0.5 + unit(rng)) + 1e-9;
        const auto g = geometry::disc_segment(centre, r, a, b);
        const double band = 32.0 * u * (r + (centre - a).norm() + (b - a).norm() + origin);
        if (std::abs(g.overlap) <= band) continue;
        ++decided;
        if ((g.overlap > 0.0) != (oracle::exact::disc_segment_gap_sign(centre, r, a, b) < 0))
            ++wrong;
    }
    BOOST_TEST_MESSAGE(decided << " decided, " << wrong << " wrong");
    BOOST_TEST(decided > 15000);
    BOOST_TEST(wrong == 0);
}
