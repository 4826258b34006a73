// The union's moments as a sum over boundary arcs of signed fans from a pole P (see the header).
//
// Pieces, coordinates relative to P, p = c - P the arc's circle centre, r its radius, the arc
// from angle a to b (D = b - a), e(t) = (cos t, sin t):
//   sector (c; a, b):  A = r^2 D / 2,  S = A p + s,  s = r^3/3 (sin b - sin a, cos a - cos b),
//                      J = r^4 D / 4 + 2 p . s + A |p|^2   (its moments about c, shifted);
//   triangle (0, u, v): A = (u x v)/2,  S = A (u + v)/3,  J = A (|u|^2 + u . v + |v|^2)/6,
//                      for (P, c + r e(a), c) and (P, c, c + r e(b)).
// The differences of sines and cosines are taken in half-angle form (m = (a + b)/2,
// h = (b - a)/2: sin b - sin a = 2 cos m sin h, cos a - cos b = 2 sin m sin h), free of
// cancellation for short arcs. A circle with no cover is a full disc, taken in closed form.
//
// Arc selection. Member j's interior covers the open interval (phi - alpha, phi + alpha) of
// circle i, phi the direction from c_i to c_j and alpha the half-angle of the common chord
// seen from c_i. With the chord's foot at distance f = (d^2 + (r_i - r_j)(r_i + r_j))/(2d)
// from c_i and its half-length k from the factored product
//   (2 d k)^2 = (r_i + r_j - d)(r_i + r_j + d)(d - r_i + r_j)(d + r_i - r_j),
// alpha_i = atan2(k, f) and alpha_j = atan2(k, d - f): both circles take their ends from the
// same chord, so the boundary closes to round-off even for nearly tangent members. The
// uncovered rest of circle i (the complement of the merged intervals) is its share of the
// boundary. j contains i when r_j - r_i >= d (antisymmetric in floating point); of identical
// members the earlier one covers the later.
#include "dem/clump_mass.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace demefg::dem {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

double cross(const Vec<2>& u, const Vec<2>& v) {
    return u.x() * v.y() - u.y() * v.x();
}

Vec<2> unit(double t) {
    return Vec<2>(std::cos(t), std::sin(t));
}

/// Accumulated moments about the pole: area, first moment, polar moment.
struct Moments {
    double area = 0.0;
    Vec<2> first = Vec<2>::Zero();
    double polar = 0.0;
};

void add_triangle(Moments& m, const Vec<2>& u, const Vec<2>& v) {
    const double a = 0.5 * cross(u, v);
    m.area += a;
    m.first += a * (u + v) / 3.0;
    m.polar += a * (u.squaredNorm() + u.dot(v) + v.squaredNorm()) / 6.0;
}

/// The fan of the arc of circle (p, r) from angle a to b (a < b) about the pole.
void add_arc(Moments& m, const Vec<2>& p, double r, double a, double b) {
    const double span = b - a, mid = 0.5 * (a + b), sin_h = std::sin(0.5 * span);
    const double area = 0.5 * r * r * span;
    const Vec<2> s =
        (r * r * r / 3.0) * Vec<2>(2.0 * std::cos(mid) * sin_h, 2.0 * std::sin(mid) * sin_h);
    m.area += area;
    m.first += area * p + s;
    m.polar += 0.25 * r * r * r * r * span + 2.0 * p.dot(s) + area * p.squaredNorm();
    add_triangle(m, p + r * unit(a), p);
    add_triangle(m, p, p + r * unit(b));
}

void add_full_circle(Moments& m, const Vec<2>& p, double r) {
    const double area = std::numbers::pi * r * r;
    m.area += area;
    m.first += area * p;
    m.polar += 0.5 * area * r * r + area * p.squaredNorm();
}

void check_members(const std::vector<ClumpMember>& members) {
    if (members.empty())
        throw std::invalid_argument("clump members: none given; allowed: at least one disc");
    for (std::size_t k = 0; k < members.size(); ++k) {
        const ClumpMember& m = members[k];
        if (!(std::isfinite(m.radius) && m.radius > 0.0)) {
            std::ostringstream s;
            s << "clump member " << k << ": radius = " << m.radius
              << " m is outside the allowed range (0, inf) (finite)";
            throw std::invalid_argument(s.str());
        }
        if (!std::isfinite(m.centre.squaredNorm())) {
            std::ostringstream s;
            s << "clump member " << k << ": centre = (" << m.centre.x() << ", " << m.centre.y()
              << ") m is not finite";
            throw std::invalid_argument(s.str());
        }
    }
}

} // namespace

