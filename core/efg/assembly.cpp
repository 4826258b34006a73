#include "efg/assembly.hpp"

#include "efg/argument_checks.hpp"

#include <stdexcept>
#include <string>

namespace demefg::efg {

namespace {

constexpr const char* routine = "efg assembly";
using detail::require_positive;

// int s Phi_I^T Phi_J t dOmega with a scalar density s: the block is s phi_I phi_J 1.
SparseMatrix scalar_mass(const MlsApproximation& approximation, const BlockPattern& pattern,
                         const std::vector<QuadraturePoint>& points, double density,
                         double thickness) {
    return assemble_in_chunks(
        pattern, points.size(), [&](std::size_t first, std::size_t last, BlockAssembler& chunk) {
            ShapeValues s;
            for (std::size_t i = first; i < last; ++i) {
                const QuadraturePoint& g = points[i];
                approximation.evaluate(g.x, s);
                const double c = density * thickness * g.weight;
                chunk.add_point(s, [&](int a, int b) {
                    return Eigen::Matrix2d((c * s.phi[a] * s.phi[b]) * Eigen::Matrix2d::Identity());
                });
            }
        });
}
} // namespace

SparseMatrix stiffness_matrix(const MlsApproximation& approximation, const BlockPattern& pattern,
                              const std::vector<QuadraturePoint>& points,
                              const Eigen::Matrix3d& elasticity, double thickness) {
    require_positive(routine, "thickness", thickness, "m");
    // The points are in cell order, so a chunk is a band of cells and its accumulator holds
    // the pattern rows of the nodes in that band only (sparsity.hpp).
    return assemble_in_chunks(
        pattern, points.size(), [&](std::size_t first, std::size_t last, BlockAssembler& chunk) {
            ShapeValues s;
            std::vector<Eigen::Matrix<double, 3, 2>> db; // D B_J t w for the point's nodes
            for (std::size_t i = first; i < last; ++i) {
                const QuadraturePoint& g = points[i];
                approximation.evaluate(g.x, s);
                const int n = s.size();
                db.resize(n);
                for (int b = 0; b < n; ++b) {
                    Eigen::Matrix<double, 3, 2> B;
                    B << s.dphi_dx[b], 0.0, 0.0, s.dphi_dy[b], s.dphi_dy[b], s.dphi_dx[b];
                    db[b].noalias() = (thickness * g.weight) * elasticity * B;
                }
                chunk.add_point(s, [&](int a, int b) {
                    // B_a^T (D B_b t w), written out: B_a^T has rows [phi,x 0 phi,y],
                    // [0 phi,y phi,x].
                    const double ax = s.dphi_dx[a], ay = s.dphi_dy[a];
                    Eigen::Matrix2d k;
                    k.row(0) = ax * db[b].row(0) + ay * db[b].row(2);
                    k.row(1) = ay * db[b].row(1) + ax * db[b].row(2);
                    return k;
                });
            }
        });
}

SparseMatrix mass_matrix(const MlsApproximation& approximation, const BlockPattern& pattern,
                         const std::vector<QuadraturePoint>& points, double density,
                         double thickness) {
    require_positive(routine, "density", density, "kg/m^3");
    require_positive(routine, "thickness", thickness, "m");
    return scalar_mass(approximation, pattern, points, density, thickness);
}

SparseMatrix damping_matrix(const MlsApproximation& approximation, const BlockPattern& pattern,
                            const std::vector<QuadraturePoint>& points, double damping_coefficient,
                            double thickness) {
    if (!(damping_coefficient >= 0.0))
        throw std::invalid_argument(
            "efg assembly: damping_coefficient = " + std::to_string(damping_coefficient) +
            " is outside the allowed range [0, inf) N s/m^4");
    require_positive(routine, "thickness", thickness, "m");
    return scalar_mass(approximation, pattern, points, damping_coefficient, thickness);
}

Eigen::VectorXd body_force_vector(const MlsApproximation& approximation,
                                  const std::vector<QuadraturePoint>& points,
                                  const VectorField& body_force, double thickness) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * approximation.nodes().size());
    ShapeValues s;
    for (const QuadraturePoint& g : points) {
        approximation.evaluate(g.x, s);
        const Eigen::Vector2d b = body_force(g.x) * (thickness * g.weight);
        for (int a = 0; a < s.size(); ++a)
            f.segment<2>(2 * s.nodes[a]) += s.phi[a] * b;
    }
    return f;
}

Eigen::VectorXd traction_force_vector(const MlsApproximation& approximation,
                                      const std::vector<BoundaryPoint>& points,
                                      const TractionField& traction, double thickness) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * approximation.nodes().size());
    ShapeValues s;
    for (const BoundaryPoint& g : points) {
        approximation.evaluate(g.x, s);
        const Eigen::Vector2d t = traction(g.x, g.normal) * (thickness * g.weight);
        for (int a = 0; a < s.size(); ++a)
            f.segment<2>(2 * s.nodes[a]) += s.phi[a] * t;
    }
    return f;
}

} // namespace demefg::efg
