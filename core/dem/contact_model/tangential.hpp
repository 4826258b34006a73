// Tangential sub-models (LAMMPS pair granular names: `none`, `linear_history`,
// `mindlin/force`): the force the partner exerts on the particle in the tangent plane of the
// contact, from the history the sub-model keeps (carried from step to step while the contact
// lasts and handed to the sub-model before it evaluates), the tangential relative velocity,
// the normal force N (its Coulomb limit mu N) and the normal dashpot's coefficient eta_n (the
// tangential dashpot is a multiple of it).
//
// The tangential dashpot (LAMMPS `tangential linear_history kt xgammat mu` and `mindlin/force
// kt xgammat mu`; src/GRANULAR/gran_sub_mod_tangential.cpp, calculate_forces of the
// LinearHistory and Mindlin sub-models): eta_t = xgammat eta_n, eta_n the damping sub-model's
// coefficient (LAMMPS's damp_prefactor), and the force of a step is
//   F = S - eta_t v_t,   S the elastic force of the history after this step's increment.
// When |F| > mu N, F is scaled onto the cap and the history is reset so that the capped force
// is again S - eta_t v_t: S = F + eta_t v_t. The spring thus holds what the dashpot does not
// carry, and may be non-zero on a zero cap (S = eta_t v_t at N = 0). (LAMMPS also zeroes F
// when the stored history is exactly zero on the cap; that corner is not reproduced.) With
// xgammat = 0, or a damping sub-model `none`, the dashpot is skipped: the force is bit-for-bit
// the dashpot-free one.
//
// Energy. strain_energy is |S|^2/(2 k_t); slip_work is the slider's estimate for one step
// (exact for the dashpot-free Jenkins element, below). The solver's ledger term `slip` takes
// the trapezoid of the tangential force's power less the spring's energy change, so it holds
// everything the tangential force dissipates: the slider and the tangential dashpot.
#pragma once

#include "dem/contact_model/kinematics.hpp"
#include "dem/contact_model/normal.hpp"
#include "dem/contact_model/null_sub_model.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/material.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace demefg::dem::tangential {

/// What a tangential sub-model returns for one contact and step.
template <int D> struct TangentialForce {
    Vec<D> force = Vec<D>::Zero();    ///< on the particle, in the tangent plane [N]
    double stiffness = 0.0;           ///< k_t, for the stability check [N/m]
    double damping_coefficient = 0.0; ///< eta_t of the tangential dashpot [N s/m]
    double strain_energy = 0.0;       ///< stored in the shear spring after this step [J]
    double slip_work = 0.0;           ///< dissipated by the slider in this step (>= 0) [J]
    bool sliding = false;             ///< the Coulomb limit holds the force this step
};

/// Frictionless (the null object): no history, no force, nothing evaluated.
struct None : NullSubModel {};

/// A stored tangential vector (elongation or force) rotated into the current tangent plane of
/// the unit normal n, its length kept (v - (v.n) n rescaled to |v|): a rigidly rotating pair
/// keeps its force, rotated.
template <int D> void rotate_into_tangent_plane(Vec<D>& stored, const Vec<D>& n) {
    const double length2 = stored.squaredNorm();
    if (length2 > 0.0) {
        Vec<D> projected = stored - stored.dot(n) * n;
        const double projected2 = projected.squaredNorm();
        stored = projected2 > 0.0 ? Vec<D>(projected * std::sqrt(length2 / projected2))
                                  : Vec<D>(Vec<D>::Zero());
    }
}

/// v_t: the tangential part of the relative velocity at the contact point [m/s].
template <int D> Vec<D> tangential_velocity(const ContactKinematics<D>& k) {
    return k.relative_velocity - k.relative_velocity.dot(k.normal) * k.normal;
}

/// The tangential dashpot's xgammat of a pair (the mean), refused when negative.
inline double tangential_damping_ratio(const char* model, const MaterialPair& m) {
    const double ratio = mean_parameter(m.a.tangential_damping, m.b.tangential_damping);
    require_pair_parameter(model, "tangential_damping", ratio, 0.0, true);
    return ratio;
}

