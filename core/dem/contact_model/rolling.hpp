// Rolling-resistance sub-models (the `rolling` slot of LAMMPS pair granular): a torque that
// opposes the relative rolling of the two bodies, from the relative spin (omega_i -
// omega_j) with its component along the normal (twisting) removed.
#pragma once

#include "dem/contact_model/kinematics.hpp"
#include "dem/contact_model/null_sub_model.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/material.hpp"
#include "dem/spin.hpp"

#include <algorithm>
#include <cmath>

namespace demefg::dem::rolling {

/// What a rolling sub-model returns for one contact and step.
template <int D> struct RollingTorque {
    Spin<D> torque = zero_spin<D>();  ///< on the particle (the partner takes minus it) [N m]
    double strain_energy = 0.0;       ///< stored in the rolling spring [J]
    double stiffness = 0.0;           ///< k_r, for the stability check [N m/rad]
    double damping_coefficient = 0.0; ///< C_r as applied (0 when mobilised) [N m s/rad]
    bool mobilised = false;           ///< the limit mu_r R_r N holds the spring torque
};

/// No rolling resistance (the null object): no history, no torque.
struct None : NullSubModel {};

/// The rolling component of a relative spin: in 2D the spin itself (it is always about the
/// out-of-plane axis, normal to n); in 3D the part normal to n.
template <int D> Spin<D> rolling_part(const Spin<D>& spin, const Vec<D>& normal) {
    if constexpr (D == 2) {
        (void)normal;
        return spin;
    } else {
        return spin - spin.dot(normal) * normal;
    }
}

/// The elastic-plastic spring-dashpot of Ai, Chen, Rotter & Ooi (2011, Powder Technol.
/// 206:269), model C, as LIGGGHTS implements it (`rolling_friction epsd`):
///   M_k += -k_r omega_r dt,  k_r = 2.25 k_n mu_r^2 R_r^2 (k_n the normal spring's tangent
///   stiffness), |M_k| <= M_m = mu_r R_r N (N = max(F_n, 0)), the stored torque rotated into
///   the current tangent plane each step (3D, its length kept);
///   M_d = -C_r omega_r while |M_k| < M_m, C_r = eta_r 2 sqrt(I_r k_r), switched off once the
///   limit is reached (full mobilisation);
/// omega_r the rolling part of omega_i - omega_j, R_r = R1 R2/(R1 + R2) (R against a wall),
/// I_r the reduced inertia about the contact point, 1/(1/(I_1 + m_1 R_1^2) + 1/(I_2 + m_2
/// R_2^2)) (I + m R^2 against a wall or a fixed partner). mu_r is the smaller rolling_friction,
/// eta_r the mean rolling_damping of the two materials. LAMMPS's `sds` differs: its spring
/// stiffness is an input, not 2.25 k_n mu_r^2 R_r^2, and its dashpot stays on under the cap.
/// PFC's rolling-resistance linear model (rrlinear) has the same limit mu_r R_r F_n but takes
/// k_r = k_s R_r^2 from the shear stiffness and has no rolling dashpot; it is not compiled in.
/// The dashpot acts at the full relative rolling rate while the spring builds up after a
/// contact opens, uncapped, so a body that meets a plane while rolling fast gets an angular
/// jolt C_r theta_m (theta_m = M_m/k_r); the study incline.regimes measures its effect.
/// The torque's definition of mu_r is Ai et al.'s; thesis §4.2.3's f_r is not tied to one
/// (oracles/granular/rolling_resistance.hpp discusses it).
struct Epsd {
    static constexpr const char* name = "epsd";
    static constexpr bool active = true;
    struct Pair {
        double friction = 0.0;        ///< mu_r [-]
        double damping = 0.0;         ///< eta_r [-]
        double rolling_radius = 0.0;  ///< R_r [m]
        double reduced_inertia = 0.0; ///< I_r [kg m^2]
    };
    template <int D> struct History {
        Spin<D> spring_torque = zero_spin<D>(); ///< M_k [N m]
    };
    template <int D> using Output = RollingTorque<D>;

    Pair prepare(const MaterialPair& m) const {
        Pair p;
        p.friction = std::min(m.a.rolling_friction, m.b.rolling_friction);
        p.damping = mean_parameter(m.a.rolling_damping, m.b.rolling_damping);
        require_pair_parameter(name, "rolling_friction", p.friction, 0.0, true);
        require_pair_parameter(name, "rolling_damping", p.damping, 0.0, true);
        // R_r = R1 R2/(R1 + R2): half the PFC Hertz radius, R against a wall.
        p.rolling_radius = std::isinf(m.radius_b)
                               ? m.radius_a
                               : m.radius_a * m.radius_b / (m.radius_a + m.radius_b);
        const double contact_inertia_a = m.inertia_a + m.mass_a * m.radius_a * m.radius_a;
        const double contact_inertia_b = std::isinf(m.mass_b) || std::isinf(m.radius_b)
                                             ? rigid
                                             : m.inertia_b + m.mass_b * m.radius_b * m.radius_b;
        p.reduced_inertia = effective_mass(contact_inertia_a, contact_inertia_b);
        return p;
    }

    /// k: the kinematics (relative_spin); normal_force N after the clamp [N]; normal_stiffness
    /// the normal spring's tangent stiffness [N/m].
    template <int D>
    static RollingTorque<D> evaluate(const Pair& p, const ContactKinematics<D>& k,
                                     double normal_force, double normal_stiffness, History<D>& h) {
        RollingTorque<D> out;
        const double radius = p.rolling_radius;
        const double stiffness =
            2.25 * normal_stiffness * p.friction * p.friction * radius * radius;
        out.stiffness = stiffness;
        if (!(stiffness > 0.0)) {
            h.spring_torque = zero_spin<D>();
            return out;
        }
        if constexpr (D == 3) { // into the current tangent plane, length kept
            const double length2 = h.spring_torque.squaredNorm();
            if (length2 > 0.0) {
                const Vec<3> projected = rolling_part<3>(h.spring_torque, k.normal);
                const double projected2 = projected.squaredNorm();
                h.spring_torque = projected2 > 0.0
                                      ? Vec<3>(projected * std::sqrt(length2 / projected2))
                                      : Vec<3>(Vec<3>::Zero());
            }
        }
        const Spin<D> rolling_rate = rolling_part<D>(k.relative_spin, k.normal);
        h.spring_torque -= stiffness * k.dt * rolling_rate;
        const double limit = p.friction * radius * std::max(normal_force, 0.0);
        const double spring2 = spin_squared_norm<D>(h.spring_torque);
        if (spring2 >= limit * limit) {
            if (spring2 > 0.0) h.spring_torque *= limit / std::sqrt(spring2);
            out.mobilised = true;
            out.torque = h.spring_torque; // no dashpot at full mobilisation
        } else {
            const double c = p.damping * 2.0 * std::sqrt(p.reduced_inertia * stiffness);
            out.torque = h.spring_torque - c * rolling_rate;
            out.damping_coefficient = c;
        }
        out.strain_energy = 0.5 * spin_squared_norm<D>(h.spring_torque) / stiffness;
        return out;
    }
};

} // namespace demefg::dem::rolling
