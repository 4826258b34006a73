// The DEM solver: central-difference integration with velocities at half steps (Cundall &
// Strack 1979; thesis Table 6-1, DE column — thesis eq. 6.55 prints a stray factor dt):
//
//   F^n      = contact forces at x^n, dashpots from the lagged velocity v^{n-1/2}
//   v^{n+1/2} = v^{n-1/2} + dt (F^n / m + g)
//   x^{n+1}   = x^n + dt v^{n+1/2}
//
// The initial velocity v(0) of the scene is shifted to v^{-1/2} = v(0) - (dt/2) a(0).
// Stability: every contact is checked each step against dt_crit of dem/stability.hpp (the
// lagged-dashpot limit); non-finite states and overlaps beyond a fraction of the smaller
// radius stop the run too. Each check throws InstabilityError with the step and the contact.
//
// What a scene does not need is skipped: fixed particles are not integrated, fixed-fixed
// pairs are never tested, the energy ledger costs nothing when track_energy is off.
// Contact detection: the broad phase (geometry/broad_phase.hpp: brute force for tiny scenes,
// a cell grid for larger ones) lists the pairs within a Verlet skin; the list is rebuilt only
// when some particle has moved more than skin/2 since the last build (then no unlisted pair
// can have closed its gap), and the narrow phase tests the listed pairs every step. Walls are
// tested against every moving particle each step (scenes have few walls). The contact list
// keeps per-pair history across steps (dem/contact_list.hpp).
#pragma once

#include "dem/contact_list.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/energy_ledger.hpp"
#include "dem/scene.hpp"
#include "dem/stability.hpp"
#include "geometry/broad_phase.hpp"
#include "geometry/narrow_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace demefg::dem {

struct SolverOptions {
    double dt = 0.0;                   ///< time step [s] > 0
    bool track_energy = true;          ///< keep the energy ledger
    bool stability_guard = true;       ///< throw when a contact violates dt_crit
    double max_overlap_fraction = 0.5; ///< of the smaller radius: beyond it the run stops
    /// Verlet skin of the pair list as a fraction of the smallest radius (>= 0; 0 rebuilds
    /// the list every step a particle moves).
    double skin_fraction = 0.2;
    /// How the pair list is built: `automatic` (brute force for tiny scenes, the cell grid
    /// beyond), or one forced. Either lists the same pairs in the same order, so the choice
    /// changes the cost only (a unit test runs both, bit for bit).
    geometry::BroadPhaseMethod broad_phase = geometry::BroadPhaseMethod::automatic;
};