/// One step's force from the elastic force S after the step's increment, the dashpot eta_t
/// [N s/m] on v_t, the current k_t [N/m] and the cap mu N [N] (the rule in the header comment).
/// On the cap S is reset (S = F + eta_t v_t; without a dashpot, S = F). The slider's work:
/// without a dashpot cap (|S_trial| - cap)/k_t, the Jenkins element driven along the step's
/// displacement (exact for any increment); with one, cap |S_trial - S|/k_t. Without `energy`
/// those two stay 0 (the force and the reset are the same, bit for bit).
template <int D>
TangentialForce<D> capped_force(Vec<D>& spring_force, const Vec<D>& v_t, double eta,
                                double stiffness, double cap, bool energy) {
    TangentialForce<D> out;
    out.stiffness = stiffness;
    out.damping_coefficient = eta;
    const bool dashpot = eta > 0.0;
    out.force = spring_force;
    if (dashpot) out.force -= eta * v_t;
    const double trial2 = out.force.squaredNorm();
    if (trial2 > cap * cap) {
        const double trial = std::sqrt(trial2);
        out.force *= cap / trial;
        out.sliding = true;
        if (dashpot) {
            const Vec<D> reset = out.force + eta * v_t;
            if (energy) out.slip_work = cap * (spring_force - reset).norm() / stiffness;
            spring_force = reset;
            if (energy) out.strain_energy = 0.5 * spring_force.squaredNorm() / stiffness;
        } else {
            spring_force = out.force;
            if (energy) {
                out.strain_energy = 0.5 * cap * cap / stiffness;
                out.slip_work = cap * (trial - cap) / stiffness;
            }
        }
    } else if (energy) {
        out.strain_energy = 0.5 * (dashpot ? spring_force.squaredNorm() : trial2) / stiffness;
    }
    return out;
}

/// The incremental linear shear spring with a Coulomb slider (Cundall & Strack 1979; thesis
/// eq. 2.3-2.4; LAMMPS `linear_history`), with LAMMPS's optional tangential dashpot. Each step:
///   1. the stored spring u is rotated into the current tangent plane (rotate_into_tangent_plane);
///   2. u += v_t dt, v_t the tangential relative velocity at the contact point (with the
///      lagged velocities of the leapfrog, v_t dt is exactly the tangential displacement of
///      the last step);
///   3. the trial force -k_t u - eta_t v_t is capped at mu N (N = max(F_n, 0)); when capped, u
///      is reset to -(F + eta_t v_t)/k_t (capped_force). Without a dashpot the slip of the step
///      is |u_trial| - |u| (the displacement beyond the cap, exactly, whatever the step) and
///      its work mu N times that slip: a cyclic shear loop dissipates 4 mu N (A - mu N/k_t)
///      per cycle to round-off for any increment size.
/// k_t is the series shear stiffness of the two bodies [N/m]; mu the smaller friction;
/// xgammat the mean tangential_damping.
struct LinearHistory {
    static constexpr const char* name = "linear_history";
    static constexpr bool active = true;
    struct Pair {
        double stiffness = 0.0;     ///< k_t [N/m]
        double friction = 0.0;      ///< mu [-]
        double dashpot_ratio = 0.0; ///< xgammat [-]: eta_t = xgammat eta_n
    };
    template <int D> struct History {
        Vec<D> spring = Vec<D>::Zero(); ///< elastic tangential displacement u [m]
    };
    template <int D> using Output = TangentialForce<D>;

    Pair prepare(const MaterialPair& m) const {
        Pair p{series_stiffness(m.a.shear_stiffness, m.b.shear_stiffness),
               std::min(m.a.friction, m.b.friction), tangential_damping_ratio(name, m)};
        require_pair_parameter(name, "shear_stiffness", p.stiffness, 0.0, false);
        require_pair_parameter(name, "friction", p.friction, 0.0, true);
        return p;
    }

    /// k: the contact's kinematics; normal: the normal part after the tension clamp (its
    /// total is F_n, its damping_coefficient eta_n).
    template <int D>
    static TangentialForce<D> evaluate(const Pair& p, const ContactKinematics<D>& k,
                                       const NormalForce& normal, History<D>& h) {
        rotate_into_tangent_plane<D>(h.spring, k.normal);
        const Vec<D> v_t = tangential_velocity(k);
        h.spring += k.dt * v_t;
        Vec<D> spring_force = -p.stiffness * h.spring;
        const double cap = p.friction * std::max(normal.total, 0.0);
        const auto out =
            capped_force<D>(spring_force, v_t, p.dashpot_ratio * normal.damping_coefficient,
                            p.stiffness, cap, k.energy);
        if (out.sliding) h.spring = -spring_force / p.stiffness;
        return out;
    }
};

