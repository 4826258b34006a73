#include "efg/penalty.hpp"

#include "efg/argument_checks.hpp"

#include <stdexcept>
#include <string>

namespace demefg::efg {

namespace {

constexpr const char* routine = "efg penalty";
using detail::require_positive;
} // namespace

SparseMatrix penalty_matrix(const MlsApproximation& approximation, const BlockPattern& pattern,
                            const std::vector<BoundaryPoint>& points, double penalty,
                            ConstrainedDirections directions, double thickness) {
    require_positive(routine, "penalty", penalty, "Pa/m");
    require_positive(routine, "thickness", thickness, "m");
    const Eigen::Matrix2d S = selection_matrix(directions);
    BlockAssembler assembler(pattern);
    ShapeValues s;
    for (const BoundaryPoint& g : points) {
        approximation.evaluate(g.x, s);
        const double c = penalty * thickness * g.weight;
        assembler.add_point(
            s, [&](int a, int b) { return Eigen::Matrix2d((c * s.phi[a] * s.phi[b]) * S); });
    }
    return assembler.matrix();
}

Eigen::VectorXd penalty_force_vector(const MlsApproximation& approximation,
                                     const std::vector<BoundaryPoint>& points, double penalty,
                                     ConstrainedDirections directions,
                                     const VectorField& prescribed_displacement, double thickness) {
    require_positive(routine, "penalty", penalty, "Pa/m");
    require_positive(routine, "thickness", thickness, "m");
    const Eigen::Matrix2d S = selection_matrix(directions);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * approximation.nodes().size());
    ShapeValues s;
    for (const BoundaryPoint& g : points) {
        approximation.evaluate(g.x, s);
        const Eigen::Vector2d su =
            S * prescribed_displacement(g.x) * (penalty * thickness * g.weight);
        for (int a = 0; a < s.size(); ++a)
            f.segment<2>(2 * s.nodes[a]) += s.phi[a] * su;
    }
    return f;
}

} // namespace demefg::efg
