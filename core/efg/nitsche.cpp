#include "efg/nitsche.hpp"

#include "efg/argument_checks.hpp"

#include <stdexcept>
#include <string>

namespace demefg::efg {

namespace {

constexpr const char* routine = "efg nitsche";
using detail::require_positive;

// The traction operators T_J = N D B_J [Pa m] of the point's nodes (t(u) = sum_J T_J u_J).
void traction_operators(const ShapeValues& s, const Eigen::Matrix3d& D, const Eigen::Vector2d& n,
                        std::vector<Eigen::Matrix2d>& T) {
    Eigen::Matrix<double, 2, 3> N;
    N << n.x(), 0.0, n.y(), 0.0, n.y(), n.x();
    const Eigen::Matrix<double, 2, 3> ND = N * D;
    T.resize(s.size());
    for (int b = 0; b < s.size(); ++b) {
        Eigen::Matrix<double, 3, 2> B;
        B << s.dphi_dx[b], 0.0, 0.0, s.dphi_dy[b], s.dphi_dy[b], s.dphi_dx[b];
        T[b].noalias() = ND * B;
    }
}
} // namespace

SparseMatrix nitsche_matrix(const MlsApproximation& approximation, const BlockPattern& pattern,
                            const std::vector<BoundaryPoint>& points,
                            const Eigen::Matrix3d& elasticity, double stabilisation,
                            ConstrainedDirections directions, double thickness) {
    require_positive(routine, "stabilisation", stabilisation, "Pa/m");
    require_positive(routine, "thickness", thickness, "m");
    const Eigen::Matrix2d S = selection_matrix(directions);
    BlockAssembler assembler(pattern);
    ShapeValues s;
    std::vector<Eigen::Matrix2d> T, ST; // T_J and S T_J
    for (const BoundaryPoint& g : points) {
        approximation.evaluate(g.x, s);
        traction_operators(s, elasticity, g.normal, T);
        ST.resize(T.size());
        for (std::size_t b = 0; b < T.size(); ++b)
            ST[b].noalias() = S * T[b];
        const double c = thickness * g.weight;
        assembler.add_point(s, [&](int a, int b) {
            return Eigen::Matrix2d(c * (stabilisation * s.phi[a] * s.phi[b] * S - s.phi[a] * ST[b] -
                                        s.phi[b] * ST[a].transpose()));
        });
    }
    return assembler.matrix();
}

Eigen::VectorXd nitsche_force_vector(const MlsApproximation& approximation,
                                     const std::vector<BoundaryPoint>& points,
                                     const Eigen::Matrix3d& elasticity, double stabilisation,
                                     ConstrainedDirections directions,
                                     const VectorField& prescribed_displacement, double thickness) {
    require_positive(routine, "stabilisation", stabilisation, "Pa/m");
    require_positive(routine, "thickness", thickness, "m");
    const Eigen::Matrix2d S = selection_matrix(directions);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * approximation.nodes().size());
    ShapeValues s;
    std::vector<Eigen::Matrix2d> T;
    for (const BoundaryPoint& g : points) {
        approximation.evaluate(g.x, s);
        traction_operators(s, elasticity, g.normal, T);
        const Eigen::Vector2d su = S * prescribed_displacement(g.x) * (thickness * g.weight);
        for (int a = 0; a < s.size(); ++a)
            f.segment<2>(2 * s.nodes[a]) += stabilisation * s.phi[a] * su - T[a].transpose() * su;
    }
    return f;
}

} // namespace demefg::efg
