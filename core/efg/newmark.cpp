#include "efg/newmark.hpp"

#include <stdexcept>
#include <string>

namespace demefg::efg {

namespace {
[[noreturn]] void reject(const char* name, double value, const char* range) {
    throw std::invalid_argument(std::string("efg newmark: ") + name + " = " +
                                std::to_string(value) + " is outside the allowed range " + range);
}
} // namespace

NewmarkIntegrator::NewmarkIntegrator(const SparseMatrix& m, const SparseMatrix& c,
                                     const SparseMatrix& k, NewmarkParameters p)
    : mass_(&m), damping_(&c), stiffness_(&k), p_(p) {
    if (!(p.gamma >= 0.0)) reject("newmark_gamma", p.gamma, "[0, inf)");
    if (!(p.beta >= 0.0)) reject("newmark_beta", p.beta, "[0, inf)");
    if (!(p.time_step > 0.0)) reject("dt", p.time_step, "(0, inf) s");
    const Eigen::Index n = m.rows();
    if (m.cols() != n || k.rows() != n || k.cols() != n ||
        !(c.size() == 0 || (c.rows() == n && c.cols() == n)))
        throw std::invalid_argument("efg newmark: M, C and K must be square and of equal size");
    const double dt = p.time_step;
    SparseMatrix effective = m + (p.beta * dt * dt) * k;
    if (c.size() != 0) effective += (p.gamma * dt) * c;
    // The same sparse Cholesky as the static solve: M is SPD and K, C are SPD or PSD, so the
    // effective matrix is SPD for beta, gamma >= 0; a failure means bad M, C or K.
    effective_ = std::make_unique<StaticSolver>(
        effective, "efg newmark: the effective matrix M + gamma dt C + beta dt^2 K",
        "are M, C and K symmetric positive (semi-)definite?");
    u_ = v_ = a_ = Eigen::VectorXd::Zero(n);
}

void NewmarkIntegrator::initialise(const Eigen::VectorXd& u0, const Eigen::VectorXd& v0,
                                   const Eigen::VectorXd& f0) {
    const Eigen::Index n = mass_->rows();
    if (u0.size() != n || v0.size() != n || f0.size() != n)
        throw std::invalid_argument("efg newmark: initial vectors must have size " +
                                    std::to_string(n));
    u_ = u0;
    v_ = v0;
    rhs_ = f0 - (*stiffness_) * u0;
    if (damping_->size() != 0) rhs_ -= (*damping_) * v0;
    a_ = StaticSolver(*mass_, "efg newmark: the mass matrix M", "is the density positive?")
             .solve(rhs_);
    time_ = 0.0;
}

void NewmarkIntegrator::step(const Eigen::VectorXd& f) {
    if (f.size() != u_.size())
        throw std::invalid_argument("efg newmark: force vector size " + std::to_string(f.size()) +
                                    " differs from " + std::to_string(u_.size()));
    const double dt = p_.time_step;
    u_pred_ = u_ + dt * v_ + (dt * dt * (0.5 - p_.beta)) * a_;
    v_pred_ = v_ + (dt * (1.0 - p_.gamma)) * a_;
    rhs_ = f - (*stiffness_) * u_pred_;
    if (damping_->size() != 0) rhs_ -= (*damping_) * v_pred_;
    a_ = effective_->solve(rhs_);
    u_ = u_pred_ + (p_.beta * dt * dt) * a_;
    v_ = v_pred_ + (p_.gamma * dt) * a_;
    time_ += dt;
}

double NewmarkIntegrator::kinetic_energy() const {
    return 0.5 * v_.dot((*mass_) * v_);
}
double NewmarkIntegrator::strain_energy() const {
    return 0.5 * u_.dot((*stiffness_) * u_);
}

Eigen::VectorXd NewmarkIntegrator::displacement_response(const Eigen::VectorXd& force) const {
    return p_.beta * p_.time_step * p_.time_step * effective_->solve(force);
}

} // namespace demefg::efg
