// A point mass m [kg] attached at x0 [m] (a tip mass, a disc resting on the body): its
// kinetic energy (1/2) m |u^h'(x0)|^2 = (1/2) U'^T (m Phi(x0)^T Phi(x0)) U' adds the
// consistent point-mass matrix M_p = m Phi(x0)^T Phi(x0) (2x2 blocks m phi_I phi_J 1) to M.
// Like the point load (point_load.hpp) it couples every node whose support covers x0.
#pragma once

#include "efg/sparsity.hpp"

#include <Eigen/Dense>

namespace demefg::efg {

/// M_p [kg] for the mass m [kg] >= 0 at x0 [m]. Throws std::invalid_argument for a negative
/// or non-finite mass (naming it), or as MlsApproximation::evaluate for x0.
SparseMatrix point_mass_matrix(const MlsApproximation& approximation, const BlockPattern& pattern,
                               const Eigen::Vector2d& x0, double mass);

} // namespace demefg::efg
