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

/// The same estimate at a given EFG step Dt_E, for a contact with a dashpot c [N s/m] >= 0 (the
/// DEM's lagged dashpot) on a body with stiffness K: the body's point inverse mass is the
/// Newmark step's, g_eff = lambda_max(Phi (M + beta Dt_E^2 K)^-1 Phi^T) (the response of one
/// step to a load at X, u^h = beta Dt_E^2 g_eff F: g for a free mass, far less for a body whose
/// stiffness answers within the step, omega_body Dt_E >> 1), and the limit is the damped
/// central-difference one on the reduced mass mu = 1 / (1/m_disc + g_eff), scaled as above:
///   Dt_E < sqrt(2 / gamma) / 2 (sqrt(c^2 + 4 k mu) - c) / k
/// (dem::critical_time_step; 2 / omega_c without a dashpot). `stable_step` is this limit at
/// the given Dt_E (g_eff depends on it); a step is accepted when Dt_E < stable_step. The stress
/// test nine_disc_plate_stability measures the actual limit against it.
InterfaceStability interface_stability_at_step(const EfgBoundary& boundary,
                                               const efg::SparseMatrix& mass,
                                               const efg::SparseMatrix& stiffness,
                                               double contact_stiffness, double contact_damping,
                                               double disc_mass, double newmark_gamma,
                                               double newmark_beta, double efg_time_step);

} // namespace demefg::coupling
