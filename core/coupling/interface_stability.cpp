#include "coupling/interface_stability.hpp"

#include "efg/point_load.hpp"
#include "efg/static_solver.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace demefg::coupling {

namespace {

/// lambda_max(Phi(X) A^-1 Phi(X)^T) at boundary point k, A factored in `inverse`.
double point_inverse_mass(const EfgBoundary& boundary, const efg::StaticSolver& inverse, int k) {
    const auto& mls = boundary.approximation();
    const Vec2& x = boundary.reference()[std::size_t(k)];
    Eigen::Matrix2d g;
    for (int d = 0; d < 2; ++d) {
        const Eigen::VectorXd response =
            inverse.solve(efg::point_load_vector(mls, x, Vec2::Unit(d)));
        for (int e = 0; e < 2; ++e) // u''^h(X) of the response, component e
            g(e, d) = efg::point_load_vector(mls, x, Vec2::Unit(e)).dot(response);
    }
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(0.5 * (g + g.transpose()))
        .eigenvalues()(1);
}

void check_contact(double newmark_gamma, double contact_stiffness, double disc_mass) {
    if (!(newmark_gamma >= 0.5) || !std::isfinite(newmark_gamma))
        throw std::invalid_argument("newmark gamma = " + std::to_string(newmark_gamma) +
                                    ": allowed [0.5, inf)");
    if (!(contact_stiffness > 0.0) || !std::isfinite(contact_stiffness))
        throw std::invalid_argument("contact stiffness = " + std::to_string(contact_stiffness) +
                                    " N/m: allowed (0, inf)");
    if (!(disc_mass > 0.0) || !std::isfinite(disc_mass))
        throw std::invalid_argument("disc mass = " + std::to_string(disc_mass) +
                                    " kg: allowed (0, inf)");
}

} // namespace

InterfaceStability interface_stability(const EfgBoundary& boundary, const efg::SparseMatrix& mass,
                                       double contact_stiffness, double disc_mass,
                                       double newmark_gamma) {
    check_contact(newmark_gamma, contact_stiffness, disc_mass);
    const efg::StaticSolver inverse(mass, "coupling: the body's mass matrix M",
                                    "is the density positive?");
    InterfaceStability worst;
    worst.stable_step = std::numeric_limits<double>::infinity();
    for (int k = 0; k < boundary.size(); ++k) {
        const double lambda = point_inverse_mass(boundary, inverse, k);
        const double step = std::sqrt(2.0 / newmark_gamma) /
                            std::sqrt(contact_stiffness * (1.0 / disc_mass + lambda));
        if (step < worst.stable_step) worst = {step, lambda, k};
    }
    return worst;
}

InterfaceStability interface_stability_at_step(const EfgBoundary& boundary,
                                               const efg::SparseMatrix& mass,
                                               const efg::SparseMatrix& stiffness,
                                               double contact_stiffness, double contact_damping,
                                               double disc_mass, double newmark_gamma,
                                               double newmark_beta, double efg_time_step) {
    check_contact(newmark_gamma, contact_stiffness, disc_mass);
    if (!(contact_damping >= 0.0) || !std::isfinite(contact_damping))
        throw std::invalid_argument("contact damping = " + std::to_string(contact_damping) +
                                    " N s/m: allowed [0, inf)");
    if (!(efg_time_step > 0.0) || !(newmark_beta > 0.0))
        throw std::invalid_argument("the EFG step and Newmark's beta must be positive");
    const efg::SparseMatrix effective =
        mass + (newmark_beta * efg_time_step * efg_time_step) * stiffness;
    const efg::StaticSolver inverse(effective, "coupling: the Newmark matrix M + beta Dt^2 K",
                                    "is the density positive?");
    InterfaceStability worst;
    worst.stable_step = std::numeric_limits<double>::infinity();
    const double k = contact_stiffness, c = contact_damping;
    for (int p = 0; p < boundary.size(); ++p) {
        const double lambda = point_inverse_mass(boundary, inverse, p);
        const double mu = 1.0 / (1.0 / disc_mass + lambda);
        const double step =
            std::sqrt(2.0 / newmark_gamma) * 0.5 * (std::sqrt(c * c + 4.0 * k * mu) - c) / k;
        if (step < worst.stable_step) worst = {step, lambda, p};
    }
    return worst;
}

} // namespace demefg::coupling
