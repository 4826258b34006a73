// Tangential sub-models (LAMMPS pair granular names: `none`, `linear_history`): the force
// the partner exerts on the particle in the tangent plane of the contact, from the
// history the sub-model keeps (carried from step to step while the contact lasts and
// handed to the sub-model before it evaluates), the tangential relative velocity and the
// Coulomb limit mu N of the normal force N.
#pragma once

#include "dem/contact_model/kinematics.hpp"
#include "dem/contact_model/null_sub_model.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/material.hpp"

#include <algorithm>
#include <cmath>

namespace demefg::dem::tangential {

/// What a tangential sub-model returns for one contact and step.
template <int D> struct TangentialForce {
    Vec<D> force = Vec<D>::Zero(); ///< on the particle, in the tangent plane [N]
    double stiffness = 0.0;        ///< k_t, for the stability check [N/m]
    double strain_energy = 0.0;    ///< stored in the shear spring after this step [J]
    double slip_work = 0.0;        ///< dissipated by the slider in this step (>= 0) [J]
    bool sliding = false;          ///< the Coulomb limit holds the force this step
};

/// Frictionless (the null object): no history, no force, nothing evaluated.
struct None : NullSubModel {};

/// The incremental linear shear spring with a Coulomb slider (Cundall & Strack 1979; thesis
/// eq. 2.3-2.4; LAMMPS `linear_history` without its tangential dashpot). Each step:
///   1. the stored spring u is rotated into the current tangent plane, its length kept
///      (u - (u.n) n rescaled to |u|: a rigidly rotating pair keeps its force, rotated);
///   2. u += v_t dt, v_t the tangential relative velocity at the contact point (with the
///      lagged velocities of the leapfrog, v_t dt is exactly the tangential displacement of
///      the last step);
///   3. the trial force -k_t u is capped at mu N (N = max(F_n, 0)); when capped, u is reset
///      to the capped force's spring, -F/k_t. The slip of the step is |u_trial| - |u| (the
///      displacement beyond the cap, exactly, whatever the step) and its work mu N times that
///      slip: the dissipation of the elastic-perfectly-plastic (Jenkins) element driven along
///      the step's displacement path, so a cyclic shear loop dissipates 4 mu N (A - mu N/k_t)
///      per cycle to round-off for any increment size.
/// k_t is the series shear stiffness of the two bodies [N/m]; mu the smaller friction.
struct LinearHistory {
    static constexpr const char* name = "linear_history";
    static constexpr bool active = true;
    struct Pair {
        double stiffness = 0.0; ///< k_t [N/m]
        double friction = 0.0;  ///< mu [-]
    };
    template <int D> struct History {
        Vec<D> spring = Vec<D>::Zero(); ///< elastic tangential displacement u [m]
    };
    template <int D> using Output = TangentialForce<D>;

    Pair prepare(const MaterialPair& m) const {
        Pair p{series_stiffness(m.a.shear_stiffness, m.b.shear_stiffness),
               std::min(m.a.friction, m.b.friction)};
        require_pair_parameter(name, "shear_stiffness", p.stiffness, 0.0, false);
        require_pair_parameter(name, "friction", p.friction, 0.0, true);
        return p;
    }

    /// k: the contact's kinematics; normal_force: F_n after the tension clamp [N].
    template <int D>
    static TangentialForce<D> evaluate(const Pair& p, const ContactKinematics<D>& k,
                                       double normal_force, History<D>& h) {
        const Vec<D>& n = k.normal;
        // 1. Into the current tangent plane, length kept.
        const double length2 = h.spring.squaredNorm();
        if (length2 > 0.0) {
            Vec<D> projected = h.spring - h.spring.dot(n) * n;
            const double projected2 = projected.squaredNorm();
            h.spring = projected2 > 0.0 ? Vec<D>(projected * std::sqrt(length2 / projected2))
                                        : Vec<D>(Vec<D>::Zero());
        }
        // 2. The tangential displacement of the step.
        const Vec<D> v_t = k.relative_velocity - k.relative_velocity.dot(n) * n;
        h.spring += k.dt * v_t;
        // 3. Trial force and the Coulomb cap.
        TangentialForce<D> out;
        out.stiffness = p.stiffness;
        out.force = -p.stiffness * h.spring;
        const double cap = p.friction * std::max(normal_force, 0.0);
        const double trial2 = out.force.squaredNorm();
        if (trial2 > cap * cap) {
            const double trial = std::sqrt(trial2);
            out.force *= cap / trial;
            h.spring = -out.force / p.stiffness;
            out.sliding = true;
            out.strain_energy = 0.5 * cap * cap / p.stiffness;
            out.slip_work = cap * (trial - cap) / p.stiffness;
        } else {
            out.strain_energy = 0.5 * trial2 / p.stiffness;
        }
        return out;
    }
};

} // namespace demefg::dem::tangential
