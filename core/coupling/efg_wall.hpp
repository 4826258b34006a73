// The deformed EFG boundary as a DEM wall (DESIGN §5; thesis §6.2.4.1): the polyline through
// the boundary points' deformed positions x_k = X_k + u^h(X_k), both faces solid. A disc meets
// a segment interior (feature 2k) or a vertex (feature 2k + 1), never both for one contact:
// at a convex vertex the narrow phase gives one disc-point contact (thesis Fig. 6-4 b, whose
// force the thesis's first algorithm counted twice).
//
// Motion: the coupling sets the shape at each EFG step from the Newmark state (set_state,
// which returns how far the polyline jumped); between EFG steps, over the DEM substeps, the
// vertices move with the point velocities v_k of the last EFG state (deform), so the wall the
// disc sees moves continuously, and its contact velocity is the rule's v_H at the contact's
// material point (efg_boundary.hpp). SI units.
//
// A body carried by a prescribed rigid translation (a plate whose supports move with a
// wall): the wall's `velocity` (dem::Wall) translates it, the vertices are
// X_k + w + u^h(X_k) with w the translation so far, and the contact velocity is v_H + velocity.
// U is then the displacement relative to the translated supports; the translation is
// kinematic (its start and stop apply no inertial load to the body). Rotation is refused.
#pragma once

#include "coupling/efg_boundary.hpp"
#include "dem/walls/polyline.hpp"

namespace demefg::coupling {

/// Where a contact sits on the chain: segment k and the fraction s in [0, 1] along it.
struct BoundaryLocation {
    int segment = 0;
    double fraction = 0.0;
};

class EfgBoundaryWall final : public dem::Wall<2> {
  public:
    /// The boundary must outlive the wall; the shape starts at U = 0, U' = 0 (set_state).
    EfgBoundaryWall(const EfgBoundary& boundary, ContactVelocityRule rule);

    /// Sets the shape from the nodal parameters U [m] and their velocities U' [m/s] (the
    /// vertices' motion over the next steps and the contact velocity); returns the largest
    /// vertex jump from the previous shape [m] (tell the solver: Solver::add_wall_travel).
    double set_state(const Eigen::VectorXd& parameters, const Eigen::VectorXd& velocities);
    /// Replaces the parameter velocities that the contact velocity is taken from (not the
    /// vertices' motion): the coupling gives the wall's velocity over the DEM's last interval,
    /// which pairs with the kernel's lagged half-step velocity of the disc.
    void set_contact_velocity(const Eigen::VectorXd& velocities) {
        parameter_velocity_ = velocities;
    }

    void touch(const Vec2& centre, double radius,
               std::vector<dem::WallContact<2>>& out) const override;
    double distance(const Vec2& centre) const override;
    double extent_from(const Vec2& point) const override;
    /// The prescribed translation (dem::Wall::advance): moves the vertices and adds to the
    /// frame translation that set_state keeps. Throws std::logic_error for a rotation (the
    /// body's displacement field would have to turn with it).
    void transform(const dem::Rotation<2>& rotation, const Vec2& centre,
                   const Vec2& translation) override;
    std::string kind() const override { return "efg-boundary"; }

    /// v_H [m/s] of the material point under a contact at x on `feature`, by the wall's rule,
    /// plus the prescribed translation's velocity.
    Vec2 contact_velocity(const Vec2& x, int feature) const override;
    /// Moves every vertex by dt v_k; returns max |dt v_k| [m].
    double deform(double dt) override;

    /// The contact at x on `feature` located on the chain (a vertex j is segment j at s = 0,
    /// or the last segment at s = 1), on the current shape or on `vertices` (a shape the
    /// caller kept: the one the contact was evaluated against).
    BoundaryLocation locate(const Vec2& x, int feature) const {
        return locate(x, feature, vertices_);
    }
    static BoundaryLocation locate(const Vec2& x, int feature, const std::vector<Vec2>& vertices);

    const std::vector<Vec2>& vertices() const { return vertices_; }
    const std::vector<Vec2>& vertex_velocities() const { return vertex_velocity_; }
    const EfgBoundary& boundary() const { return *boundary_; }
    ContactVelocityRule rule() const { return rule_; }

  private:
    const EfgBoundary* boundary_;
    ContactVelocityRule rule_;
    std::vector<Vec2> vertices_, vertex_velocity_, scratch_;
    Eigen::VectorXd parameter_velocity_;
    Vec2 translation_ = Vec2::Zero();
};

} // namespace demefg::coupling
