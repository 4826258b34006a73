// The weighted orthogonal-basis form of the MLS shape functions (thesis §6.2.1, eq. 6.1-6.16;
// Lu, Belytschko & Gu 1994):
//   orthogonalise the basis p = [1, x, y] against the weights by Gram-Schmidt,
//   q_j(z) = p_j(z) - sum_{l<j} alpha_jl q_l(z), alpha_jl = N_jl / gamma_l,
//   N_jl = sum_I w_I p_j(x_I) q_l(x_I), gamma_l = sum_I w_I q_l(x_I)^2,
//   so the moment matrix in the basis q is diagonal, diag(gamma_j), nothing is inverted, and
//   phi_I(x) = w_I(x) sum_j q_j(x) q_j(x_I) / gamma_j (eq. 6.13).
// Derivatives: alpha_jl and gamma_j depend on x through the weights, so their derivatives
// follow by the quotient rule; q_j(x_I) carries only that dependence, q_j(x) also its own
// p_j,k. (Eq. 6.14-6.16 as printed garble the quotient rule; derived anew here.)
// The same shape functions as the moment-matrix form (efg/mls_moment_matrix.cpp) to
// round-off: a unit test compares the two.
#include "efg/mls_formulations.hpp"

namespace demefg::efg::detail {

double orthogonal_basis_shape_functions(const Eigen::Vector3d& p, const Eigen::Vector3d& dp_dx,
                                        const Eigen::Vector3d& dp_dy, ShapeValues& out) {
    const std::size_t n = out.nodes.size();
    // Gram-Schmidt (eq. 6.3-6.4), with the derivatives carried along.
    out.q.resize(n);
    out.dq_dx.resize(n);
    out.dq_dy.resize(n);
    Eigen::Vector3d gamma, dgamma_dx, dgamma_dy; // sum_I w_I q_j(x_I)^2 and derivatives
    Eigen::Vector3d qx, dqx_dx, dqx_dy;          // q_j at the evaluation point, total d/dx_k
    for (int j = 0; j < 3; ++j) {
        for (std::size_t k = 0; k < n; ++k) {
            out.q[k](j) = out.basis[k](j);
            out.dq_dx[k](j) = 0.0;
            out.dq_dy[k](j) = 0.0;
        }
        qx(j) = p(j);
        dqx_dx(j) = dp_dx(j);
        dqx_dy(j) = dp_dy(j);
        for (int l = 0; l < j; ++l) {
            double nj = 0.0, dnj_dx = 0.0, dnj_dy = 0.0;
            for (std::size_t k = 0; k < n; ++k) {
                const double pq = out.basis[k](j) * out.q[k](l);
                nj += out.weight[k] * pq;
                dnj_dx +=
                    out.dweight_dx[k] * pq + out.weight[k] * out.basis[k](j) * out.dq_dx[k](l);
                dnj_dy +=
                    out.dweight_dy[k] * pq + out.weight[k] * out.basis[k](j) * out.dq_dy[k](l);
            }
            const double alpha = nj / gamma(l);
            const double dalpha_dx = (dnj_dx - alpha * dgamma_dx(l)) / gamma(l);
            const double dalpha_dy = (dnj_dy - alpha * dgamma_dy(l)) / gamma(l);
            for (std::size_t k = 0; k < n; ++k) {
                out.q[k](j) -= alpha * out.q[k](l);
                out.dq_dx[k](j) -= dalpha_dx * out.q[k](l) + alpha * out.dq_dx[k](l);
                out.dq_dy[k](j) -= dalpha_dy * out.q[k](l) + alpha * out.dq_dy[k](l);
            }
            dqx_dx(j) -= dalpha_dx * qx(l) + alpha * dqx_dx(l);
            dqx_dy(j) -= dalpha_dy * qx(l) + alpha * dqx_dy(l);
            qx(j) -= alpha * qx(l);
        }
        gamma(j) = dgamma_dx(j) = dgamma_dy(j) = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            const double q = out.q[k](j);
            gamma(j) += out.weight[k] * q * q;
            dgamma_dx(j) += out.dweight_dx[k] * q * q + 2.0 * out.weight[k] * q * out.dq_dx[k](j);
            dgamma_dy(j) += out.dweight_dy[k] * q * q + 2.0 * out.weight[k] * q * out.dq_dy[k](j);
        }
    }
    // phi_I = w_I sum_j c_j q_j(x_I), c_j = q_j(x)/gamma_j (eq. 6.13); its derivative by the
    // product and quotient rules (eq. 6.14-6.16 as printed garble the quotient rule, see
    // the study notes): c_j,k = (q_j(x),k gamma_j - q_j(x) gamma_j,k) / gamma_j^2.
    const Eigen::Vector3d c = qx.cwiseQuotient(gamma);
    const Eigen::Vector3d dc_dx =
        (dqx_dx.cwiseProduct(gamma) - qx.cwiseProduct(dgamma_dx)).cwiseQuotient(gamma.cwiseAbs2());
    const Eigen::Vector3d dc_dy =
        (dqx_dy.cwiseProduct(gamma) - qx.cwiseProduct(dgamma_dy)).cwiseQuotient(gamma.cwiseAbs2());
    for (std::size_t k = 0; k < n; ++k) {
        const double cq = c.dot(out.q[k]);
        out.phi[k] = out.weight[k] * cq;
        out.dphi_dx[k] =
            out.dweight_dx[k] * cq + out.weight[k] * (dc_dx.dot(out.q[k]) + c.dot(out.dq_dx[k]));
        out.dphi_dy[k] =
            out.dweight_dy[k] * cq + out.weight[k] * (dc_dy.dot(out.q[k]) + c.dot(out.dq_dy[k]));
    }
    return gamma.maxCoeff() / gamma.minCoeff();
}

} // namespace demefg::efg::detail
