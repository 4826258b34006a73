// Collision-angle measures of a travel (cases/asperity/collision_angles.hpp).
#include "cases/asperity/collision_angles.hpp"

#include "oracles/asperity/profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace demefg::cases {

CollisionAngleSummary summarise_collision_angles(const AsperitySetup& s,
                                                 const AsperityMeasurement& m) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    CollisionAngleSummary c;
    c.collisions = int(m.first_contacts.size());
    c.mean_angle = c.max_angle = c.relative_distance = nan;
    if (m.first_contacts.empty()) return c;
    double sum = 0.0;
    const FirstContact* largest = &m.first_contacts.front();
    for (const auto& f : m.first_contacts) {
        sum += f.angle;
        if (f.angle > largest->angle) largest = &f;
    }
    c.mean_angle = sum / double(c.collisions);
    c.max_angle = largest->angle;
    c.max_angle_base = largest->base;
    c.max_angle_distance = largest->x - s.surface.centre_x.front();
    if (m.outcome == TravelOutcome::rests) {
        c.relative_distance = c.max_angle_distance / m.travel_distance;
        // At rest against that base disc: its centre distance r + r_j, to the DEM's static
        // overlap ((m g / k_H)^(2/3) ~ 3e-5 m at the thesis values) with a margin of 3.
        const auto j = std::size_t(largest->base);
        const double gap = std::hypot(m.rest_x - s.surface.centre_x[j], m.rest_y) -
                           (s.radius + s.surface.radius[j]);
        c.rests_at_max_angle = std::abs(gap) <= 1e-4;
    }
    return c;
}

double first_contact_excess(const AsperitySetup& s, const AsperityMeasurement& m,
                            double slack_fixed, double slack_per_radius) {
    double worst = -1e9;
    for (const auto& f : m.first_contacts) {
        double valley = 0.0;
        try {
            valley = oracle::valley_collision_angle(s.surface, f.base, s.radius);
        } catch (const std::invalid_argument&) { // circles apart: disc j-1 cannot be touched
            continue;
        }
        const auto j = std::size_t(f.base);
        const double big = s.radius + s.surface.radius[j];
        const double px = s.surface.centre_x[j] + big * std::cos(valley);
        const double py = big * std::sin(valley);
        const double qx = px - s.surface.centre_x[j - 1], qy = py; // from disc j-1's centre
        const double sin_alpha =
            std::abs(std::cos(valley) * qy - std::sin(valley) * qx) / std::hypot(qx, qy);
        const double slack = slack_fixed + slack_per_radius * big;
        worst = std::max(worst, (f.angle - valley) / (slack / (big * sin_alpha)));
    }
    return worst;
}

double dissipated_through_collision(const AsperityMeasurement& m, int k) {
    const int reached = int(m.first_contacts.size());
    if (reached > k) return m.first_contacts[std::size_t(k)].dissipated_before;
    if (reached == k && m.outcome == TravelOutcome::rests) return m.energy_dissipated;
    return std::numeric_limits<double>::quiet_NaN();
}

} // namespace demefg::cases
