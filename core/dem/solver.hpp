// The DEM solver: central-difference integration with velocities at half steps (Cundall &
// Strack 1979; thesis Table 6-1, DE column — thesis eq. 6.55 prints a stray factor dt):
//
//   F^n, T^n         = contact forces and torques at x^n, from the lagged v^{n-1/2}, omega^{n-1/2}
//   v^{n+1/2}        = v^{n-1/2} + dt (F^n / m + g),   omega^{n+1/2} = omega^{n-1/2} + dt T^n / I
//   x^{n+1}          = x^n + dt v^{n+1/2}
//
// The initial velocity v(0) of the scene is shifted to v^{-1/2} = v(0) - (dt/2) a(0) (and
// omega likewise). Discs and spheres are solid bodies of revolution, so their orientation
// never enters a force and is not integrated; a sphere's inertia is isotropic, so there is no
// gyroscopic term.
//
// Per contact and step, in this order (the contact model fixes the order inside step 3):
//   1. geometry (narrow phase) of every listed pair and every listed particle-wall pair;
//   2. the contact's predecessor in the last step's list (one merge pass: both lists are in
//      contact_before order): its pair parameters and history are carried over, or, for a
//      contact that opens, the parameters are built from the two materials (mixing rules);
//   3. kinematics (relative velocity at the contact point, spins included) and the model's
//      evaluation: normal force, tangential force, their torques on both bodies;
//   4. the stability check (dem/stability.hpp: the lagged-dashpot limit on the normal spring
//      and, with friction, on the shear spring; once, at the opening step, for a model whose
//      stiffnesses are fixed when the contact opens) and the blow-up check; each throws
//      InstabilityError with the step and the contact.
//
// What a scene does not need is skipped: fixed particles are not integrated, fixed-fixed
// pairs are never tested, spins and torques exist only for models with a tangential or
// rolling part, and the energy ledger costs nothing when track_energy is off (the sub-models
// are not asked for their strain energies and slip work then).
// Clumps (dem/clumps.hpp; 2D): a scene with clumps takes a second instantiation of the step
// loop, which skips the members in the particle pass and then, per clump, sums the members'
// contact forces and torques (T = sum (x_k - X) x F_k + T_k), kicks V and omega with the same
// leapfrog, drifts X and theta, and places the members rigidly (x_k = X + R(theta) b_k,
// v_k = V + omega x (x_k - X), spin omega). A clump turns whatever the contact model: a
// frictionless model's normal forces whose lines miss X turn it, so clumps carry their own
// omega even when the model has no spins (Model::needs_spin false). A scene without clumps
// runs exactly the loop it ran before (no clump test inside it). Pairs of members of one
// clump are dropped from the broad phase's list when it is built. The ledger books kinetic,
// rotational and potential energy per clump, and each contact's powers from the members'
// velocities at the integer level, v_k^n = V^n + omega^n x (x_k^n - X^n). A clump whose
// rotation is held fixed (Clumps::rotation_fixed) skips its omega kick: omega stays 0 and
// theta unchanged, the torque is ignored (the constraint's reaction does no work at omega =
// 0, so the ledger needs no term for it).
// Contact detection: the broad phase (geometry/broad_phase.hpp) lists the particle pairs within
// a Verlet skin, and the solver lists the particle-wall pairs within the same skin (by each
// wall's distance); both lists are rebuilt only when some particle or wall has moved more
// than skin/2 since the last build (then no unlisted pair can have closed its gap), and the
// narrow phase tests the listed pairs every step.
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
    /// Body damping, per moving particle, from the lagged velocity v^{n-1/2} (none by default):
    ///  - global (mass-proportional; Cundall & Strack 1979): F = -alpha m v, alpha [1/s] >= 0
    ///    with alpha dt < 2 (beyond it a free particle's velocity grows: v^{n+1/2} =
    ///    (1 - alpha dt) v^{n-1/2});
    ///  - local (PFC): each component of the unbalanced force F + m g (torque M) reduced by
    ///    alpha_l |F_k + m g_k| in the direction that opposes v_k (omega_k), alpha_l in [0, 1).
    double global_damping = 0.0;
    double local_damping = 0.0;
};

/// Effective mass of the tangential oscillation of a solid sphere (disc) on a fixed partner,
/// m_c / (1 + m r^2 / I) = (2/7) m_c (sphere) or (1/3) m_c (disc): the mass the shear spring's
/// stability check uses. A contact of a clump member takes the smaller of this and its clump's
/// Clumps::tangential_factor (the longest lever arm of the clump; Solver::tangential_factor).
template <int D> constexpr double tangential_mass_factor() {
    return D == 3 ? 2.0 / 7.0 : 1.0 / 3.0;
}

