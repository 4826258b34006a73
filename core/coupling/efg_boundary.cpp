#include "coupling/efg_boundary.hpp"

#include "efg/field.hpp"

#include <sstream>
#include <stdexcept>

namespace demefg::coupling {

ContactVelocityRule contact_velocity_rule(const std::string& name) {
    if (name == "polyline") return ContactVelocityRule::polyline;
    if (name == "consistent") return ContactVelocityRule::consistent;
    if (name == "thesis_linear") return ContactVelocityRule::thesis_linear;
    throw std::invalid_argument("contact_velocity = " + name +
                                ": allowed polyline | consistent | thesis_linear");
}

std::string to_string(ContactVelocityRule rule) {
    switch (rule) {
    case ContactVelocityRule::polyline:
        return "polyline";
    case ContactVelocityRule::consistent:
        return "consistent";
    case ContactVelocityRule::thesis_linear:
        break;
    }
    return "thesis_linear";
}

EfgBoundary::EfgBoundary(const efg::MlsApproximation& approximation, std::vector<Vec2> reference,
                         std::vector<int> nodes)
    : approximation_(&approximation), reference_(std::move(reference)), nodes_(std::move(nodes)) {
    if (reference_.size() < 2)
        throw std::invalid_argument("EFG boundary: " + std::to_string(reference_.size()) +
                                    " points; at least 2 are needed (one segment)");
    for (std::size_t k = 0; k < reference_.size(); ++k) {
        if (!reference_[k].allFinite())
            throw std::invalid_argument("EFG boundary: point " + std::to_string(k) +
                                        " is not finite");
        if (k > 0 && reference_[k] == reference_[k - 1])
            throw std::invalid_argument("EFG boundary: points " + std::to_string(k - 1) + " and " +
                                        std::to_string(k) + " coincide (a zero-length segment)");
    }
    if (!nodes_.empty()) {
        if (nodes_.size() != reference_.size())
            throw std::invalid_argument("EFG boundary: " + std::to_string(nodes_.size()) +
                                        " nodes for " + std::to_string(reference_.size()) +
                                        " points");
        const auto& set = approximation.nodes();
        for (std::size_t k = 0; k < nodes_.size(); ++k)
            if (nodes_[k] < 0 || nodes_[k] >= set.size() ||
                (set.position(nodes_[k]) - reference_[k]).norm() >
                    1e-12 * (1.0 + reference_[k].norm())) {
                std::ostringstream s;
                s << "EFG boundary: point " << k << " (" << reference_[k].transpose()
                  << ") is not at node " << nodes_[k];
                throw std::invalid_argument(s.str());
            }
    }
    shapes_.resize(reference_.size());
    for (std::size_t k = 0; k < reference_.size(); ++k)
        approximation.evaluate(reference_[k], shapes_[k]);
}

void EfgBoundary::deformed_positions(const Eigen::VectorXd& parameters,
                                     std::vector<Vec2>& out) const {
    out.resize(reference_.size());
    for (std::size_t k = 0; k < reference_.size(); ++k)
        out[k] = reference_[k] + efg::displacement(shapes_[k], parameters);
}

void EfgBoundary::point_velocities(const Eigen::VectorXd& parameter_velocities,
                                   std::vector<Vec2>& out) const {
    out.resize(reference_.size());
    for (std::size_t k = 0; k < reference_.size(); ++k)
        out[k] = efg::displacement(shapes_[k], parameter_velocities);
}

Vec2 EfgBoundary::material_point(int segment, double fraction) const {
    const auto k = std::size_t(segment);
    return reference_[k] + fraction * (reference_[k + 1] - reference_[k]);
}

Vec2 EfgBoundary::contact_velocity(ContactVelocityRule rule, int segment, double fraction,
                                   const Eigen::VectorXd& parameter_velocities) const {
    const auto k = std::size_t(segment);
    if (rule == ContactVelocityRule::thesis_linear) {
        if (nodes_.empty())
            throw std::logic_error("EFG boundary: the thesis_linear contact velocity needs "
                                   "boundary points at nodes");
        const Vec2 vi = parameter_velocities.segment<2>(2 * nodes_[k]);
        const Vec2 vj = parameter_velocities.segment<2>(2 * nodes_[k + 1]);
        if (fraction <= 0.0) return vi; // eq. 6.41 at a vertex
        if (fraction >= 1.0) return vj;
        return vi + fraction * (vj - vi); // eq. 6.40
    }
    const Vec2 vi = efg::displacement(shapes_[k], parameter_velocities);
    if (fraction <= 0.0) return vi;
    const Vec2 vj = efg::displacement(shapes_[k + 1], parameter_velocities);
    if (fraction >= 1.0) return vj;
    if (rule == ContactVelocityRule::polyline) return vi + fraction * (vj - vi);
    approximation_->evaluate(material_point(segment, fraction), scratch_);
    return efg::displacement(scratch_, parameter_velocities);
}

} // namespace demefg::coupling
