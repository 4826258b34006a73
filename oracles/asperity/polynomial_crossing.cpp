// The earliest sign change of a quartic; see oracles/asperity/polynomial_crossing.hpp.
#include "oracles/asperity/polynomial_crossing.hpp"

#include "oracles/common/brent_root.hpp"

#include <gsl/gsl_poly.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace demefg::oracle::asperity_detail {

double evaluate(const Quartic& p, double t) {
    return p[0] + t * (p[1] + t * (p[2] + t * (p[3] + t * p[4])));
}

namespace {

/// The real roots of p' = p[1] + 2 p[2] t + 3 p[3] t^2 + 4 p[4] t^3 in (0, horizon), sorted.
std::vector<double> critical_points(const Quartic& p, double horizon) {
    const double d0 = p[1], d1 = 2.0 * p[2], d2 = 3.0 * p[3], d3 = 4.0 * p[4];
    double r[3] = {0.0, 0.0, 0.0};
    int n = 0;
    if (d3 != 0.0) {
        n = gsl_poly_solve_cubic(d2 / d3, d1 / d3, d0 / d3, &r[0], &r[1], &r[2]);
    } else if (d2 != 0.0 || d1 != 0.0) {
        n = gsl_poly_solve_quadratic(d2, d1, d0, &r[0], &r[1]); // handles d2 = 0 (linear)
    }
    std::vector<double> out;
    for (int i = 0; i < n; ++i)
        if (r[i] > 0.0 && r[i] < horizon) out.push_back(r[i]);
    std::sort(out.begin(), out.end());
    return out;
}

bool crosses(double before, double after, int direction) {
    const bool down = before > 0.0 && after <= 0.0;
    const bool up = before < 0.0 && after >= 0.0;
    return direction < 0 ? down : direction > 0 ? up : (down || up);
}

} // namespace

std::optional<double> first_crossing(const Quartic& p, int direction, double horizon) {
    if (!(horizon > 0.0))
        throw std::invalid_argument("first_crossing: horizon = " + std::to_string(horizon) +
                                    " s, must be > 0");
    std::vector<double> ends = critical_points(p, horizon);
    ends.push_back(horizon);
    double a = 0.0, fa = p[0];
    for (double b : ends) {
        const double fb = evaluate(p, b);
        if (crosses(fa, fb, direction)) {
            if (fb == 0.0) return b;
            return detail::brent_root([&p](double t) { return evaluate(p, t); }, a, b,
                                      "asperity flight event");
        }
        a = b;
        fa = fb;
    }
    return std::nullopt;
}

} // namespace demefg::oracle::asperity_detail
