#include "efg/modal.hpp"

#include "efg/static_solver.hpp"

#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace demefg::efg {

namespace {

ModalResult dense_modes(const SparseMatrix& k, const SparseMatrix& m, int count) {
    const Eigen::MatrixXd kd(k), md(m);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
        kd, md, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
    if (solver.info() != Eigen::Success)
        throw std::runtime_error("efg modal analysis: the eigen solver failed (is M positive "
                                 "definite?)");
    ModalResult r;
    r.angular_frequencies.resize(count);
    for (int i = 0; i < count; ++i)
        r.angular_frequencies(i) = std::sqrt(std::max(0.0, solver.eigenvalues()(i)));
    r.mode_shapes = solver.eigenvectors().leftCols(count);
    return r;
}

// y = (K - sigma M)^-1 x, the operation Spectra's shift-invert mode asks for, with one
// factorisation per shift (one shift per analysis).
class ShiftInvert {
  public:
    using Scalar = double;
    ShiftInvert(const SparseMatrix& k, const SparseMatrix& m) : k_(&k), m_(&m) {}
    Eigen::Index rows() const { return k_->rows(); }
    Eigen::Index cols() const { return k_->cols(); }
    void set_shift(double sigma) {
        factor_.emplace(sigma == 0.0 ? *k_ : SparseMatrix(*k_ - sigma * *m_));
    }
    void perform_op(const double* x_in, double* y_out) const {
        Eigen::Map<Eigen::VectorXd>(y_out, rows()) =
            factor_->solve(Eigen::Map<const Eigen::VectorXd>(x_in, rows()));
    }

  private:
    const SparseMatrix* k_;
    const SparseMatrix* m_;
    std::optional<StaticSolver> factor_;
};

ModalResult sparse_modes(const SparseMatrix& k, const SparseMatrix& m, int count) {
    const Eigen::Index n = k.rows();
    if (count >= n)
        throw std::invalid_argument("efg modal analysis: count = " + std::to_string(count) +
                                    " is outside the allowed range [1, " + std::to_string(n - 1) +
                                    "] of the sparse solver");
    ShiftInvert op(k, m);
    Spectra::SparseSymMatProd<double> mass_product(m);
    // Lanczos basis: twice the wanted modes plus a margin (the usual choice, ARPACK's too).
    const Eigen::Index basis = std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * count + 1, 20));
    Spectra::SymGEigsShiftSolver<ShiftInvert, Spectra::SparseSymMatProd<double>,
                                 Spectra::GEigsMode::ShiftInvert>
        solver(op, mass_product, count, basis, 0.0);
    solver.init(); // Spectra's fixed-seed start vector: the same run gives the same modes
    // tol 1e-12 relative on the Ritz values of K^-1 M: frequencies to ~1e-12.
    solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12, Spectra::SortRule::SmallestAlge);
    if (solver.info() != Spectra::CompInfo::Successful)
        throw std::runtime_error("efg modal analysis: the Lanczos iteration did not converge "
                                 "(1000 restarts)");
    ModalResult r;
    const Eigen::VectorXd lambda = solver.eigenvalues();
    r.angular_frequencies = lambda.cwiseMax(0.0).cwiseSqrt();
    r.mode_shapes = solver.eigenvectors();
    return r;
}

} // namespace

ModalResult modal_analysis(const SparseMatrix& k, const SparseMatrix& m, int count,
                           ModalSolver method) {
    const Eigen::Index n = k.rows();
    if (k.cols() != n || m.rows() != n || m.cols() != n)
        throw std::invalid_argument("efg modal analysis: K and M must be square and of equal size");
    if (count < 1 || count > n)
        throw std::invalid_argument("efg modal analysis: count = " + std::to_string(count) +
                                    " is outside the allowed range [1, " + std::to_string(n) + "]");
    const bool dense = method == ModalSolver::dense ||
                       (method == ModalSolver::automatic && (n <= dense_modal_limit || count >= n));
    return dense ? dense_modes(k, m, count) : sparse_modes(k, m, count);
}

} // namespace demefg::efg
