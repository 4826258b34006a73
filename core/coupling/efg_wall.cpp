#include "coupling/efg_wall.hpp"

#include "geometry/narrow_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace demefg::coupling {

EfgBoundaryWall::EfgBoundaryWall(const EfgBoundary& boundary, ContactVelocityRule rule)
    : boundary_(&boundary), rule_(rule) {
    if (rule == ContactVelocityRule::thesis_linear && !boundary.points_are_nodes())
        throw std::invalid_argument("contact_velocity = thesis_linear: eq. 6.40 interpolates "
                                    "nodal parameters, so every boundary point must be a node");
    const int dofs = 2 * boundary.approximation().nodes().size();
    set_state(Eigen::VectorXd::Zero(dofs), Eigen::VectorXd::Zero(dofs));
}

double EfgBoundaryWall::set_state(const Eigen::VectorXd& parameters,
                                  const Eigen::VectorXd& velocities) {
    boundary_->deformed_positions(parameters, scratch_);
    for (auto& x : scratch_)
        x += translation_;
    double jump = 0.0;
    if (vertices_.size() == scratch_.size())
        for (std::size_t k = 0; k < scratch_.size(); ++k)
            jump = std::max(jump, (scratch_[k] - vertices_[k]).norm());
    std::swap(vertices_, scratch_);
    boundary_->point_velocities(velocities, vertex_velocity_);
    parameter_velocity_ = velocities;
    return jump;
}

void EfgBoundaryWall::touch(const Vec2& centre, double radius,
                            std::vector<dem::WallContact<2>>& out) const {
    dem::touch_polyline(vertices_, centre, radius, out);
}

double EfgBoundaryWall::distance(const Vec2& centre) const {
    return dem::polyline_distance(vertices_, centre);
}

double EfgBoundaryWall::extent_from(const Vec2& point) const {
    return dem::farthest_vertex_distance<2>(vertices_, point);
}

void EfgBoundaryWall::transform(const dem::Rotation<2>& rotation, const Vec2& centre,
                                const Vec2& translation) {
    if (!rotation.isIdentity(0.0))
        throw std::logic_error("efg-boundary wall: a prescribed rotation is not supported (the "
                               "body's displacement field does not turn with it)");
    dem::transform_vertices<2>(vertices_, rotation, centre, translation);
    translation_ += translation;
}

BoundaryLocation EfgBoundaryWall::locate(const Vec2& x, int feature,
                                         const std::vector<Vec2>& vertices) {
    const int last_segment = int(vertices.size()) - 2;
    if (feature % 2 == 1) { // vertex j
        const int j = feature / 2;
        return j <= last_segment ? BoundaryLocation{j, 0.0} : BoundaryLocation{last_segment, 1.0};
    }
    const int k = feature / 2;
    const double s = geometry::closest_segment_parameter<2>(x, vertices[std::size_t(k)],
                                                            vertices[std::size_t(k) + 1]);
    return {k, std::clamp(s, 0.0, 1.0)};
}

Vec2 EfgBoundaryWall::contact_velocity(const Vec2& x, int feature) const {
    const BoundaryLocation at = locate(x, feature);
    return boundary_->contact_velocity(rule_, at.segment, at.fraction, parameter_velocity_) +
           velocity;
}

double EfgBoundaryWall::deform(double dt) {
    double moved = 0.0;
    for (std::size_t k = 0; k < vertices_.size(); ++k) {
        vertices_[k] += dt * vertex_velocity_[k];
        moved = std::max(moved, dt * vertex_velocity_[k].norm());
    }
    return moved;
}

} // namespace demefg::coupling
