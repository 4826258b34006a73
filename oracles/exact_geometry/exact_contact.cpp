// The exact oracle of contact detection: CGAL box intersection, CGAL exact predicates and
// 256-bit MPFR constructions. The only translation unit that includes CGAL (compile cost).
#include "oracles/exact_geometry/exact_contact.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace demefg::oracle::exact {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;

template <int D> using Box = CGAL::Box_intersection_d::Box_with_info_d<double, D, std::size_t>;

/// x rounded down (up) by two ulps: fl(x -+ t) is within half an ulp of the exact x -+ t_exact
/// once t = fl(r + skin/2) is exact to a relative u, which is at most one ulp of the result
/// when |x| does not dwarf t; two ulps cover both roundings. Far from the origin (|x| >> t)
/// the bound is the ulp of x itself, again covered.
double down(double v) {
    const double inf = std::numeric_limits<double>::infinity();
    return std::nextafter(std::nextafter(v, -inf), -inf);
}
double up(double v) {
    const double inf = std::numeric_limits<double>::infinity();
    return std::nextafter(std::nextafter(v, inf), inf);
}

/// RAII holder of one MPFR number at the oracle's precision.
struct Mp {
    mpfr_t v;
    Mp() { mpfr_init2(v, 256); }
    explicit Mp(double x) {
        mpfr_init2(v, 256);
        mpfr_set_d(v, x, MPFR_RNDN); // exact: a double fits in 256 bits
    }
    ~Mp() { mpfr_clear(v); }
    Mp(const Mp&) = delete;
    Mp& operator=(const Mp&) = delete;
};

} // namespace

template <int D>
std::vector<std::pair<int, int>> box_pairs(const std::vector<Vec<D>>& centres,
                                           const std::vector<double>& radii,
                                           const std::vector<unsigned char>& fixed, double skin) {
    std::vector<Box<D>> boxes;
    boxes.reserve(centres.size());
    for (std::size_t i = 0; i < centres.size(); ++i) {
        double lo[D], hi[D];
        const double reach = radii[i] + 0.5 * skin;
        for (int k = 0; k < D; ++k) {
            lo[k] = down(centres[i][k] - reach);
            hi[k] = up(centres[i][k] + reach);
        }
        boxes.emplace_back(lo, hi, i);
    }
    std::vector<std::pair<int, int>> out;
    CGAL::box_self_intersection_d(
        boxes.begin(), boxes.end(),
        [&](const Box<D>& a, const Box<D>& b) {
            const std::size_t i = std::min(a.info(), b.info()), j = std::max(a.info(), b.info());
            if (fixed[i] && fixed[j]) return;
            out.emplace_back(int(i), int(j));
        },
        std::ptrdiff_t(10), CGAL::Box_intersection_d::CLOSED);
    std::sort(out.begin(), out.end());
    return out;
}

template <int D> int gap_sign(const Vec<D>& xi, double ri, const Vec<D>& xj, double rj) {
    FT d2 = 0;
    for (int k = 0; k < D; ++k) {
        const FT dk = FT(xi[k]) - FT(xj[k]);
        d2 += dk * dk;
    }
    const FT reach = FT(ri) + FT(rj);
    return int(CGAL::compare(d2, reach * reach));
}

template <int D>
void overlap_and_normal(const Vec<D>& xi, double ri, const Vec<D>& xj, double rj, double& overlap,
                        Vec<D>& normal) {
    Mp d2, distance, reach, delta, tmp;
    Mp dk[D];
    mpfr_set_zero(d2.v, 1);
    for (int k = 0; k < D; ++k) {
        Mp a(xi[k]), b(xj[k]);
        mpfr_sub(dk[k].v, a.v, b.v, MPFR_RNDN);
        mpfr_mul(tmp.v, dk[k].v, dk[k].v, MPFR_RNDN);
        mpfr_add(d2.v, d2.v, tmp.v, MPFR_RNDN);
    }
    mpfr_sqrt(distance.v, d2.v, MPFR_RNDN);
    Mp a(ri), b(rj);
    mpfr_add(reach.v, a.v, b.v, MPFR_RNDN);
    mpfr_sub(delta.v, reach.v, distance.v, MPFR_RNDN);
    overlap = mpfr_get_d(delta.v, MPFR_RNDN);
    const bool coincident = mpfr_zero_p(distance.v) != 0;
    for (int k = 0; k < D; ++k) {
        if (coincident) {
            normal[k] = 0.0;
            continue;
        }
        mpfr_div(tmp.v, dk[k].v, distance.v, MPFR_RNDN);
        normal[k] = mpfr_get_d(tmp.v, MPFR_RNDN);
    }
}

int disc_segment_gap_sign(const Vec<2>& x, double r, const Vec<2>& a, const Vec<2>& b) {
    const Kernel::Point_2 p(x[0], x[1]), pa(a[0], a[1]), pb(b[0], b[1]);
    const FT d2 = pa == pb ? CGAL::squared_distance(p, pa)
                           : CGAL::squared_distance(p, Kernel::Segment_2(pa, pb));
    return int(CGAL::compare(d2, FT(r) * FT(r)));
}

int sphere_triangle_gap_sign(const Vec<3>& x, double r, const Vec<3>& a, const Vec<3>& b,
                             const Vec<3>& c) {
    const Kernel::Point_3 p(x[0], x[1], x[2]);
    const Kernel::Triangle_3 t({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]});
    return int(CGAL::compare(CGAL::squared_distance(p, t), FT(r) * FT(r)));
}

template std::vector<std::pair<int, int>> box_pairs<2>(const std::vector<Vec<2>>&,
                                                       const std::vector<double>&,
                                                       const std::vector<unsigned char>&, double);
template std::vector<std::pair<int, int>> box_pairs<3>(const std::vector<Vec<3>>&,
                                                       const std::vector<double>&,
                                                       const std::vector<unsigned char>&, double);
template int gap_sign<2>(const Vec<2>&, double, const Vec<2>&, double);
template int gap_sign<3>(const Vec<3>&, double, const Vec<3>&, double);
template void overlap_and_normal<2>(const Vec<2>&, double, const Vec<2>&, double, double&, Vec<2>&);
template void overlap_and_normal<3>(const Vec<3>&, double, const Vec<3>&, double, double&, Vec<3>&);

} // namespace demefg::oracle::exact
