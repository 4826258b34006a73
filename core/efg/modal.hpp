// Modal analysis: the generalized symmetric eigenproblem (K + K^alpha) phi = omega^2 M phi.
// Two solvers:
//   dense   Eigen's GeneralizedSelfAdjointEigenSolver on the full matrices (all modes, O(n^3)
//           time and O(n^2) memory: a few thousand degrees of freedom at most);
//   sparse  shift-invert Lanczos about sigma = 0 (Spectra's SymGEigsShiftSolver): the
//           lowest modes are the largest eigenvalues of K^-1 M, each Lanczos step one
//           back-substitution with the sparse Cholesky factor of K, computed once. Needs K
//           positive definite (the body constrained).
// `automatic` takes the dense solver up to dense_modal_limit dofs and the sparse one above.
#pragma once

#include "efg/sparsity.hpp"

#include <Eigen/Dense>

namespace demefg::efg {

struct ModalResult {
    Eigen::VectorXd angular_frequencies; ///< omega_i [rad/s], ascending
    Eigen::MatrixXd mode_shapes;         ///< columns: nodal parameters, M-orthonormal
};

enum class ModalSolver { automatic, dense, sparse };
constexpr Eigen::Index dense_modal_limit = 300; ///< dofs up to which `automatic` is dense

/// The `count` lowest modes. Throws std::invalid_argument for count outside [1, dofs]
/// (sparse: [1, dofs - 1]) or mismatched sizes, std::runtime_error if the solver fails,
/// M is not positive definite, or (sparse) K is not positive definite or Lanczos does not
/// converge.
ModalResult modal_analysis(const SparseMatrix& stiffness, const SparseMatrix& mass, int count,
                           ModalSolver solver = ModalSolver::automatic);

} // namespace demefg::efg
