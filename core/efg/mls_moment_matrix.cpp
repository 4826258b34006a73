// The moment-matrix form of the MLS shape functions (Belytschko, Lu & Gu 1994; Dolbow &
// Belytschko 1998), for a linear basis p = [1, x, y]:
//   the weighted least-squares fit u^h(x) = p^T(x) a(x) minimises sum_I w_I(x) (p_I^T a - u_I)^2,
//   so A(x) a(x) = B(x) u with the moment matrix A = sum_I w_I p_I p_I^T and B = [w_I p_I],
//   and phi_I(x) = p^T(x) A^-1(x) p_I w_I(x).
// Derivatives by the product rule, with the derivative of the inverse from A A^-1 = I:
//   (A^-1),k = -A^-1 A,k A^-1,  A,k = sum_I w_I,k p_I p_I^T,
//   phi_I,k = (p,k^T A^-1 + p^T (A^-1),k) p_I w_I + p^T A^-1 p_I w_I,k.
// The same shape functions as the orthogonal-basis form (efg/mls_orthogonal_basis.cpp) to
// round-off: a unit test compares the two.
#include "efg/mls_formulations.hpp"

namespace demefg::efg::detail {

void moment_matrix_shape_functions(const Eigen::Vector3d& p, const Eigen::Vector3d& dp_dx,
                                   const Eigen::Vector3d& dp_dy, ShapeValues& out) {
    const std::size_t n = out.nodes.size();
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero(), da_dx = a, da_dy = a;
    for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Matrix3d ppt = out.basis[k] * out.basis[k].transpose();
        a.noalias() += out.weight[k] * ppt;
        da_dx.noalias() += out.dweight_dx[k] * ppt;
        da_dy.noalias() += out.dweight_dy[k] * ppt;
    }
    const Eigen::Matrix3d a_inv = a.inverse();
    const Eigen::Matrix3d da_inv_dx = -a_inv * da_dx * a_inv;
    const Eigen::Matrix3d da_inv_dy = -a_inv * da_dy * a_inv;
    const Eigen::RowVector3d c = p.transpose() * a_inv;
    const Eigen::RowVector3d dc_dx = dp_dx.transpose() * a_inv + p.transpose() * da_inv_dx;
    const Eigen::RowVector3d dc_dy = dp_dy.transpose() * a_inv + p.transpose() * da_inv_dy;
    for (std::size_t k = 0; k < n; ++k) {
        const double cp = c.dot(out.basis[k]);
        out.phi[k] = cp * out.weight[k];
        out.dphi_dx[k] = dc_dx.dot(out.basis[k]) * out.weight[k] + cp * out.dweight_dx[k];
        out.dphi_dy[k] = dc_dy.dot(out.basis[k]) * out.weight[k] + cp * out.dweight_dy[k];
    }
}

} // namespace demefg::efg::detail