template <int D, class Model> class Solver {
  public:
    using contact_type = Contact<D, Model>;

    Solver(Scene<D>& scene, const Model& model, const SolverOptions& options)
        : scene_(scene), model_(model), options_(options) {
        if (!(options.dt > 0.0) || !std::isfinite(options.dt))
            throw std::invalid_argument("dt = " + std::to_string(options.dt) +
                                        " s: the time step must be finite and > 0");
        if (!(options.skin_fraction >= 0.0) || !std::isfinite(options.skin_fraction))
            throw std::invalid_argument("skin_fraction = " + std::to_string(options.skin_fraction) +
                                        ": the Verlet skin fraction must be finite and >= 0");
        geometry::validate_spheres<D>(scene.particles.position, scene.particles.radius,
                                      scene.particles.fixed);
        if (!(options.global_damping >= 0.0 && options.global_damping * options.dt < 2.0))
            throw std::invalid_argument(
                "global_damping = " + std::to_string(options.global_damping) +
                " 1/s: outside [0, 2/dt) = [0, " + std::to_string(2.0 / options.dt) +
                ") (beyond, the damped velocity grows at every step)");
        if (!(options.local_damping >= 0.0 && options.local_damping < 1.0))
            throw std::invalid_argument("local_damping = " + std::to_string(options.local_damping) +
                                        ": outside [0, 1)");
        has_clumps_ = !scene.clumps.empty();
        if (has_clumps_ && body_damped()) {
            std::ostringstream s;
            s << "global_damping = " << options.global_damping
              << ", local_damping = " << options.local_damping
              << ": body damping of clumps is not supported yet (allowed with clumps: 0)";
            throw std::invalid_argument(s.str());
        }
        validate_materials();
        const auto& radii = scene.particles.radius;
        const double r_min = radii.empty() ? 0.0 : *std::min_element(radii.begin(), radii.end());
        geometry::BroadPhaseOptions bp;
        bp.skin = options.skin_fraction * (r_min > 0.0 ? r_min : 0.0);
        bp.method = options.broad_phase;
        broad_ = geometry::BroadPhase<D>(bp);
        wall_travel_.assign(scene.walls.size(), 0.0);
        // One contact per particle to start (a column's); a denser scene grows the two lists in
        // its first steps, and they keep their size after (the swap keeps both capacities).
        contacts_.reserve(16 + scene.particles.size());
        previous_.reserve(16 + scene.particles.size());
        // v^{-1/2} = v(0) - dt/2 a(0), a(0) with the dashpots seeing v(0); omega likewise.
        body_power_.assign(scene.particles.size(), 0.0);
        compute_forces();
        apply_body_damping();
        auto& p = scene_.particles;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!p.fixed[i]) {
                p.velocity[i] -= 0.5 * options_.dt * (p.force[i] / p.mass[i] + scene_.gravity);
                if constexpr (Model::needs_spin)
                    p.angular_velocity[i] -= 0.5 * options_.dt * p.torque[i] / p.inertia[i];
            }
        if (has_clumps_) start_clumps();
    }

    /// One step: forces at x^n, kick, energy at level n, drift to x^{n+1}.
    void step() {
        if (has_clumps_)
            advance<true>();
        else
            advance<false>();
    }

    long step_count() const { return step_; }
    double time() const { return double(step_) * options_.dt; }
    /// Time level of the last force evaluation and energy ledger, t_n = (steps - 1) dt.
    double force_time() const { return double(step_ - 1) * options_.dt; }
    double dt() const { return options_.dt; }
    const Model& model() const { return model_; }
    const ContactList<D, Model>& contacts() const { return contacts_; }
    /// The contacts of the last step that did not survive into this one, with their last
    /// state.
    const ContactList<D, Model>& ended_contacts() const { return ended_; }
    /// With track_energy: the energy increments of the last step of contacts()[k] and of
    /// ended_contacts()[k] (the closing half of the trapezoid); the ledger's dashpot and
    /// boundary terms are exactly their sums.
    const std::vector<ContactWork>& contact_work() const { return work_; }
    const std::vector<ContactWork>& ended_work() const { return ended_work_; }
    /// The broad phase's current pair list (pairs within the skin at its last build).
    const geometry::BroadPhase<D>& broad_phase() const { return broad_; }
    /// Particle-wall pairs listed at the last build: (particle, wall), sorted.
    const std::vector<std::pair<int, int>>& wall_pairs() const { return wall_pairs_; }
    /// Bytes of the solver's own storage (capacities; the scene's particles not included):
    /// the three contact lists, the energy increments, the pair lists and the broad phase.
    std::size_t memory_bytes() const {
        const auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
        return bytes(contacts_) + bytes(previous_) + bytes(ended_) + bytes(work_) +
               bytes(ended_work_) + bytes(touched_) + broad_.memory_bytes() + bytes(wall_pairs_) +
               bytes(wall_travel_) + bytes(reference_) + bytes(mobile_) + bytes(body_damping_) +
               bytes(body_damping_torque_) + bytes(body_power_) + bytes(clump_pairs_) +
               bytes(level_velocity_) + bytes(level_spin_);
    }
    /// Bytes of one contact record of this model.
    static constexpr std::size_t contact_record_bytes() { return sizeof(contact_type); }
    /// Broad-phase builds so far (the first in the constructor).
    long pair_list_builds() const { return builds_; }
    const EnergyLedger& energy() const { return ledger_; }
    const Scene<D>& scene() const { return scene_; }

    /// Tell the solver that wall w moved by up to `distance` [m] outside its advance() (a
    /// deformable wall set to a new shape between steps): the pair lists are rebuilt when
    /// the travel since the last build exceeds half the skin, as for any motion.
    void add_wall_travel(int wall, double distance) {
        wall_travel_.at(std::size_t(wall)) += distance;
    }

    /// The smallest dt_crit over the current contacts (infinity without contacts) [s].
    double largest_stable_step() const {
        double dt = std::numeric_limits<double>::infinity();
        for (const auto& c : contacts_) {
            if (c.force.tangent_stiffness > 0.0)
                dt = std::min(dt, critical_time_step(c.force.tangent_stiffness,
                                                     c.force.damping_coefficient,
                                                     normal_stability_mass(c)));
            if constexpr (Model::frictional)
                dt = std::min(dt, critical_time_step(c.tangential.stiffness,
                                                     c.tangential.damping_coefficient,
                                                     tangential_factor(c) * c.pair.effective_mass));
            if constexpr (Model::rolling_type::active)
                if (c.rolling.stiffness > 0.0)
                    dt = std::min(dt, critical_time_step(c.rolling.stiffness,
                                                         c.rolling.damping_coefficient,
                                                         rolling_inertia(c)));
        }
        return dt;
    }

  private:
    /// The step of step(), compiled twice: without clumps (the loop a scene without clumps
    /// always ran) and with them (members skipped in the particle pass, moved by their clump).
    template <bool with_clumps> void advance() {
        compute_forces();
        apply_body_damping();
        auto& p = scene_.particles;
        const double dt = options_.dt;
        const bool damped = body_damped();
        double kinetic = 0.0, rotational = 0.0, potential = 0.0, body_work = 0.0;
        for (const std::size_t i : mobile_) {
            if constexpr (with_clumps)
                if (p.clump[i] >= 0) continue;
            const Vec<D> v_old = p.velocity[i];
            p.velocity[i] += dt * (p.force[i] / p.mass[i] + scene_.gravity);
            double power = 0.0; // what the body damping takes at level n [W]
            if (options_.track_energy) {
                const Vec<D> v_mid = 0.5 * (v_old + p.velocity[i]);
                kinetic += 0.5 * p.mass[i] * v_mid.squaredNorm();
                potential -= p.mass[i] * scene_.gravity.dot(p.position[i]);
                if (damped) power -= body_damping_[i].dot(v_mid);
            }
            if constexpr (Model::needs_spin) {
                const Spin<D> w_old = p.angular_velocity[i];
                p.angular_velocity[i] += dt * p.torque[i] / p.inertia[i];
                if (options_.track_energy) {
                    const Spin<D> w_mid = 0.5 * (w_old + p.angular_velocity[i]);
                    rotational += 0.5 * p.inertia[i] * spin_squared_norm<D>(w_mid);
                    if (damped) power -= spin_dot<D>(body_damping_torque_[i], w_mid);
                }
            }
            if (damped && options_.track_energy) {
                if (step_ > 0) body_work += 0.5 * dt * (body_power_[i] + power);
                body_power_[i] = power;
            }
        }
        ledger_.body_damping += body_work;
        if constexpr (with_clumps) kick_clumps(kinetic, rotational, potential);
        if (options_.track_energy) update_ledger(kinetic, rotational, potential);
        for (const std::size_t i : mobile_) {
            if constexpr (with_clumps)
                if (p.clump[i] >= 0) continue;
            p.position[i] += dt * p.velocity[i];
            if (!std::isfinite(p.position[i].squaredNorm()))
                throw InstabilityError("non-finite position of particle " + std::to_string(i) +
                                           " at step " + std::to_string(step_) + stable_step_note(),
                                       step_, long(i), -1, largest_stable_step());
        }
        if constexpr (with_clumps) drift_clumps();
        ++step_;
        move_walls();
    }

    /// Sum the members' contact forces and torques onto each clump (at level n): F = sum F_k,
    /// T = sum (x_k - X) x F_k + T_k (T_k only for models with spin; a normal force acts along
    /// the line through the member's centre, so its moment about the member is 0).
    void gather_clump_loads() {
        if constexpr (D == 2) {
            auto& c = scene_.clumps;
            const auto& p = scene_.particles;
            for (std::size_t b = 0; b < c.size(); ++b) {
                Vec<D> f = Vec<D>::Zero();
                double t = 0.0;
                const std::size_t first = std::size_t(c.first[b]);
                const std::size_t last = first + std::size_t(c.count[b]);
                for (std::size_t k = first; k < last; ++k) {
                    f += p.force[k];
                    t += moment_of<D>(Vec<D>(p.position[k] - c.position[b]), p.force[k]);
                    if constexpr (Model::needs_spin) t += p.torque[k];
                }
                c.force[b] = f;
                c.torque[b] = t;
            }
        }
    }

    /// Members at their clump's pose, moving with it: x_k = X + R(theta) b_k,
    /// v_k = V + omega x R(theta) b_k, spin omega.
    void place_members() {
        if constexpr (D == 2) {
            const auto& c = scene_.clumps;
            auto& p = scene_.particles;
            for (std::size_t b = 0; b < c.size(); ++b) {
                const std::size_t first = std::size_t(c.first[b]);
                const std::size_t offsets = std::size_t(c.offset_begin[b]);
                const double cos_t = std::cos(c.angle[b]), sin_t = std::sin(c.angle[b]);
                for (int m = 0; m < c.count[b]; ++m) {
                    const Vec<2>& body = c.offset[offsets + std::size_t(m)];
                    const Vec<2> r(cos_t * body.x() - sin_t * body.y(),
                                   sin_t * body.x() + cos_t * body.y());
                    const std::size_t k = first + std::size_t(m);
                    p.position[k] = c.position[b] + r;
                    p.velocity[k] = c.velocity[b] + spin_cross<D>(c.angular_velocity[b], r);
                    p.angular_velocity[k] = c.angular_velocity[b];
                }
            }
        }
    }

    /// The constructor's half-step shift of the clumps, V^{-1/2} = V(0) - dt/2 (F/M + g),
    /// omega^{-1/2} = omega(0) - dt/2 T/I, with the members' loads at t = 0.
    void start_clumps() {
        if constexpr (D == 2) {
            gather_clump_loads();
            auto& c = scene_.clumps;
            const double h = 0.5 * options_.dt;
            for (std::size_t b = 0; b < c.size(); ++b) {
                c.velocity[b] -= h * (c.force[b] / c.mass[b] + scene_.gravity);
                if (!c.rotation_fixed[b]) c.angular_velocity[b] -= h * c.torque[b] / c.inertia[b];
            }
            place_members();
        }
    }

    /// The clumps' kick to V^{n+1/2}, omega^{n+1/2}; with track_energy their energies at level
    /// n (added to the particles') and the members' velocities and spins at level n, for the
    /// contacts' powers.
    void kick_clumps(double& kinetic, double& rotational, double& potential) {
        if constexpr (D == 2) {
            gather_clump_loads();
            auto& c = scene_.clumps;
            const auto& p = scene_.particles;
            const double dt = options_.dt;
            if (options_.track_energy) {
                level_velocity_.resize(p.size());
                level_spin_.resize(p.size());
            }
            for (std::size_t b = 0; b < c.size(); ++b) {
                const Vec<D> v_old = c.velocity[b];
                const double w_old = c.angular_velocity[b];
                c.velocity[b] += dt * (c.force[b] / c.mass[b] + scene_.gravity);
                if (!c.rotation_fixed[b]) c.angular_velocity[b] += dt * c.torque[b] / c.inertia[b];
                if (!options_.track_energy) continue;
                const Vec<D> v_mid = 0.5 * (v_old + c.velocity[b]);
                const double w_mid = 0.5 * (w_old + c.angular_velocity[b]);
                kinetic += 0.5 * c.mass[b] * v_mid.squaredNorm();
                rotational += 0.5 * c.inertia[b] * w_mid * w_mid;
                potential -= c.mass[b] * scene_.gravity.dot(c.position[b]);
                const std::size_t first = std::size_t(c.first[b]);
                for (std::size_t k = first; k < first + std::size_t(c.count[b]); ++k) {
                    level_velocity_[k] =
                        v_mid + spin_cross<D>(w_mid, Vec<D>(p.position[k] - c.position[b]));
                    level_spin_[k] = w_mid;
                }
            }
        }
    }

    /// The clumps' drift to X^{n+1}, theta^{n+1}, and their members placed there.
    void drift_clumps() {
        if constexpr (D == 2) {
            auto& c = scene_.clumps;
            const double dt = options_.dt;
            for (std::size_t b = 0; b < c.size(); ++b) {
                c.position[b] += dt * c.velocity[b];
                c.angle[b] += dt * c.angular_velocity[b];
                if (!std::isfinite(c.position[b].squaredNorm() + c.angle[b]))
                    throw InstabilityError("non-finite position of clump " + std::to_string(b) +
                                               " at step " + std::to_string(step_) +
                                               stable_step_note(),
                                           step_, long(c.first[b]), -1, largest_stable_step());
            }
            place_members();
        }
    }

    /// The tangential mass factor of a contact's stability check: the solid body's, or for a
    /// contact of a clump member the smaller of it and the clumps' (Clumps::tangential_factor:
    /// with each side's factor f_i a lower bound of its tangential mass over its mass, the
    /// smallest f times m_c bounds the pair's 1/(1/(f_1 m_1) + 1/(f_2 m_2)) from below).
    /// A member of a clump whose rotation is held fixed counts with its clump's factor alone
    /// (1: it cannot turn, its tangential mass is M), not with the free disc's.
    double tangential_factor(const contact_type& c) const {
        const double disc = tangential_mass_factor<D>();
        if (!has_clumps_) return disc;
        const auto& p = scene_.particles;
        const auto& clumps = scene_.clumps;
        const auto side = [&](int clump) {
            if (clump < 0) return disc;
            const double g = clumps.tangential_factor[std::size_t(clump)];
            return clumps.rotation_fixed[std::size_t(clump)] ? g : std::min(disc, g);
        };
        double f = side(p.clump[std::size_t(c.particle)]);
        if (c.kind == PartnerKind::particle) f = std::min(f, side(p.clump[std::size_t(c.partner)]));
        return f;
    }

    /// Every particle and wall names a material that exists, and the model accepts every
    /// pair of materials that can meet (throws MaterialError naming the sub-model, the
    /// parameter and the two materials). Radii and masses do not enter the checks.
    void validate_materials() const {
        const auto& p = scene_.particles;
        const int count = int(scene_.materials.size());
        auto check_index = [&](int m, const std::string& who) {
            if (m < 0 || m >= count)
                throw std::invalid_argument(who + " has material " + std::to_string(m) +
                                            " outside [0, " + std::to_string(count) +
                                            ") (the scene has " + std::to_string(count) +
                                            " materials)");
        };
        std::vector<char> used(std::size_t(count), 0), walls(std::size_t(count), 0);
        for (std::size_t i = 0; i < p.size(); ++i) {
            check_index(p.material[i], "particle " + std::to_string(i));
            used[std::size_t(p.material[i])] = 1;
        }
        for (std::size_t w = 0; w < scene_.walls.size(); ++w) {
            check_index(scene_.walls[w]->material, "wall " + std::to_string(w));
            walls[std::size_t(scene_.walls[w]->material)] = 1;
        }
        for (int a = 0; a < count; ++a)
            if (used[std::size_t(a)] || walls[std::size_t(a)])
                validate_material(scene_.materials[std::size_t(a)],
                                  "material " + std::to_string(a));
        for (int a = 0; a < count; ++a)
            for (int b = 0; b < count; ++b) {
                if (!used[std::size_t(a)] || !(used[std::size_t(b)] || walls[std::size_t(b)]))
                    continue;
                const bool wall = !used[std::size_t(b)];
                try {
                    model_.prepare(MaterialPair{scene_.materials[std::size_t(a)],
                                                scene_.materials[std::size_t(b)], 1.0,
                                                wall ? rigid : 1.0, 1.0, wall ? rigid : 1.0});
                } catch (const MaterialError& e) {
                    throw MaterialError(std::string(e.what()) + " [materials " + std::to_string(a) +
                                        " and " + std::to_string(b) + "]");
                }
            }
    }

    bool body_damped() const {
        return options_.global_damping > 0.0 || options_.local_damping > 0.0;
    }

    /// Add the body damping forces (and torques) from the current velocities v^{n-1/2} to
    /// p.force (p.torque), keeping them for the ledger.
    void apply_body_damping() {
        if (!body_damped()) return;
        auto& p = scene_.particles;
        body_damping_.assign(p.size(), Vec<D>::Zero());
        if constexpr (Model::needs_spin) body_damping_torque_.assign(p.size(), zero_spin<D>());
        const double alpha = options_.global_damping, alpha_l = options_.local_damping;
        auto opposing = [](double value, double velocity) {
            return velocity > 0.0 ? -std::abs(value) : (velocity < 0.0 ? std::abs(value) : 0.0);
        };
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.fixed[i]) continue;
            Vec<D> f = -alpha * p.mass[i] * p.velocity[i];
            if (alpha_l > 0.0) {
                const Vec<D> unbalanced = p.force[i] + p.mass[i] * scene_.gravity;
                for (int k = 0; k < D; ++k)
                    f[k] += alpha_l * opposing(unbalanced[k], p.velocity[i][k]);
            }
            body_damping_[i] = f;
            p.force[i] += f;
            if constexpr (Model::needs_spin) {
                if (alpha_l > 0.0) {
                    Spin<D> m = zero_spin<D>();
                    if constexpr (D == 2) {
                        m = alpha_l * opposing(p.torque[i], p.angular_velocity[i]);
                    } else {
                        for (int k = 0; k < 3; ++k)
                            m[k] = alpha_l * opposing(p.torque[i][k], p.angular_velocity[i][k]);
                    }
                    body_damping_torque_[i] = m;
                    p.torque[i] += m;
                }
            }
        }
    }

    /// Rebuild the pair lists when a particle or a wall moved more than skin/2 since the
    /// last build: a pair's gap shrinks by at most the sum of the two displacements, so an
    /// unlisted pair (gap > skin at the build) cannot touch before then. The trigger uses
    /// 0.99 of the bound, a margin far above the round-off of the displacements (a few ulps).
    void update_pair_list() {
        const auto& p = scene_.particles;
        bool rebuild = reference_.size() != p.size();
        const double limit = 0.99 * 0.5 * broad_.options().skin;
        if (!rebuild) {
            const double limit2 = limit * limit;
            for (std::size_t k = 0; k < mobile_.size() && !rebuild; ++k) {
                const std::size_t i = mobile_[k];
                if (!((p.position[i] - reference_[i]).squaredNorm() <= limit2))
                    rebuild = true; // also true for a non-finite position
            }
            for (std::size_t w = 0; w < wall_travel_.size() && !rebuild; ++w)
                if (!(wall_travel_[w] <= limit)) rebuild = true;
        }
        if (!rebuild) return;
        broad_.build(p.position, p.radius, p.fixed);
        if (has_clumps_) { // members of one clump never touch each other
            clump_pairs_.clear();
            for (const auto& pair : broad_.pairs()) {
                const int a = p.clump[std::size_t(pair.i)];
                if (a < 0 || a != p.clump[std::size_t(pair.j)]) clump_pairs_.push_back(pair);
            }
        }
        reference_ = p.position; // same size after the first build: no allocation
        mobile_.clear();
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!p.fixed[i]) mobile_.push_back(i);
        build_wall_pairs();
        std::fill(wall_travel_.begin(), wall_travel_.end(), 0.0);
        ++builds_;
    }

    /// List (i, w) when particle i is within the skin of wall w; the filter is widened by
    /// 1e-9 r, far above the round-off of the wall's distance.
    void build_wall_pairs() {
        const auto& p = scene_.particles;
        const double skin = broad_.options().skin;
        wall_pairs_.clear();
        if (scene_.walls.empty()) return;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.fixed[i]) continue;
            for (std::size_t w = 0; w < scene_.walls.size(); ++w) {
                const double gap = scene_.walls[w]->distance(p.position[i]) - p.radius[i];
                if (!(gap > skin + 1e-9 * p.radius[i])) wall_pairs_.emplace_back(int(i), int(w));
            }
        }
    }

    void compute_forces() {
        auto& p = scene_.particles;
        for (auto& f : p.force)
            f.setZero();
        if constexpr (Model::needs_spin)
            for (auto& t : p.torque)
                t = zero_spin<D>();
        update_pair_list();
        std::swap(previous_, contacts_);
        contacts_.clear();
        ended_.clear();
        cursor_ = 0;
        const std::size_t n = p.size();
        const auto& pairs = has_clumps_ ? clump_pairs_ : broad_.pairs();
        std::size_t k = 0, kw = 0;
        for (std::size_t i = 0; i < n; ++i) {
            // The listed walls of i, in wall order; each wall's features in its own order.
            for (; kw < wall_pairs_.size() && std::size_t(wall_pairs_[kw].first) == i; ++kw) {
                const int w = wall_pairs_[kw].second;
                touched_.clear();
                scene_.walls[std::size_t(w)]->touch(p.position[i], p.radius[i], touched_);
                for (const auto& t : touched_)
                    add_contact(int(i), w, t.feature, PartnerKind::wall, t.geometry);
            }
            // The listed pairs (i, j), j > i, in order; fixed-fixed pairs are never listed.
            for (; k < pairs.size() && std::size_t(pairs[k].i) == i; ++k) {
                const std::size_t j = std::size_t(pairs[k].j);
                // Most listed pairs do not touch: rejected on the squared distance, without
                // the square root and the contact point. The margin (8 ulps of the squared
                // reach) keeps every pair the exact test below would accept, so the contacts
                // are the same, bit for bit.
                const double reach = p.radius[i] + p.radius[j];
                if ((p.position[i] - p.position[j]).squaredNorm() >
                    reach * reach * (1.0 + 8.0 * std::numeric_limits<double>::epsilon()))
                    continue;
                const auto g = geometry::sphere_sphere<D>(p.position[i], p.radius[i], p.position[j],
                                                          p.radius[j]);
                if (g.overlap > 0.0) add_contact(int(i), int(j), 0, PartnerKind::particle, g);
            }
        }
        for (; cursor_ < previous_.size(); ++cursor_)
            ended_.push_back(previous_[cursor_]);
    }

    void add_contact(int i, int partner, int feature, PartnerKind kind,
                     const geometry::ContactGeometry<D>& g) {
        auto& p = scene_.particles;
        const auto si = std::size_t(i), sj = std::size_t(partner);
        contact_type c;
        c.particle = i;
        c.partner = partner;
        c.feature = feature;
        c.kind = kind;
        c.overlap = g.overlap;
        c.normal = g.normal;
        // 2. The predecessor: carry parameters and history, or open the contact.
        while (cursor_ < previous_.size() && contact_before(previous_[cursor_], c))
            ended_.push_back(previous_[cursor_++]);
        bool opened = false;
        if (cursor_ < previous_.size() && !contact_before(c, previous_[cursor_])) {
            const contact_type& before = previous_[cursor_++];
            c.pair = before.pair;
            c.history = before.history;
            c.steps_in_contact = before.steps_in_contact + 1;
            c.dashpot_power = before.dashpot_power;
            c.wall_power = before.wall_power;
            c.friction_ledger = before.friction_ledger;
        } else {
            c.pair = model_.prepare(material_pair(c));
            c.steps_in_contact = 1;
            opened = true;
        }
        // 3. Kinematics and evaluation.
        ContactKinematics<D> kin;
        kin.overlap = g.overlap;
        kin.normal = g.normal;
        kin.point = g.point;
        kin.dt = options_.dt;
        kin.energy = options_.track_energy;
        kin.branch_length = p.radius[si] - 0.5 * g.overlap;
        Vec<D> v_partner = kind == PartnerKind::particle
                               ? p.velocity[sj]
                               : scene_.walls[sj]->contact_velocity(g.point, feature);
        Vec<D> v_particle = p.velocity[si];
        if constexpr (Model::needs_spin) {
            // Branch vectors from each centre to the contact point (on the line of centres).
            v_particle +=
                spin_cross<D>(p.angular_velocity[si], Vec<D>(-kin.branch_length * g.normal));
            kin.relative_spin = p.angular_velocity[si];
            if (kind == PartnerKind::particle) {
                kin.partner_branch = p.radius[sj] - 0.5 * g.overlap;
                v_partner +=
                    spin_cross<D>(p.angular_velocity[sj], Vec<D>(kin.partner_branch * g.normal));
                kin.relative_spin -= p.angular_velocity[sj];
            }
        }
        kin.relative_velocity = v_particle - v_partner;
        // The overlap grows when particle i moves against the normal relative to its partner.
        kin.overlap_rate = -kin.relative_velocity.dot(g.normal);
        c.overlap_rate = kin.overlap_rate;
        auto out = model_.evaluate(kin, c.pair, c.history);
        c.force = out.normal;
        c.tangential = out.tangential;
        c.rolling = out.rolling;
        check_contact(c, opened);
        // Forces and torques on both bodies (from the local copies: the record's fields
        // would be re-read after every store into the particle arrays, which may alias).
        const Vec<D> fn = out.normal.total * g.normal;
        p.force[si] += fn;
        if (kind == PartnerKind::particle) p.force[sj] -= fn;
        if constexpr (Model::frictional) {
            const Vec<D> ft = out.tangential.force;
            p.force[si] += ft;
            p.torque[si] += moment_of<D>(Vec<D>(-kin.branch_length * g.normal), ft);
            if (kind == PartnerKind::particle) {
                p.force[sj] -= ft;
                p.torque[sj] += moment_of<D>(Vec<D>(kin.partner_branch * g.normal), Vec<D>(-ft));
            }
        }
        if constexpr (Model::rolling_type::active) {
            const auto torque = out.rolling.torque;
            p.torque[si] += torque;
            if (kind == PartnerKind::particle) p.torque[sj] -= torque;
        }
        contacts_.push_back(c);
    }

    MaterialPair material_pair(const contact_type& c) const {
        const auto& p = scene_.particles;
        const auto si = std::size_t(c.particle), sj = std::size_t(c.partner);
        const Material& a = scene_.materials[std::size_t(p.material[si])];
        if (c.kind == PartnerKind::wall)
            return MaterialPair{a,
                                scene_.materials[std::size_t(scene_.walls[sj]->material)],
                                p.radius[si],
                                rigid,
                                p.mass[si],
                                rigid,
                                p.inertia[si],
                                rigid};
        return MaterialPair{a,
                            scene_.materials[std::size_t(p.material[sj])],
                            p.radius[si],
                            p.radius[sj],
                            p.fixed[si] ? rigid : p.mass[si],
                            p.fixed[sj] ? rigid : p.mass[sj],
                            p.fixed[si] ? rigid : p.inertia[si],
                            p.fixed[sj] ? rigid : p.inertia[sj]};
    }

    /// The mass the normal spring's stability check uses [kg]: the pair's effective mass, a
    /// member of a free clump counted at M I/(I + M d^2) (Clumps::normal_factor), the least
    /// mass its clump can present along a normal through the member's centre.
    double normal_stability_mass(const contact_type& c) const {
        if (!has_clumps_) return c.pair.effective_mass;
        const auto& p = scene_.particles;
        const auto& clumps = scene_.clumps;
        const auto mass = [&](std::size_t i) {
            if (p.fixed[i]) return rigid;
            const int k = p.clump[i];
            if (k < 0) return p.mass[i];
            return p.mass[i] * clumps.normal_factor[std::size_t(k)];
        };
        const double a = mass(std::size_t(c.particle));
        const double b = c.kind == PartnerKind::particle ? mass(std::size_t(c.partner)) : rigid;
        return effective_mass(a, b);
    }

    /// The checks of every contact evaluation: the springs' stability (stability_guard) and
    /// the blow-up (overlap beyond max_overlap_fraction of the smaller radius, a non-finite
    /// force). The tests are inline; what builds the message is out of line (cold). A model
    /// whose stiffnesses and dashpot coefficients are fixed when the contact opens
    /// (Model::fixed_stiffness) is stable for the contact's life if it is at the opening step
    /// (dt, the pair's masses and the clumps' factors do not change during a run), so its
    /// stability is checked then only: the same step throws, with the same message.
    void check_contact(const contact_type& c, bool opened) const {
        const auto& p = scene_.particles;
        bool unstable = false;
        if (options_.stability_guard && (opened || !Model::fixed_stiffness)) {
            unstable = !step_is_stable(c.force.tangent_stiffness, c.force.damping_coefficient,
                                       normal_stability_mass(c), options_.dt);
            if constexpr (Model::frictional)
                unstable =
                    unstable ||
                    !step_is_stable(c.tangential.stiffness, c.tangential.damping_coefficient,
                                    tangential_factor(c) * c.pair.effective_mass, options_.dt);
            if constexpr (Model::rolling_type::active)
                unstable =
                    unstable || (c.rolling.stiffness > 0.0 &&
                                 !step_is_stable(c.rolling.stiffness, c.rolling.damping_coefficient,
                                                 rolling_inertia(c), options_.dt));
        }
        double r = p.radius[std::size_t(c.particle)];
        if (c.kind == PartnerKind::particle) r = std::min(r, p.radius[std::size_t(c.partner)]);
        if (unstable || c.overlap > options_.max_overlap_fraction * r ||
            !std::isfinite(c.force.total))
            report_bad_contact(c);
    }

    /// Throws the InstabilityError check_contact found for c, with the step, the contact and
    /// its stable step.
    [[gnu::cold, gnu::noinline]] void report_bad_contact(const contact_type& c) const {
        const auto& p = scene_.particles;
        const double m_c = normal_stability_mass(c);
        if (options_.stability_guard &&
            !step_is_stable(c.force.tangent_stiffness, c.force.damping_coefficient, m_c,
                            options_.dt)) {
            const double stable =
                critical_time_step(c.force.tangent_stiffness, c.force.damping_coefficient, m_c);
            std::ostringstream msg;
            msg << "unstable step: dt = " << options_.dt << " s exceeds the stable limit " << stable
                << " s of contact " << describe(c) << " at step " << step_ << " (overlap "
                << c.overlap << " m, tangent stiffness " << c.force.tangent_stiffness << " N/m)";
            throw InstabilityError(msg.str(), step_, c.particle, partner_id(c), stable);
        }
        if constexpr (Model::frictional) {
            const double m_t = tangential_factor(c) * c.pair.effective_mass;
            const double eta_t = c.tangential.damping_coefficient;
            if (options_.stability_guard &&
                !step_is_stable(c.tangential.stiffness, eta_t, m_t, options_.dt)) {
                const double stable = critical_time_step(c.tangential.stiffness, eta_t, m_t);
                std::ostringstream msg;
                msg << "unstable step: dt = " << options_.dt << " s exceeds the stable limit "
                    << stable << " s of the shear spring of contact " << describe(c) << " at step "
                    << step_ << " (shear stiffness " << c.tangential.stiffness << " N/m)";
                throw InstabilityError(msg.str(), step_, c.particle, partner_id(c), stable);
            }
        }
        if constexpr (Model::rolling_type::active) {
            const double inertia = rolling_inertia(c);
            if (options_.stability_guard && c.rolling.stiffness > 0.0 &&
                !step_is_stable(c.rolling.stiffness, c.rolling.damping_coefficient, inertia,
                                options_.dt)) {
                const double stable =
                    critical_time_step(c.rolling.stiffness, c.rolling.damping_coefficient, inertia);
                std::ostringstream msg;
                msg << "unstable step: dt = " << options_.dt << " s exceeds the stable limit "
                    << stable << " s of the rolling spring of contact " << describe(c)
                    << " at step " << step_ << " (rolling stiffness " << c.rolling.stiffness
                    << " N m/rad)";
                throw InstabilityError(msg.str(), step_, c.particle, partner_id(c), stable);
            }
        }
        double r = p.radius[std::size_t(c.particle)];
        if (c.kind == PartnerKind::particle) r = std::min(r, p.radius[std::size_t(c.partner)]);
        if (c.overlap > options_.max_overlap_fraction * r || !std::isfinite(c.force.total)) {
            std::ostringstream msg;
            const double stable =
                critical_time_step(c.force.tangent_stiffness, c.force.damping_coefficient, m_c);
            msg << "blow-up: overlap " << c.overlap << " m of contact " << describe(c)
                << " exceeds " << options_.max_overlap_fraction << " of the smaller radius at step "
                << step_ << " (dt = " << options_.dt << " s; stable step of this contact " << stable
                << " s)";
            throw InstabilityError(msg.str(), step_, c.particle, partner_id(c), stable);
        }
    }

    /// The inertia the rolling spring's stability check uses: the relative rotation of the
    /// two bodies about their own centres, 1/(1/I_i + 1/I_j) (a wall or fixed partner
    /// infinite). Rolling about the contact point has the larger inertia I + m r^2, so this is
    /// the conservative choice [kg m^2].
    double rolling_inertia(const contact_type& c) const {
        const auto& p = scene_.particles;
        const auto si = std::size_t(c.particle), sj = std::size_t(c.partner);
        const double i_a = p.fixed[si] ? rigid : p.inertia[si];
        const double i_b = c.kind == PartnerKind::wall || p.fixed[sj] ? rigid : p.inertia[sj];
        return effective_mass(i_a, i_b);
    }

    /// The ledger at level n (after the kick, so v^n = (v^{n-1/2} + v^{n+1/2})/2 is known):
    /// stored energies of the contacts, and each contact's dissipated and boundary work of
    /// the step by the trapezoidal rule between levels n-1 and n (a contact that ended adds
    /// its closing half); the totals are the sums of these increments.
    void update_ledger(double kinetic, double rotational, double potential) {
        const double half_dt = 0.5 * options_.dt;
        const bool accumulate = step_ > 0;
        const auto& p = scene_.particles;
        double strain = 0.0, tangential_strain = 0.0, dashpot = 0.0, boundary = 0.0, slip = 0.0;
        double rolling = 0.0, rolling_strain = 0.0;
        work_.resize(contacts_.size());
        ended_work_.resize(ended_.size());
        for (std::size_t k = 0; k < contacts_.size(); ++k) {
            auto& c = contacts_[k];
            const auto si = std::size_t(c.particle);
            strain += model_.normal_strain_energy(c.pair, c.overlap);
            // Overlap rate at the integer level, from the averaged velocities.
            const Vec<D> vi = mid_velocity(si);
            const Vec<D> vj = c.kind == PartnerKind::particle
                                  ? mid_velocity(std::size_t(c.partner))
                                  : scene_.walls[std::size_t(c.partner)]->contact_velocity(
                                        c.point(p.position[si], p.radius[si]), c.feature);
            const double dashpot_power = c.force.dashpot * (-(vi - vj).dot(c.normal));
            double wall_power = 0.0;
            if (c.kind == PartnerKind::wall) wall_power = c.force.total * c.normal.dot(vj);
            if constexpr (Model::frictional)
                if (c.kind == PartnerKind::wall) wall_power += c.tangential.force.dot(vj);
            ContactWork& w = work_[k];
            w.dashpot = accumulate ? half_dt * (c.dashpot_power + dashpot_power) : 0.0;
            w.boundary = accumulate ? half_dt * (c.wall_power + wall_power) : 0.0;
            dashpot += w.dashpot;
            boundary += w.boundary;
            c.dashpot_power = dashpot_power;
            c.wall_power = wall_power;
            if constexpr (Model::frictional) {
                // Power the pair loses to the tangential force: -F_t . (relative velocity of
                // the contact point at level n, spins included).
                const double arm_i = p.radius[si] - 0.5 * c.overlap;
                Vec<D> u = vi + spin_cross<D>(mid_spin(si), Vec<D>(-arm_i * c.normal)) - vj;
                if (c.kind == PartnerKind::particle) {
                    const auto sj = std::size_t(c.partner);
                    const double arm_j = p.radius[sj] - 0.5 * c.overlap;
                    u -= spin_cross<D>(mid_spin(sj), Vec<D>(arm_j * c.normal));
                }
                w.slip = dissipated(-c.tangential.force.dot(u), c.tangential.strain_energy,
                                    accumulate, c.friction_ledger.power, c.friction_ledger.strain);
                slip += w.slip;
                tangential_strain += c.tangential.strain_energy;
            }
            if constexpr (Model::rolling_type::active) {
                // Power the pair loses to the rolling torque: -M . (omega_i - omega_j) at level n.
                Spin<D> relative = mid_spin(si);
                if (c.kind == PartnerKind::particle) relative -= mid_spin(std::size_t(c.partner));
                const double power = -spin_dot<D>(c.rolling.torque, relative);
                w.rolling =
                    dissipated(power, c.rolling.strain_energy, accumulate,
                               c.friction_ledger.rolling_power, c.friction_ledger.rolling_strain);
                rolling += w.rolling;
                rolling_strain += c.rolling.strain_energy;
            }
        }
        for (std::size_t k = 0; k < ended_.size(); ++k) {
            ContactWork& w = ended_work_[k];
            w.dashpot = accumulate ? half_dt * ended_[k].dashpot_power : 0.0;
            w.boundary = accumulate ? half_dt * ended_[k].wall_power : 0.0;
            dashpot += w.dashpot;
            boundary += w.boundary;
            if constexpr (Model::frictional) {
                // The closing half of the trapezoid, and the spring's energy, which leaves
                // with the contact.
                const auto& f = ended_[k].friction_ledger;
                w.slip = accumulate ? half_dt * f.power + f.strain : 0.0;
                slip += w.slip;
            }
            if constexpr (Model::rolling_type::active) {
                const auto& f = ended_[k].friction_ledger;
                w.rolling = accumulate ? half_dt * f.rolling_power + f.rolling_strain : 0.0;
                rolling += w.rolling;
            }
        }
        ledger_.dashpot += dashpot;
        ledger_.boundary_work += boundary;
        ledger_.slip += slip;
        ledger_.rolling += rolling;
        ledger_.rolling_strain = rolling_strain;
        ledger_.kinetic = kinetic;
        ledger_.rotational = rotational;
        ledger_.potential = potential;
        ledger_.strain = strain;
        ledger_.tangential_strain = tangential_strain;
    }

    /// A spring-and-dissipator's dissipation over the step: the trapezoid of the power it takes
    /// from the pair between the last level and this one, less the change of its spring's
    /// energy [J] (0 at the first level, `accumulate` false); this level's power [W] and energy
    /// [J] replace the last ones.
    double dissipated(double power, double strain, bool accumulate, double& last_power,
                      double& last_strain) const {
        const double increment =
            accumulate ? 0.5 * options_.dt * (last_power + power) - (strain - last_strain) : 0.0;
        last_power = power;
        last_strain = strain;
        return increment;
    }

    /// omega^n = (omega^{n-1/2} + omega^{n+1/2})/2, valid inside update_ledger.
    Spin<D> mid_spin(std::size_t i) const {
        const auto& p = scene_.particles;
        if (p.fixed[i]) return p.angular_velocity[i];
        if (has_clumps_ && p.clump[i] >= 0) return level_spin_[i];
        return p.angular_velocity[i] - 0.5 * options_.dt * p.torque[i] / p.inertia[i];
    }

    /// v^n = (v^{n-1/2} + v^{n+1/2})/2, valid inside update_ledger (after the kick).
    Vec<D> mid_velocity(std::size_t i) const {
        const auto& p = scene_.particles;
        if (p.fixed[i]) return p.velocity[i];
        if (has_clumps_ && p.clump[i] >= 0) return level_velocity_[i];
        return p.velocity[i] - 0.5 * options_.dt * (p.force[i] / p.mass[i] + scene_.gravity);
    }

    void move_walls() {
        for (std::size_t w = 0; w < scene_.walls.size(); ++w)
            wall_travel_[w] += scene_.walls[w]->advance(options_.dt);
    }

    long partner_id(const contact_type& c) const {
        if (c.kind == PartnerKind::particle) return c.partner;
        return long(scene_.particles.size()) + c.partner;
    }

    std::string describe(const contact_type& c) const {
        if (c.kind == PartnerKind::particle)
            return "(particle " + std::to_string(c.particle) + ", particle " +
                   std::to_string(c.partner) + ")";
        return "(particle " + std::to_string(c.particle) + ", " +
               scene_.walls[std::size_t(c.partner)]->kind() + " " + std::to_string(c.partner) + ")";
    }

    std::string stable_step_note() const {
        std::ostringstream s;
        s << " (dt = " << options_.dt << " s; stable step of the current contacts "
          << largest_stable_step() << " s)";
        return s.str();
    }

    Scene<D>& scene_;
    Model model_;
    SolverOptions options_;
    ContactList<D, Model> contacts_, previous_, ended_; ///< this step's, the last step's, ended
    std::vector<ContactWork> work_, ended_work_;        ///< energy increments (track_energy)
    std::size_t cursor_ = 0;                            ///< merge position in previous_
    std::vector<WallContact<D>> touched_;               ///< scratch of one wall's contacts
    geometry::BroadPhase<D> broad_;
    std::vector<std::pair<int, int>> wall_pairs_;
    std::vector<double> wall_travel_; ///< how far each wall moved since the last build [m]
    std::vector<Vec<D>> reference_;   ///< positions at the last pair-list build [m]
    /// The particles that move (not fixed), in index order, listed at each pair-list build: the
    /// integration and the skin test visit only these (a scene of fixed base discs and one
    /// moving disc steps one particle, not all). `fixed` is read at the builds.
    std::vector<std::size_t> mobile_;
    long builds_ = 0;
    EnergyLedger ledger_;
    std::vector<Vec<D>> body_damping_;         ///< body damping force of the step [N]
    std::vector<Spin<D>> body_damping_torque_; ///< its torque (local damping) [N m]
    std::vector<double> body_power_;           ///< its power at the last level [W]
    long step_ = 0;
    bool has_clumps_ = false;
    std::vector<geometry::CandidatePair> clump_pairs_; ///< the pair list less same-clump pairs
    std::vector<Vec<D>> level_velocity_; ///< members' v^n (clumps, track_energy) [m/s]
    std::vector<Spin<D>> level_spin_;    ///< members' omega^n [rad/s]
};

} // namespace demefg::dem
