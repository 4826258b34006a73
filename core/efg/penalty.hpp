// Essential boundary conditions u = ubar on Gamma_u by the penalty method (thesis eq. 6.21,
// 6.22, 6.28): the weak form gains int_Gu du^T alpha (u - ubar) dGamma, so
//   K^alpha_IJ = alpha int_Gu Phi_I^T S Phi_J t dGamma,  F^alpha_I = alpha int_Gu Phi_I^T S ubar t
//   dGamma,
// with S = diag(s_x, s_y) selecting the constrained directions. The thesis prints
// K^alpha as a DOMAIN integral of B^T alpha B (eq. 6.26); that is a misprint: the penalty
// term of eq. 6.21 lives on Gamma_u and involves Phi, not B.
//
// Units: alpha [Pa/m] so that K^alpha is a stiffness [N/m]; the thesis's alpha = 1e5 E reads
// as 1e5 E per metre of length, penalty = penalty_factor * E / (1 m).
#pragma once

#include "efg/assembly.hpp"

namespace demefg::efg {

/// Which displacement components the penalty constrains (S = diag(x, y)).
struct ConstrainedDirections {
    bool x = true;
    bool y = true;
};

/// S = diag(s_x, s_y) with s = 1 for a constrained direction, 0 otherwise.
inline Eigen::Matrix2d selection_matrix(ConstrainedDirections d) {
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    S(0, 0) = d.x ? 1.0 : 0.0;
    S(1, 1) = d.y ? 1.0 : 0.0;
    return S;
}

/// K^alpha [N/m] on the boundary points, penalty alpha [Pa/m] > 0, thickness t [m] > 0.
SparseMatrix penalty_matrix(const MlsApproximation& approximation, const BlockPattern& pattern,
                            const std::vector<BoundaryPoint>& points, double penalty,
                            ConstrainedDirections directions, double thickness);

/// F^alpha [N] for the prescribed displacement ubar(x) [m] on the boundary points.
Eigen::VectorXd penalty_force_vector(const MlsApproximation& approximation,
                                     const std::vector<BoundaryPoint>& points, double penalty,
                                     ConstrainedDirections directions,
                                     const VectorField& prescribed_displacement, double thickness);

} // namespace demefg::efg
