// Point loads by a Dirac delta traction (thesis eq. 6.42-6.45): a force F [N] at x0 [m]
// contributes Phi(x0)^T F to the force vector, i.e. phi_I(x0) F to node I. The force is
// spread over every node whose support covers x0, even when x0 is a node (no Kronecker
// delta); by partition of unity the nodal forces sum to F, and by linear reproduction
// their moment about any point equals that of F.
#pragma once

#include "efg/mls_shape.hpp"

#include <Eigen/Dense>

namespace demefg::efg {

/// Adds Phi(x0)^T F into `force` (size 2N) for the force F [N] at x0 [m].
void add_point_load(const MlsApproximation& approximation, const Eigen::Vector2d& x0,
                    const Eigen::Vector2d& force, Eigen::VectorXd& force_vector);

/// Adds Phi^T F for shape values already evaluated at the load's point.
void add_point_load(const ShapeValues& shape, const Eigen::Vector2d& force,
                    Eigen::VectorXd& force_vector);

/// Phi(x0)^T F as a new vector of size 2N [N].
Eigen::VectorXd point_load_vector(const MlsApproximation& approximation, const Eigen::Vector2d& x0,
                                  const Eigen::Vector2d& force);

} // namespace demefg::efg