UnionMoments union_moments(const std::vector<ClumpMember>& members) {
    check_members(members);
    const std::size_t n = members.size();
    // Pole: the r^2-weighted mean of the centres, near the centroid.
    Vec<2> pole = Vec<2>::Zero();
    double weight = 0.0;
    for (const auto& m : members) {
        pole += m.radius * m.radius * m.centre;
        weight += m.radius * m.radius;
    }
    pole /= weight;

    // Covered intervals of each circle: (begin, end) with begin in [0, 2 pi).
    std::vector<std::vector<std::pair<double, double>>> covered(n);
    std::vector<char> inside(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const double ri = members[i].radius, rj = members[j].radius;
            const Vec<2> dc = members[j].centre - members[i].centre;
            const double d = dc.norm();
            if (d >= ri + rj) continue; // apart or externally tangent: no cover
            if (d == 0.0 && ri == rj) { // identical: the earlier covers the later
                inside[j] = 1;
                continue;
            }
            if (rj - ri >= d) { // i inside j
                inside[i] = 1;
                continue;
            }
            if (ri - rj >= d) { // j inside i
                inside[j] = 1;
                continue;
            }
            const double foot = (d * d + (ri - rj) * (ri + rj)) / (2.0 * d);
            const double product = (ri + rj - d) * (ri + rj + d) * (d - ri + rj) * (d + ri - rj);
            const double half_chord = std::sqrt(std::max(product, 0.0)) / (2.0 * d);
            const double phi = std::atan2(dc.y(), dc.x());
            const double alpha_i = std::atan2(half_chord, foot);
            const double alpha_j = std::atan2(half_chord, d - foot);
            auto cover = [&](std::size_t k, double direction, double alpha) {
                double begin = std::fmod(direction - alpha, two_pi);
                if (begin < 0.0) begin += two_pi;
                covered[k].emplace_back(begin, begin + 2.0 * alpha);
            };
            cover(i, phi, alpha_i);
            cover(j, phi + std::numbers::pi, alpha_j);
        }

    Moments total;
    for (std::size_t i = 0; i < n; ++i) {
        if (inside[i]) continue;
        const Vec<2> p = members[i].centre - pole;
        const double r = members[i].radius;
        auto& intervals = covered[i];
        if (intervals.empty()) {
            add_full_circle(total, p, r);
            continue;
        }
        std::sort(intervals.begin(), intervals.end());
        // Angles measured from the first cover's begin: the uncovered gaps of [base, base + 2 pi).
        const double base = intervals.front().first;
        std::vector<std::pair<double, double>> gaps;
        double reach = intervals.front().second;
        for (std::size_t k = 1; k < intervals.size(); ++k) {
            if (intervals[k].first > reach) gaps.emplace_back(reach, intervals[k].first);
            reach = std::max(reach, intervals[k].second);
        }
        if (reach < base + two_pi) gaps.emplace_back(reach, base + two_pi);
        // A cover reaching past base + 2 pi wraps round onto the start of the circle.
        const double wrapped = reach - two_pi;
        for (auto [a, b] : gaps) {
            if (b <= wrapped) continue;
            a = std::max(a, wrapped);
            if (b > a) add_arc(total, p, r, a, b);
        }
    }
    UnionMoments out;
    out.area = total.area;
    const Vec<2> g = total.first / total.area; // centroid relative to the pole
    out.centroid = pole + g;
    out.polar_moment = total.polar - total.area * g.squaredNorm();
    return out;
}

void validate_clump_members(const std::vector<ClumpMember>& members) {
    check_members(members);
    const std::size_t n = members.size();
    double r_min = members[0].radius, r_max = members[0].radius;
    for (const auto& m : members) {
        r_min = std::min(r_min, m.radius);
        r_max = std::max(r_max, m.radius);
    }
    if (r_max > max_member_radius_ratio * r_min) {
        std::ostringstream s;
        s << "clump members: max/min radius = " << r_max / r_min
          << " is outside the allowed range [1, " << max_member_radius_ratio << "]";
        throw std::invalid_argument(s.str());
    }
    // Connectivity: a breadth-first search over touching or overlapping members.
    std::vector<char> reached(n, 0);
    std::vector<std::size_t> queue{0};
    reached[0] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const ClumpMember& a = members[queue[q]];
        for (std::size_t j = 0; j < n; ++j) {
            if (reached[j]) continue;
            const double reach = (a.radius + members[j].radius) * (1.0 + 1e-12);
            if ((members[j].centre - a.centre).norm() <= reach) {
                reached[j] = 1;
                queue.push_back(j);
            }
        }
    }
    for (std::size_t j = 0; j < n; ++j)
        if (!reached[j]) {
            std::ostringstream s;
            s << "clump member " << j << " (centre (" << members[j].centre.x() << ", "
              << members[j].centre.y() << ") m, radius " << members[j].radius
              << " m) is disjoint from the rest; allowed: a connected clump (every member "
                 "overlapping or touching another)";
            throw std::invalid_argument(s.str());
        }
}

} // namespace demefg::dem
