// The two formulations of the MLS shape functions behind MlsApproximation::evaluate
// (efg/mls_shape.hpp), one textbook derivation each, on the same inputs: the weights w_I and
// their derivatives, the basis at the nodes p_I = p(x_I) and at the evaluation point p(x),
// dp/dx, dp/dy (all in ShapeValues' work arrays). Each writes phi_I, dphi_I/dx, dphi_I/dy.
// Internal to core/efg: included by the three mls_*.cpp files only.
#pragma once

#include "efg/mls_shape.hpp"

#include <Eigen/Dense>

namespace demefg::efg::detail {

/// Classical moment-matrix form (Belytschko, Lu & Gu 1994): phi = p^T(x) A^-1(x) B(x).
void moment_matrix_shape_functions(const Eigen::Vector3d& p, const Eigen::Vector3d& dp_dx,
                                   const Eigen::Vector3d& dp_dy, ShapeValues& out);

/// Weighted orthogonal (Gram-Schmidt) basis, thesis eq. 6.1-6.16. Returns the condition
/// number of the (diagonal) moment matrix in that basis, max gamma_j / min gamma_j.
double orthogonal_basis_shape_functions(const Eigen::Vector3d& p, const Eigen::Vector3d& dp_dx,
                                        const Eigen::Vector3d& dp_dy, ShapeValues& out);

} // namespace demefg::efg::detail
