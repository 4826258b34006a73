#include "efg/mls_shape.hpp"

#include "efg/mls_formulations.hpp"

#include "efg/weight.hpp"

#include <Eigen/Eigenvalues>

#include <sstream>
#include <stdexcept>

namespace demefg::efg {

namespace {

// The basis p(z) = [1, (z_x - c_x)/s_x, (z_y - c_y)/s_y] with centre c and scales s fixed
// for one evaluation; raw coordinates are c = 0, s = 1.
struct Basis {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    Eigen::Vector2d scale = Eigen::Vector2d::Ones();
    Eigen::Vector3d at(const Eigen::Vector2d& z) const {
        return {1.0, (z.x() - centre.x()) / scale.x(), (z.y() - centre.y()) / scale.y()};
    }
    Eigen::Vector3d d_dx() const { return {0.0, 1.0 / scale.x(), 0.0}; }
    Eigen::Vector3d d_dy() const { return {0.0, 0.0, 1.0 / scale.y()}; }
};

[[noreturn]] void reject_point(const NodeSet& nodes, const Eigen::Vector2d& x,
                               const std::vector<int>& seen, double rcond) {
    std::ostringstream s;
    s.precision(10);
    s << "efg shape functions: the moment matrix at x = (" << x.x() << ", " << x.y()
      << ") m cannot be inverted (reciprocal condition " << rcond
      << "; needs 3 non-collinear nodes): the point sees " << seen.size() << " node(s)";
    for (std::size_t k = 0; k < seen.size(); ++k) {
        const Eigen::Vector2d& p = nodes.position(seen[k]);
        s << (k == 0 ? ": " : ", ") << seen[k] << " (" << p.x() << ", " << p.y() << ")";
    }
    s << "; enlarge d_max or add nodes";
    throw std::invalid_argument(s.str());
}

double spd_condition(const Eigen::Matrix3d& a) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(a, Eigen::EigenvaluesOnly);
    return eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
}

double spectral_norm(const Eigen::Matrix3d& a) {
    return Eigen::JacobiSVD<Eigen::Matrix3d>(a).singularValues()(0);
}

} // namespace

MlsApproximation::MlsApproximation(const NodeSet& nodes, MlsOptions options)
    : nodes_(&nodes), options_(options) {}

ShapeValues MlsApproximation::evaluate(const Eigen::Vector2d& x) const {
    ShapeValues out;
    evaluate(x, out);
    return out;
}

void MlsApproximation::evaluate(const Eigen::Vector2d& x, ShapeValues& out) const {
    const NodeSet& nodes = *nodes_;
    nodes.nodes_covering(x, out.nodes);
    const std::size_t n = out.nodes.size();
    out.weight.resize(n);
    out.dweight_dx.resize(n);
    out.dweight_dy.resize(n);
    out.basis.resize(n);
    out.phi.resize(n);
    out.dphi_dx.resize(n);
    out.dphi_dy.resize(n);

    // Weights (eq. 6.5-6.8) and the support scales of the covering nodes.
    Basis scaled;
    scaled.centre = x;
    scaled.scale.setZero();
    for (std::size_t k = 0; k < n; ++k) {
        const int I = out.nodes[k];
        const NodeWeight w =
            rectangular_weight(x, nodes.position(I), nodes.support_x(I), nodes.support_y(I));
        out.weight[k] = w.w;
        out.dweight_dx[k] = w.dw_dx;
        out.dweight_dy[k] = w.dw_dy;
        scaled.scale += Eigen::Vector2d(nodes.support_x(I), nodes.support_y(I));
    }
    if (n < 3) reject_point(nodes, x, out.nodes, 0.0);
    scaled.scale /= double(n);

    // Solvability is judged in shifted-scaled coordinates whatever the representation, so
    // the verdict depends on the node layout only.
    Eigen::Matrix3d a_scaled = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector3d p = scaled.at(nodes.position(out.nodes[k]));
        a_scaled.noalias() += out.weight[k] * p * p.transpose();
    }
    const double scaled_condition = spd_condition(a_scaled);
    if (!(scaled_condition > 0.0) || !(1.0 / scaled_condition >= options_.singularity_tolerance))
        reject_point(nodes, x, out.nodes, scaled_condition > 0.0 ? 1.0 / scaled_condition : 0.0);

    const Basis basis = options_.coordinates == BasisCoordinates::raw ? Basis{} : scaled;
    for (std::size_t k = 0; k < n; ++k)
        out.basis[k] = basis.at(nodes.position(out.nodes[k]));
    const Eigen::Vector3d p = basis.at(x), dp_dx = basis.d_dx(), dp_dy = basis.d_dy();

    if (options_.formulation == MlsFormulation::moment_matrix) {
        detail::moment_matrix_shape_functions(p, dp_dx, dp_dy, out);
        if (options_.coordinates == BasisCoordinates::raw) {
            // Raw A = M A_s M^T with p = M p_scaled; cond = ||A|| ||A^-1|| from the factors,
            // each well defined, so the figure is the exact one, not round-off.
            Eigen::Matrix3d m, m_inv;
            m << 1.0, 0.0, 0.0, x.x(), scaled.scale.x(), 0.0, x.y(), 0.0, scaled.scale.y();
            m_inv << 1.0, 0.0, 0.0, -x.x() / scaled.scale.x(), 1.0 / scaled.scale.x(), 0.0,
                -x.y() / scaled.scale.y(), 0.0, 1.0 / scaled.scale.y();
            out.condition_number = spectral_norm(m * a_scaled * m.transpose()) *
                                   spectral_norm(m_inv.transpose() * a_scaled.inverse() * m_inv);
        } else {
            out.condition_number = scaled_condition;
        }
        return;
    }

    out.condition_number = detail::orthogonal_basis_shape_functions(p, dp_dx, dp_dy, out);
}

} // namespace demefg::efg
