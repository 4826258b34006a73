// Essential boundary conditions u = ubar on Gamma_u by Nitsche's method (Nitsche 1971; for
// EFG: Fernandez-Mendez & Huerta, CMAME 193 (2004) 1257). The symmetric weak form adds to
// the Galerkin form a(u, v) the boundary terms
//   - int_Gu v . S t(u) dGamma - int_Gu t(v) . S (u - ubar) dGamma
//   + beta int_Gu v . S (u - ubar) dGamma,
// with t(u) = sigma(u) n the traction of the approximation, S = diag(s_x, s_y) the
// constrained directions and beta [Pa/m] a stabilisation. With T_J = N D B_J the traction
// operator of node J (N = [n_x 0 n_y; 0 n_y n_x]) the 2x2 blocks are
//   K^N_IJ = int_Gu ( -phi_I S T_J - T_I^T S phi_J + beta phi_I phi_J S ) t dGamma,
//   F^N_I  = int_Gu ( -T_I^T S ubar + beta phi_I S ubar ) t dGamma.
//
// Unlike the penalty method (penalty.hpp) the exact solution satisfies the discrete
// equations for any beta (consistency), so beta only has to make the form coercive:
// beta > C E / h with C depending on the shape functions and the quadrature; below that the
// matrix is indefinite (the static solver reports a non-positive pivot). The usual choice is
// beta = beta_factor E / h with beta_factor = O(10..100); the error does not depend on it
// above the threshold, until beta is so large that the penalty part dominates again.
#pragma once

#include "efg/assembly.hpp"
#include "efg/penalty.hpp"

namespace demefg::efg {

/// K^N [N/m] on the boundary points for the elasticity matrix D [Pa], stabilisation
/// beta [Pa/m] > 0 and thickness t [m] > 0. Symmetric; positive definite with K only when
/// beta is above the coercivity threshold.
SparseMatrix nitsche_matrix(const MlsApproximation& approximation, const BlockPattern& pattern,
                            const std::vector<BoundaryPoint>& points,
                            const Eigen::Matrix3d& elasticity, double stabilisation,
                            ConstrainedDirections directions, double thickness);

/// F^N [N] for the prescribed displacement ubar(x) [m] on the boundary points.
Eigen::VectorXd nitsche_force_vector(const MlsApproximation& approximation,
                                     const std::vector<BoundaryPoint>& points,
                                     const Eigen::Matrix3d& elasticity, double stabilisation,
                                     ConstrainedDirections directions,
                                     const VectorField& prescribed_displacement, double thickness);

} // namespace demefg::efg
