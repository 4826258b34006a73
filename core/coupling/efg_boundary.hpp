// The EFG boundary that discs touch (thesis §6.2.4, DESIGN §5): an ordered chain of material
// points X_0 ... X_{n-1} on the body's boundary, n >= 2, in reference coordinates. Their
// deformed positions and velocities come from the nodal parameters through the MLS
// approximation, x_k = X_k + u^h(X_k) = X_k + sum_I phi_I(X_k) U_I and v_k = sum_I
// phi_I(X_k) U'_I: the nodal parameters are not displacements (no Kronecker delta), so the
// boundary is never drawn through x_I + U_I. The deformed boundary is the polyline through
// the x_k (the DEM wall, efg_wall.hpp).
//
// The velocity of the boundary's material point X_H under a contact, and where its reaction
// goes (interface_load.hpp), three rules:
//   polyline       v_H = (1 - s) v_k + s v_{k+1}, the points' velocities u'^h(X_k) interpolated
//                  along the segment, and the reaction spread the same way, (1 - s) to X_k and
//                  s to X_{k+1} (each by its Phi(X)^T): the wall the disc touches is the
//                  polyline, so the work the reaction does on the body equals the work the
//                  wall does on the disc (energy-consistent; the default);
//   consistent     v_H = sum_I phi_I(X_H) U'_I (the approximation's own velocity there), the
//                  reaction as the point load Phi(X_H)^T F (thesis eq. 6.42): consistent with
//                  the MLS field, not with the polyline the disc touches — where u^h curves
//                  between the points the pair does net work;
//   thesis_linear  thesis eq. 6.40-6.41: v_H = v_i + (l_iH / l_i,i+1)(v_{i+1} - v_i) with v_i
//                  the NODAL PARAMETERS U'_i of the boundary nodes i, i+1 (the thesis's chain
//                  is made of nodes), v_H = v_j at a vertex, and the point load Phi(X_H)^T F.
//                  Needs every point to be a node.
// They differ by the approximation's non-interpolation (parameters vs values) and by the
// curvature of u^h between the points; the cases measure the difference.
#pragma once

#include "efg/mls_shape.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace demefg::coupling {

using Vec2 = Eigen::Vector2d;

enum class ContactVelocityRule { polyline, consistent, thesis_linear };
/// "polyline" | "consistent" | "thesis_linear"; throws std::invalid_argument naming the value
/// otherwise.
ContactVelocityRule contact_velocity_rule(const std::string& name);
std::string to_string(ContactVelocityRule rule);

class EfgBoundary {
  public:
    /// `reference` [m]: the chain's material points, >= 2, consecutive points distinct;
    /// `nodes`: for each point the node it coincides with (needed by thesis_linear; empty
    /// when the points are not nodes). The approximation must outlive this object. Throws
    /// std::invalid_argument for fewer than two points, a repeated consecutive point, a node
    /// list of the wrong size or a node not at its point, or where the approximation is
    /// singular (MlsApproximation::evaluate's message).
    EfgBoundary(const efg::MlsApproximation& approximation, std::vector<Vec2> reference,
                std::vector<int> nodes = {});

    int size() const { return int(reference_.size()); }
    const std::vector<Vec2>& reference() const { return reference_; }
    const efg::MlsApproximation& approximation() const { return *approximation_; }
    /// phi at the point X_k, evaluated once.
    const efg::ShapeValues& shape(int point) const { return shapes_[std::size_t(point)]; }
    bool points_are_nodes() const { return !nodes_.empty(); }

    /// x_k = X_k + u^h(X_k) for the nodal parameters U [m] (size 2N).
    void deformed_positions(const Eigen::VectorXd& parameters, std::vector<Vec2>& out) const;
    /// v_k = u'^h(X_k) for the nodal parameter velocities U' [m/s].
    void point_velocities(const Eigen::VectorXd& parameter_velocities,
                          std::vector<Vec2>& out) const;

    /// The material point under a contact at segment k (k in [0, n-2]) at the fraction s in
    /// [0, 1] of its deformed length: X_k + s (X_{k+1} - X_k) [m].
    Vec2 material_point(int segment, double fraction) const;

    /// v_H [m/s] at segment k, fraction s, under `rule` (a vertex contact at point j is
    /// segment j, s = 0, or the last segment, s = 1).
    Vec2 contact_velocity(ContactVelocityRule rule, int segment, double fraction,
                          const Eigen::VectorXd& parameter_velocities) const;

  private:
    const efg::MlsApproximation* approximation_;
    std::vector<Vec2> reference_;
    std::vector<int> nodes_;
    std::vector<efg::ShapeValues> shapes_; ///< phi at each X_k, evaluated once
    mutable efg::ShapeValues scratch_;
};

} // namespace demefg::coupling
