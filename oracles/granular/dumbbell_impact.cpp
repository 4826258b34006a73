// Impulse impact of a rigid dumbbell on a frictionless plane; the derivation is in
// dumbbell_impact.hpp.
#include "oracles/granular/dumbbell_impact.hpp"

#include "oracles/common/argument_checks.hpp"

#include <cmath>

namespace demefg::oracle {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

} // namespace

double dumbbell_kinetic_energy(double mass, double inertia, const Eigen::Vector2d& velocity,
                               double angular_velocity) {
    return 0.5 * mass * velocity.squaredNorm() +
           0.5 * inertia * angular_velocity * angular_velocity;
}

DumbbellImpact dumbbell_impact(const Dumbbell& body, const Eigen::Vector2d& normal,
                               double restitution) {
    using detail::require;
    using detail::require_non_negative;
    using detail::require_positive;
    require_positive("dumbbell_impact: mass", body.mass);
    require_positive("dumbbell_impact: inertia", body.inertia);
    require_positive("dumbbell_impact: disc_radius", body.disc_radius);
    require_non_negative("dumbbell_impact: half_distance", body.half_distance);
    require(std::isfinite(body.angle), "dumbbell_impact: angle", body.angle, "(-inf, inf)");
    require(restitution >= 0.0 && restitution <= 1.0, "dumbbell_impact: restitution", restitution,
            "[0, 1]");
    require(std::isfinite(body.velocity.squaredNorm()), "dumbbell_impact: |velocity|",
            body.velocity.norm(), "(-inf, inf)");
    require(std::isfinite(body.angular_velocity), "dumbbell_impact: angular_velocity",
            body.angular_velocity, "(-inf, inf)");
    const double length = normal.norm();
    require(std::isfinite(length) && length > 0.0, "dumbbell_impact: |normal|", length, "(0, inf)");
    const Eigen::Vector2d n = normal / length;
    const Eigen::Vector2d axis(std::cos(body.angle), std::sin(body.angle));
    const double d = body.half_distance, r = body.disc_radius;

    DumbbellImpact out;
    // The disc whose centre is lower along n touches: disc 1 at +d a, disc 2 at -d a.
    const double side = axis.dot(n) <= 0.0 ? 1.0 : -1.0;
    out.touching_disc = side > 0.0 ? 1 : 2;
    out.contact_arm = side * d * axis - r * n;
    out.other_disc_gap = (-side * d * axis - out.contact_arm).dot(n) - r;
    const double arm = cross(out.contact_arm, n); // r_c x n
    const Eigen::Vector2d point_velocity =
        body.velocity +
        body.angular_velocity * Eigen::Vector2d(-out.contact_arm.y(), out.contact_arm.x());
    out.normal_speed = -point_velocity.dot(n);
    require(out.normal_speed > 0.0, "dumbbell_impact: approach speed v_n", out.normal_speed,
            "(0, inf) (the contact point must approach the plane)");
    out.impulse =
        (1.0 + restitution) * out.normal_speed / (1.0 / body.mass + arm * arm / body.inertia);
    out.velocity = body.velocity + (out.impulse / body.mass) * n;
    out.angular_velocity = body.angular_velocity + (out.impulse / body.inertia) * arm;
    return out;
}

} // namespace demefg::oracle