/// Mindlin's tangent stiffness used incrementally on the force, with a Coulomb slider (LAMMPS
/// `mindlin/force`; PFC's Hertz-Mindlin shear law; the oracle oracles/contact/
/// oblique_contact_ode.hpp's `mindlin`). The history is the elastic tangential force S [N]:
///   1. S is rotated into the current tangent plane, its length kept;
///   2. S += -k_t v_t dt with k_t = 8 G* a, a = sqrt(R* delta) at this step's overlap, i.e.
///      k_t = k_M delta^{1/2}, k_M = mindlin_stiffness_pfc(G, nu, R~) (the mixing and what
///      G*, R* are for two bodies and against a wall: dem/material.hpp);
///   3. the trial force S - eta_t v_t is capped at mu N, and S reset on the cap, as for
///      linear_history (capped_force, with the current k_t).
/// When the overlap changes the stored force is kept, not rescaled: the force form is
/// incremental (dS = -k_t(delta) v_t dt), so S^2/(2 k_t) changes with k_t at fixed S and the
/// spring is not conservative (the ledger sees this as `slip`, as the oracle's W_k). This is
/// LAMMPS's `mindlin/force`, not `mindlin_rescale/force`, which scales the stored force by
/// a(t)/a(t - dt) while the contact radius shrinks; nor `mindlin`, which stores the
/// elongation and takes S = -k_t(delta) xi (elastic in xi, its force jumping with k_t).
/// At fixed overlap k_t is constant and the law is linear_history's with stiffness k_t.
struct MindlinForce {
    static constexpr const char* name = "mindlin/force";
    static constexpr bool active = true;
    struct Pair {
        double stiffness_coefficient = 0.0; ///< k_M [N/m^1.5]: k_t = k_M delta^{1/2}
        double friction = 0.0;              ///< mu [-]
        double dashpot_ratio = 0.0;         ///< xgammat [-]: eta_t = xgammat eta_n
    };
    template <int D> struct History {
        Vec<D> spring_force = Vec<D>::Zero(); ///< elastic tangential force S [N]
    };
    template <int D> using Output = TangentialForce<D>;

    Pair prepare(const MaterialPair& m) const {
        const auto e = mix_elastic_constants(m.a, m.b);
        require_pair_parameter(name, "shear_modulus", e.shear_modulus, 0.0, false);
        if (!(e.poisson_ratio > -1.0 && e.poisson_ratio <= 0.5))
            throw MaterialError(std::string(name) +
                                ": poisson_ratio = " + material_value_text(e.poisson_ratio) +
                                " of the contact is outside (-1, 0.5]");
        Pair p{mindlin_stiffness_pfc(e.shear_modulus, e.poisson_ratio,
                                     hertz_radius_pfc(m.radius_a, m.radius_b)),
               std::min(m.a.friction, m.b.friction), tangential_damping_ratio(name, m)};
        require_pair_parameter(name, "Mindlin stiffness k_M", p.stiffness_coefficient, 0.0, false);
        require_pair_parameter(name, "friction", p.friction, 0.0, true);
        return p;
    }

    /// k_t = k_M delta^{1/2} at the overlap [N/m].
    static double stiffness(const Pair& p, double overlap) {
        return p.stiffness_coefficient * std::sqrt(overlap);
    }

    /// k: the contact's kinematics (overlap delta > 0); normal: the normal part after the
    /// tension clamp (F_n and eta_n).
    template <int D>
    static TangentialForce<D> evaluate(const Pair& p, const ContactKinematics<D>& k,
                                       const NormalForce& normal, History<D>& h) {
        rotate_into_tangent_plane<D>(h.spring_force, k.normal);
        const Vec<D> v_t = tangential_velocity(k);
        const double k_t = stiffness(p, k.overlap);
        h.spring_force -= (k_t * k.dt) * v_t;
        const double cap = p.friction * std::max(normal.total, 0.0);
        return capped_force<D>(h.spring_force, v_t, p.dashpot_ratio * normal.damping_coefficient,
                               k_t, cap, k.energy);
    }
};

} // namespace demefg::dem::tangential