template <int D, class Law> class Solver {
  public:
    Solver(Scene<D>& scene, const Law& law, const SolverOptions& options)
        : scene_(scene), law_(law), options_(options) {
        if (!(options.dt > 0.0) || !std::isfinite(options.dt))
            throw std::invalid_argument("dt = " + std::to_string(options.dt) +
                                        " s: the time step must be finite and > 0");
        if (!(options.skin_fraction >= 0.0) || !std::isfinite(options.skin_fraction))
            throw std::invalid_argument("skin_fraction = " + std::to_string(options.skin_fraction) +
                                        ": the Verlet skin fraction must be finite and >= 0");
        geometry::validate_spheres<D>(scene.particles.position, scene.particles.radius,
                                      scene.particles.fixed);
        const auto& radii = scene.particles.radius;
        const double r_min = radii.empty() ? 0.0 : *std::min_element(radii.begin(), radii.end());
        geometry::BroadPhaseOptions bp;
        bp.skin = options.skin_fraction * (r_min > 0.0 ? r_min : 0.0);
        bp.method = options.broad_phase;
        broad_ = geometry::BroadPhase<D>(bp);
        contacts_.reserve(16 + 4 * scene.particles.size());
        previous_.reserve(16 + 4 * scene.particles.size());
        // v^{-1/2} = v(0) - dt/2 a(0), a(0) with the dashpots seeing v(0).
        compute_forces();
        auto& p = scene_.particles;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!p.fixed[i])
                p.velocity[i] -= 0.5 * options_.dt * (p.force[i] / p.mass[i] + scene_.gravity);
    }

    /// One step: forces at x^n, kick, energy at level n, drift to x^{n+1}.
    void step() {
        compute_forces();
        auto& p = scene_.particles;
        const double dt = options_.dt;
        double kinetic = 0.0, potential = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.fixed[i]) continue;
            const Vec<D> v_old = p.velocity[i];
            p.velocity[i] += dt * (p.force[i] / p.mass[i] + scene_.gravity);
            if (options_.track_energy) {
                const Vec<D> v_mid = 0.5 * (v_old + p.velocity[i]);
                kinetic += 0.5 * p.mass[i] * v_mid.squaredNorm();
                potential -= p.mass[i] * scene_.gravity.dot(p.position[i]);
            }
        }
        if (options_.track_energy) update_ledger(kinetic, potential);
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.fixed[i]) continue;
            p.position[i] += dt * p.velocity[i];
            if (!std::isfinite(p.position[i].squaredNorm()))
                throw InstabilityError("non-finite position of particle " + std::to_string(i) +
                                           " at step " + std::to_string(step_) + stable_step_note(),
                                       step_, long(i), -1, largest_stable_step());
        }
        ++step_;
        move_walls();
    }

    long step_count() const { return step_; }
    double time() const { return double(step_) * options_.dt; }
    /// Time level of the last force evaluation and energy ledger, t_n = (steps - 1) dt.
    double force_time() const { return double(step_ - 1) * options_.dt; }
    double dt() const { return options_.dt; }
    const ContactList<D>& contacts() const { return contacts_; }
    /// The broad phase's current pair list (pairs within the skin at its last build).
    const geometry::BroadPhase<D>& broad_phase() const { return broad_; }
    /// Broad-phase builds so far (the first in the constructor).
    long pair_list_builds() const { return builds_; }
    const EnergyLedger& energy() const { return ledger_; }
    const Scene<D>& scene() const { return scene_; }

    /// The smallest dt_crit over the current contacts (infinity without contacts) [s].
    double largest_stable_step() const {
        double dt = std::numeric_limits<double>::infinity();
        for (const auto& c : contacts_)
            if (c.force.tangent_stiffness > 0.0)
                dt =
                    std::min(dt, critical_time_step(c.force.tangent_stiffness,
                                                    c.force.damping_coefficient, c.effective_mass));
        return dt;
    }

  private:
    /// Rebuild the pair list when a particle moved more than skin/2 since the last build: a
    /// pair's gap shrinks by at most the sum of the two displacements, so an unlisted pair
    /// (gap > skin at the build) cannot touch before then. The trigger uses 0.99 of the
    /// bound, a margin far above the round-off of the displacements (a few ulps).
    void update_pair_list() {
        const auto& p = scene_.particles;
        bool rebuild = reference_.size() != p.size();
        if (!rebuild) {
            const double limit = 0.99 * 0.5 * broad_.options().skin;
            const double limit2 = limit * limit;
            for (std::size_t i = 0; i < p.size() && !rebuild; ++i)
                if (!p.fixed[i] && !((p.position[i] - reference_[i]).squaredNorm() <= limit2))
                    rebuild = true; // also true for a non-finite position
        }
        if (!rebuild) return;
        broad_.build(p.position, p.radius, p.fixed);
        reference_ = p.position; // same size after the first build: no allocation
        ++builds_;
    }

    void compute_forces() {
        auto& p = scene_.particles;
        for (auto& f : p.force)
            f.setZero();
        update_pair_list();
        std::swap(previous_, contacts_);
        contacts_.clear();
        const std::size_t n = p.size();
        const auto& pairs = broad_.pairs();
        std::size_t k = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!p.fixed[i]) {
                for (std::size_t w = 0; w < scene_.planes.size(); ++w) {
                    const auto& plane = scene_.planes[w];
                    const auto g = geometry::sphere_plane<D>(p.position[i], p.radius[i],
                                                             plane.point, plane.normal);
                    if (g.overlap > 0.0)
                        add_contact(int(i), int(w), PartnerKind::plane, g, plane.velocity,
                                    p.mass[i]);
                }
                if constexpr (D == 2) {
                    for (std::size_t w = 0; w < scene_.segments.size(); ++w) {
                        const auto& seg = scene_.segments[w];
                        const auto g =
                            geometry::disc_segment(p.position[i], p.radius[i], seg.a, seg.b);
                        if (g.overlap > 0.0)
                            add_contact(int(i), int(w), PartnerKind::segment, g, seg.velocity,
                                        p.mass[i]);
                    }
                }
            }
            // The listed pairs (i, j), j > i, in order; fixed-fixed pairs are never listed.
            for (; k < pairs.size() && std::size_t(pairs[k].i) == i; ++k) {
                const std::size_t j = std::size_t(pairs[k].j);
                const auto g = geometry::sphere_sphere<D>(p.position[i], p.radius[i], p.position[j],
                                                          p.radius[j]);
                if (g.overlap > 0.0) {
                    const double mi = p.fixed[i] ? rigid : p.mass[i];
                    const double mj = p.fixed[j] ? rigid : p.mass[j];
                    add_contact(int(i), int(j), PartnerKind::particle, g, Vec<D>::Zero(),
                                effective_mass(mi, mj));
                }
            }
        }
        carry_history(previous_, contacts_);
    }

    void add_contact(int i, int partner, PartnerKind kind, const geometry::ContactGeometry<D>& g,
                     const Vec<D>& wall_velocity, double m_c) {
        auto& p = scene_.particles;
        Contact<D> c;
        c.particle = i;
        c.partner = partner;
        c.kind = kind;
        c.overlap = g.overlap;
        c.normal = g.normal;
        c.effective_mass = m_c;
        const Vec<D> v_partner =
            kind == PartnerKind::particle ? p.velocity[std::size_t(partner)] : wall_velocity;
        // The overlap grows when particle i moves against the normal relative to its partner.
        c.overlap_rate = -(p.velocity[std::size_t(i)] - v_partner).dot(g.normal);
        c.force = law_.evaluate(c.overlap, c.overlap_rate, m_c);
        check_contact(c);
        p.force[std::size_t(i)] += c.force.total * g.normal;
        if (kind == PartnerKind::particle)
            p.force[std::size_t(partner)] -= c.force.total * g.normal;
        contacts_.push_back(c);
    }

    void check_contact(const Contact<D>& c) const {
        const auto& p = scene_.particles;
        if (options_.stability_guard &&
            !step_is_stable(c.force.tangent_stiffness, c.force.damping_coefficient,
                            c.effective_mass, options_.dt)) {
            const double stable = critical_time_step(c.force.tangent_stiffness,
                                                     c.force.damping_coefficient, c.effective_mass);
            std::ostringstream msg;
            msg << "unstable step: dt = " << options_.dt << " s exceeds the stable limit " << stable
                << " s of contact " << describe(c) << " at step " << step_ << " (overlap "
                << c.overlap << " m, tangent stiffness " << c.force.tangent_stiffness << " N/m)";
            throw InstabilityError(msg.str(), step_, c.particle, partner_id(c), stable);
        }
        double r = p.radius[std::size_t(c.particle)];
        if (c.kind == PartnerKind::particle) r = std::min(r, p.radius[std::size_t(c.partner)]);
        if (c.overlap > options_.max_overlap_fraction * r || !std::isfinite(c.force.total)) {
            std::ostringstream msg;
            const double stable = critical_time_step(c.force.tangent_stiffness,
                                                     c.force.damping_coefficient, c.effective_mass);
            msg << "blow-up: overlap " << c.overlap << " m of contact " << describe(c)
                << " exceeds " << options_.max_overlap_fraction << " of the smaller radius at step "
                << step_ << " (dt = " << options_.dt << " s; stable step of this contact " << stable
                << " s)";
            throw InstabilityError(msg.str(), step_, c.particle, partner_id(c), stable);
        }
    }

    void update_ledger(double kinetic, double potential) {
        double strain = 0.0, dashpot_power = 0.0, wall_power = 0.0;
        for (const auto& c : contacts_) {
            strain += c.force.strain_energy;
            // Overlap rate at the integer level, from the averaged velocities.
            const Vec<D> vi = mid_velocity(std::size_t(c.particle));
            const Vec<D> vj = c.kind == PartnerKind::particle ? mid_velocity(std::size_t(c.partner))
                                                              : wall_velocity(c);
            dashpot_power += c.force.dashpot * (-(vi - vj).dot(c.normal));
            if (c.kind != PartnerKind::particle) wall_power += c.force.total * c.normal.dot(vj);
        }
        // Trapezoidal rule between the integer levels n-1 and n.
        if (step_ > 0) {
            ledger_.dashpot += 0.5 * options_.dt * (last_dashpot_power_ + dashpot_power);
            ledger_.boundary_work += 0.5 * options_.dt * (last_wall_power_ + wall_power);
        }
        last_dashpot_power_ = dashpot_power;
        last_wall_power_ = wall_power;
        ledger_.kinetic = kinetic;
        ledger_.potential = potential;
        ledger_.strain = strain;
    }

    /// v^n = (v^{n-1/2} + v^{n+1/2})/2, valid inside update_ledger (after the kick).
    Vec<D> mid_velocity(std::size_t i) const {
        const auto& p = scene_.particles;
        if (p.fixed[i]) return p.velocity[i];
        return p.velocity[i] - 0.5 * options_.dt * (p.force[i] / p.mass[i] + scene_.gravity);
    }

    Vec<D> wall_velocity(const Contact<D>& c) const {
        if (c.kind == PartnerKind::plane) return scene_.planes[std::size_t(c.partner)].velocity;
        if constexpr (D == 2) return scene_.segments[std::size_t(c.partner)].velocity;
        return Vec<D>::Zero();
    }

    void move_walls() {
        const double dt = options_.dt;
        for (auto& plane : scene_.planes)
            plane.point += dt * plane.velocity;
        if constexpr (D == 2)
            for (auto& seg : scene_.segments) {
                seg.a += dt * seg.velocity;
                seg.b += dt * seg.velocity;
            }
    }

    long partner_id(const Contact<D>& c) const {
        if (c.kind == PartnerKind::particle) return c.partner;
        long offset = long(scene_.particles.size());
        if (c.kind == PartnerKind::segment) offset += long(scene_.planes.size());
        return offset + c.partner;
    }

    std::string describe(const Contact<D>& c) const {
        const char* kind = c.kind == PartnerKind::particle ? "particle"
                           : c.kind == PartnerKind::plane  ? "plane"
                                                           : "segment";
        return "(particle " + std::to_string(c.particle) + ", " + kind + " " +
               std::to_string(c.partner) + ")";
    }

    std::string stable_step_note() const {
        std::ostringstream s;
        s << " (dt = " << options_.dt << " s; stable step of the current contacts "
          << largest_stable_step() << " s)";
        return s.str();
    }

    Scene<D>& scene_;
    Law law_;
    SolverOptions options_;
    ContactList<D> contacts_, previous_; ///< this step's contacts and the last step's
    geometry::BroadPhase<D> broad_;
    std::vector<Vec<D>> reference_; ///< positions at the last pair-list build [m]
    long builds_ = 0;
    EnergyLedger ledger_;
    double last_dashpot_power_ = 0.0, last_wall_power_ = 0.0;
    long step_ = 0;
};

} // namespace demefg::dem
