// The stable step of the coupled scheme's explicit element (staggered_step.hpp): a contact of
// stiffness k between a disc of mass m_d and the body at the boundary point X is a spring
// between m_d and the body's point inverse mass g(X) = lambda_max(Phi(X) M^-1 Phi(X)^T) (the
// acceleration u''^h(X) per unit force at X when only inertia resists, the short-time limit
// of the body's response), omega_c^2 = k (1 / m_d + g(X)), at the worst boundary point. The
// spring evaluated at the Newmark predictor U~ (Hughes & Liu's explicit element) on a point
// mass amplifies by a factor whose spectral radius stays 1 up to omega Dt = sqrt(2 / gamma)
// whatever beta (the 3 x 3 amplification matrix of (u, Dt u', Dt^2 u''); 2 for average
// acceleration, the central difference's limit; 1.155 for the thesis's gamma = 1.5), so
//   Dt_E < sqrt(2 / gamma) / omega_c. With consistent MLS mass a corner point's g is large
// (its support holds little mass), so the body, not the disc, sets the limit: the stress test
// (coupling_stability) measures the actual limit against this estimate.
#pragma once

#include "coupling/efg_boundary.hpp"
#include "efg/sparsity.hpp"

namespace demefg::coupling {

struct InterfaceStability {
    double stable_step = 0.0;  ///< 2 / omega_c at the worst point [s]
    double inverse_mass = 0.0; ///< g at the worst point [1/kg]
    int point = 0;             ///< the worst boundary point
};

/// The estimate for contacts of stiffness k [N/m] > 0 with discs of mass >= disc_mass [kg] > 0
/// on the body of mass matrix M integrated with Newmark's gamma >= 1/2 (one Cholesky
/// factorisation, two solves per boundary point).
InterfaceStability interface_stability(const EfgBoundary& boundary, const efg::SparseMatrix& mass,
                                       double contact_stiffness, double disc_mass,
                                       double newmark_gamma);

} // namespace demefg::coupling
