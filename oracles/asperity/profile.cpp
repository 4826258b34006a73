// Height statistics and collision angles of an asperity surface (oracles/asperity/profile.hpp).
#include "oracles/asperity/profile.hpp"

#include "oracles/common/argument_checks.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace demefg::oracle {

using detail::format_number;
using detail::require;
using detail::require_non_negative;
using detail::require_positive;

ProfileStatistics profile_statistics(const AsperitySurface& s) {
    validate_asperity_surface(s);
    const std::size_t n = s.size();
    double area = 0.0, square = 0.0; // int h dx [m^2], int h^2 dx [m^3]
    for (std::size_t j = 0; j < n; ++j) {
        const double r = s.radius[j];
        const double share = (j == 0 || j + 1 == n) ? 0.5 : 1.0; // end discs: half inside
        area += share * std::numbers::pi * r * r / 2.0;
        square += share * 4.0 * r * r * r / 3.0;
    }
    ProfileStatistics p;
    p.length = s.centre_x.back() - s.centre_x.front();
    p.mean = area / p.length;
    p.variance = square / p.length - p.mean * p.mean;
    return p;
}

namespace {

struct Integrand {
    const AsperitySurface* surface;
    int power; // 1: h, 2: h^2
};

// h(x)^power, finding the disc under x by a scan (no use of the row's structure).
double height_power(double x, void* data) {
    const auto& in = *static_cast<const Integrand*>(data);
    const AsperitySurface& s = *in.surface;
    for (std::size_t j = 0; j < s.size(); ++j) {
        const double d = x - s.centre_x[j];
        if (std::abs(d) <= s.radius[j]) {
            const double h2 = std::max(0.0, s.radius[j] * s.radius[j] - d * d);
            return in.power == 2 ? h2 : std::sqrt(h2);
        }
    }
    return 0.0;
}

double integrate(const AsperitySurface& s, int power, std::vector<double> points,
                 double tolerance) {
    constexpr std::size_t extra_intervals = 1000;
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(points.size() + extra_intervals);
    Integrand in{&s, power};
    gsl_function f{&height_power, &in};
    double value = 0.0, error = 0.0;
    gsl_error_handler_t* previous = gsl_set_error_handler_off();
    const int status = gsl_integration_qagp(&f, points.data(), points.size(), tolerance, 0.0,
                                            points.size() + extra_intervals, w, &value, &error);
    gsl_set_error_handler(previous);
    gsl_integration_workspace_free(w);
    if (status != GSL_SUCCESS)
        throw std::runtime_error(std::string("profile_statistics_by_quadrature: QAGP failed: ") +
                                 gsl_strerror(status));
    return value;
}

} // namespace

ProfileStatistics profile_statistics_by_quadrature(const AsperitySurface& s, double tolerance) {
    validate_asperity_surface(s);
    require_positive("tolerance", tolerance);
    const double a = s.centre_x.front(), b = s.centre_x.back();
    std::vector<double> points;
    for (std::size_t j = 0; j < s.size(); ++j)
        for (double x : {s.centre_x[j] - s.radius[j], s.centre_x[j], s.centre_x[j] + s.radius[j]})
            if (x >= a && x <= b) points.push_back(x);
    std::sort(points.begin(), points.end());
    // Touching discs share an edge up to round-off: merge points closer than 1e-9 r_max (an
    // interval of a few ulps makes QAGP report a singularity).
    const double r_max = *std::max_element(s.radius.begin(), s.radius.end());
    points.erase(std::unique(points.begin(), points.end(),
                             [&](double u, double v) { return v - u < 1e-9 * r_max; }),
                 points.end());
    ProfileStatistics p;
    p.length = b - a;
    p.mean = integrate(s, 1, points, tolerance * r_max * p.length) / p.length;
    const double square = integrate(s, 2, points, tolerance * r_max * r_max * p.length) / p.length;
    p.variance = square - p.mean * p.mean;
    return p;
}

double even_profile_mean(double base_radius, double gap_ratio) {
    require_positive("base_radius", base_radius);
    require_non_negative("gap_ratio", gap_ratio);
    return std::numbers::pi * base_radius / (2.0 * (2.0 + gap_ratio));
}

double even_profile_variance(double base_radius, double gap_ratio) {
    require_positive("base_radius", base_radius);
    require_non_negative("gap_ratio", gap_ratio);
    const double q = 2.0 + gap_ratio;
    const double pi2 = std::numbers::pi * std::numbers::pi;
    return base_radius * base_radius * (4.0 / (3.0 * q) - pi2 / (4.0 * q * q));
}

double even_collision_angle(double radius, double base_radius, double gap_ratio) {
    require_positive("radius", radius);
    require_positive("base_radius", base_radius);
    require_non_negative("gap_ratio", gap_ratio);
    const double ratio = base_radius * (1.0 + 0.5 * gap_ratio) / (radius + base_radius);
    if (!(ratio < 1.0))
        throw std::invalid_argument("gap_ratio = " + format_number(gap_ratio) +
                                    " is outside the range where a disc of radius " +
                                    format_number(radius) +
                                    " m touches both base discs of a valley: [0, " +
                                    format_number(2.0 * radius / base_radius) + ")");
    return std::numbers::pi - std::acos(ratio);
}

double valley_collision_angle(const AsperitySurface& s, int j, double radius) {
    validate_asperity_surface(s);
    require_positive("radius", radius);
    require(j >= 1 && j < int(s.size()), "base disc index j", double(j),
            "[1, number of base discs)");
    const auto k = std::size_t(j);
    const double a = radius + s.radius[k - 1]; // reach from disc j-1's centre [m]
    const double b = radius + s.radius[k];     // reach from disc j's centre [m]
    const double d = s.centre_x[k] - s.centre_x[k - 1];
    // The intersection lies at u from disc j-1's centre along x: a^2 - u^2 = b^2 - (d - u)^2.
    const double u = (a * a - b * b + d * d) / (2.0 * d);
    const double height2 = a * a - u * u;
    if (!(height2 > 0.0))
        throw std::invalid_argument("base disc " + std::to_string(j) +
                                    ": a moving disc of radius " + format_number(radius) +
                                    " m cannot touch both discs of the valley before it");
    return std::atan2(std::sqrt(height2), u - d); // from disc j's centre to the moving centre
}

} // namespace demefg::oracle
