// Geometry, collision map and input validation shared by the asperity references.
#include "oracles/asperity/model.hpp"

#include "oracles/common/argument_checks.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace demefg::oracle {

using detail::format_number;
using detail::require;
using detail::require_positive;

AsperitySurface even_asperity_surface(int count, double base_radius, double gap_ratio) {
    require(count >= 2, "base_count", double(count), "[2, inf)");
    require_positive("base_radius", base_radius);
    require(std::isfinite(gap_ratio) && gap_ratio >= 0.0, "gap_ratio", gap_ratio, "[0, inf)");
    AsperitySurface s;
    const double spacing = (2.0 + gap_ratio) * base_radius;
    for (int j = 0; j < count; ++j) {
        s.centre_x.push_back(base_radius + spacing * j);
        s.radius.push_back(base_radius);
    }
    return s;
}

void validate_asperity_surface(const AsperitySurface& s) {
    require(s.size() >= 2 && s.radius.size() == s.size(), "base_count", double(s.size()),
            "[2, inf) (with one radius per centre)");
    for (std::size_t j = 0; j < s.size(); ++j) {
        require_positive("base_radius", s.radius[j]);
        require(std::isfinite(s.centre_x[j]), "base_centre_x", s.centre_x[j], "finite");
        if (j > 0) {
            const double gap = s.centre_x[j] - s.centre_x[j - 1] - s.radius[j] - s.radius[j - 1];
            require(gap >= -1e-12 * (s.radius[j] + s.radius[j - 1]), "base_gap", gap,
                    "[0, inf) m (base discs in increasing x, not overlapping)");
        }
    }
}

void validate_asperity_input(const AsperityInput& in, bool needs_tolerance) {
    const AsperitySurface& s = in.surface;
    validate_asperity_surface(s);
    require_positive("radius", in.radius);
    require_positive("mass", in.mass);
    require_positive("gravity", in.gravity);
    require(in.restitution >= 0.0 && in.restitution <= 1.0, "restitution_coefficient",
            in.restitution, "[0, 1]");
    // Below 1e-6 m/s a bounce, chatter_speed^2/(2g) high, is lower than the event-driven
    // solver's root slack (oracles/asperity/event_driven.cpp).
    require(std::isfinite(in.chatter_speed) && in.chatter_speed >= 1e-6, "chatter_speed",
            in.chatter_speed, "[1e-6, inf) m/s");
    if (needs_tolerance)
        require(in.relative_tolerance >= 1e-13 && in.relative_tolerance <= 1e-3,
                "relative_tolerance", in.relative_tolerance, "[1e-13, 1e-3]");
    require(std::isfinite(in.sample_interval) && in.sample_interval >= 0.0, "sample_interval",
            in.sample_interval, "[0, inf) s");
    require(std::isfinite(in.start_vx) && std::isfinite(in.start_vy), "start_velocity",
            std::hypot(in.start_vx, in.start_vy), "finite");
    // Built with += (operator+ chains trip a GCC 12 -Wrestrict false positive).
    std::string x_range = "[";
    x_range += format_number(s.centre_x.front());
    x_range += ", ";
    x_range += format_number(s.centre_x.back());
    x_range += ") m (between the first and the last base disc centre)";
    require(in.start_x >= s.centre_x.front() && in.start_x < s.centre_x.back(), "start_x",
            in.start_x, x_range.c_str());
    std::string y_range = "[";
    y_range += format_number(in.radius);
    y_range += ", inf) m (above the substrate)";
    require(in.start_y >= in.radius * (1.0 - 1e-12), "start_y", in.start_y, y_range.c_str());
    for (std::size_t j = 0; j < s.size(); ++j) {
        const double gap = asperity_detail::base_gap(s, int(j), in.radius, in.start_x, in.start_y);
        const double touch_tolerance = 1e-12 * (in.radius + s.radius[j]);
        if (gap < -touch_tolerance)
            throw std::invalid_argument("start (" + format_number(in.start_x) + ", " +
                                        format_number(in.start_y) + ") m overlaps base disc " +
                                        std::to_string(j) + " by " + format_number(-gap) +
                                        " m: the centre distance must be >= r + r_j = " +
                                        format_number(in.radius + s.radius[j]) + " m");
    }
}

namespace asperity_detail {

Vec2 base_normal(const AsperitySurface& s, int j, double x, double y) {
    const double dx = x - s.centre_x[std::size_t(j)];
    const double d = std::hypot(dx, y);
    return {dx / d, y / d};
}

double base_gap(const AsperitySurface& s, int j, double radius, double x, double y) {
    return std::hypot(x - s.centre_x[std::size_t(j)], y) - radius - s.radius[std::size_t(j)];
}

int valley_of(const AsperitySurface& s, double x) {
    const auto it = std::upper_bound(s.centre_x.begin(), s.centre_x.end(), x);
    const int k = int(it - s.centre_x.begin()) - 1;
    return std::clamp(k, 0, int(s.size()) - 2);
}

double pocket_free_play(const AsperitySurface& s, int k, double radius) {
    const auto reach = [&](std::size_t j) {
        const double big = radius + s.radius[j];
        return std::sqrt(big * big - radius * radius);
    };
    const auto a = std::size_t(k), b = a + 1;
    return s.centre_x[b] - s.centre_x[a] - reach(a) - reach(b);
}

double pocket_escape_height(const AsperitySurface& s, int k, double radius) {
    const auto a = std::size_t(k);
    return radius + std::min(s.radius[a], s.radius[a + 1]);
}

double collide(Vec2& velocity, Vec2 normal, double restitution) {
    const double vn = dot(velocity, normal);
    velocity.x -= (1.0 + restitution) * vn * normal.x;
    velocity.y -= (1.0 + restitution) * vn * normal.y;
    return vn;
}

} // namespace asperity_detail

} // namespace demefg::oracle
