// Newmark time integration of M U'' + C U' + K U = F(t) (thesis eq. 6.22, Table 6-1) for
// any (gamma, beta). Thesis Table 6-1 writes it with beta1 = 1.5, beta2 = 1.6, i.e.
// gamma = beta1 = 1.5, beta = beta2 / 2 = 0.8 in the standard notation (alpha1 = 1/(beta dt^2)).
//
// Acceleration form (equivalent to eq. 6.48-6.54 for beta > 0, and valid for beta = 0):
//   predictors  U~ = U_n + dt V_n + dt^2 (1/2 - beta) A_n,  V~ = V_n + dt (1 - gamma) A_n,
//   solve       (M + gamma dt C + beta dt^2 K) A_{n+1} = F_{n+1} - C V~ - K U~,
//   correctors  U_{n+1} = U~ + beta dt^2 A_{n+1},  V_{n+1} = V~ + gamma dt A_{n+1}.
// The effective matrix is constant for a linear problem with fixed dt: it is factored once
// in the constructor and every step costs one back-substitution.
#pragma once

#include "efg/sparsity.hpp"
#include "efg/static_solver.hpp"

#include <memory>

namespace demefg::efg {

struct NewmarkParameters {
    double gamma = 0.5;     ///< [-] >= 0 (unconditionally stable iff 2 beta >= gamma >= 1/2)
    double beta = 0.25;     ///< [-] >= 0
    double time_step = 0.0; ///< dt [s] > 0
};

class NewmarkIntegrator {
  public:
    /// M [kg], C [N s/m] (an empty 0x0 matrix means no damping), K [N/m] (K + K^alpha).
    /// Throws std::invalid_argument for gamma < 0, beta < 0, dt <= 0 or mismatched sizes,
    /// std::runtime_error if M or the effective matrix cannot be factored.
    NewmarkIntegrator(const SparseMatrix& mass, const SparseMatrix& damping,
                      const SparseMatrix& stiffness, NewmarkParameters parameters);
    /// The integrator keeps pointers to M, C and K: a temporary would dangle.
    NewmarkIntegrator(SparseMatrix&&, const SparseMatrix&, const SparseMatrix&,
                      NewmarkParameters) = delete;
    NewmarkIntegrator(const SparseMatrix&, SparseMatrix&&, const SparseMatrix&,
                      NewmarkParameters) = delete;
    NewmarkIntegrator(const SparseMatrix&, const SparseMatrix&, SparseMatrix&&,
                      NewmarkParameters) = delete;

    /// Sets U_0 [m], V_0 [m/s] and A_0 from M A_0 = F_0 - C V_0 - K U_0 (t = 0).
    void initialise(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                    const Eigen::VectorXd& force);

    /// Advances one step to t + dt with the force vector F_{n+1} [N].
    void step(const Eigen::VectorXd& force_next);

    /// dU_{n+1}/dF_{n+1} applied to f: beta dt^2 S^-1 f [m] (S the effective matrix), the
    /// step's compliance to a change of the force at its end (the coupling's stability gain).
    Eigen::VectorXd displacement_response(const Eigen::VectorXd& force) const;
    const NewmarkParameters& parameters() const { return p_; }

    const Eigen::VectorXd& displacement() const { return u_; }
    const Eigen::VectorXd& velocity() const { return v_; }
    const Eigen::VectorXd& acceleration() const { return a_; }
    double time() const { return time_; }
    /// (1/2) V^T M V [J] and (1/2) U^T K U [J].
    double kinetic_energy() const;
    double strain_energy() const;

  private:
    const SparseMatrix* mass_;
    const SparseMatrix* damping_;
    const SparseMatrix* stiffness_;
    NewmarkParameters p_;
    std::unique_ptr<StaticSolver> effective_; // CHOLMOD LL^T of M + gamma dt C + beta dt^2 K
    Eigen::VectorXd u_, v_, a_, u_pred_, v_pred_, rhs_;
    double time_ = 0.0;
};

} // namespace demefg::efg
