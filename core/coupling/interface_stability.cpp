#include "coupling/interface_stability.hpp"

#include "efg/point_load.hpp"
#include "efg/static_solver.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace demefg::coupling {

InterfaceStability interface_stability(const EfgBoundary& boundary, const efg::SparseMatrix& mass,
                                       double contact_stiffness, double disc_mass,
                                       double newmark_gamma) {
    if (!(newmark_gamma >= 0.5) || !std::isfinite(newmark_gamma))
        throw std::invalid_argument("newmark gamma = " + std::to_string(newmark_gamma) +
                                    ": allowed [0.5, inf)");
    if (!(contact_stiffness > 0.0) || !std::isfinite(contact_stiffness))
        throw std::invalid_argument("contact stiffness = " + std::to_string(contact_stiffness) +
                                    " N/m: allowed (0, inf)");
    if (!(disc_mass > 0.0) || !std::isfinite(disc_mass))
        throw std::invalid_argument("disc mass = " + std::to_string(disc_mass) +
                                    " kg: allowed (0, inf)");
    const efg::StaticSolver inverse(mass, "coupling: the body's mass matrix M",
                                    "is the density positive?");
    const auto& mls = boundary.approximation();
    InterfaceStability worst;
    worst.stable_step = std::numeric_limits<double>::infinity();
    for (int k = 0; k < boundary.size(); ++k) {
        const Vec2& x = boundary.reference()[std::size_t(k)];
        Eigen::Matrix2d g;
        for (int d = 0; d < 2; ++d) {
            const Eigen::VectorXd response =
                inverse.solve(efg::point_load_vector(mls, x, Vec2::Unit(d)));
            for (int e = 0; e < 2; ++e) // u''^h(X) of the response, component e
                g(e, d) = efg::point_load_vector(mls, x, Vec2::Unit(e)).dot(response);
        }
        const double lambda =
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(0.5 * (g + g.transpose()))
                .eigenvalues()(1);
        const double step = std::sqrt(2.0 / newmark_gamma) /
                            std::sqrt(contact_stiffness * (1.0 / disc_mass + lambda));
        if (step < worst.stable_step) worst = {step, lambda, k};
    }
    return worst;
}

} // namespace demefg::coupling
