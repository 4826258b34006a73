// Normal damping sub-models: the coefficient c [N s/m] of the dashpot force F_d = c * d delta/dt,
// from the pair's parameters, the normal sub-model, the overlap and the effective mass
// m_c = m1 m2/(m1 + m2) (thesis eq. 5.3; a fixed partner counts as infinite mass).
// LAMMPS pair granular names where the physics is the same (`none`, `velocity`,
// `mass_velocity`); `viscous` (a critical damping ratio) and `stiffness_proportional` have no
// LAMMPS counterpart and say so by their names.
#pragma once

#include "dem/material.hpp"

#include <cmath>

namespace demefg::dem::damping {

/// No dashpot (the null object: an elastic contact). Never evaluated: c = 0.
struct None {
    static constexpr const char* name = "none";
    static constexpr bool active = false;
    struct Pair {};
    Pair prepare(const MaterialPair&) const { return {}; }
    template <class Normal>
    double coefficient(const Pair&, const typename Normal::Pair&, double, double) const {
        return 0.0;
    }
};

/// Which stiffness a viscous dashpot on a nonlinear spring sees. For a linear spring both
/// are k. For Hertz, tangent 1.5 k_H delta^(1/2) or secant k_H delta^(1/2): PFC's choice is
/// not documented unambiguously, so both are offered.
enum class DashpotStiffness { tangent, secant };

/// Viscous dashpot with critical damping ratio zeta (material damping_ratio, pair mean):
/// c = 2 zeta sqrt(m_c k) (thesis eq. 2.8 and 5.2; eq. 5.2 prints delta_dot squared by
/// mistake). On a Hertz spring this is Tsuji's dashpot alpha sqrt(m_c k_H) delta^(1/4) with
/// alpha = sqrt(6) zeta (tangent) or 2 zeta (secant).
struct Viscous {
    static constexpr const char* name = "viscous";
    static constexpr bool active = true;
    DashpotStiffness stiffness_seen = DashpotStiffness::tangent; ///< scene-wide
    struct Pair {
        double damping_ratio = 0.0;
    };
    Pair prepare(const MaterialPair& m) const {
        Pair p{mean_parameter(m.a.damping_ratio, m.b.damping_ratio)};
        require_pair_parameter(name, "damping_ratio", p.damping_ratio, 0.0, true);
        return p;
    }
    template <class Normal>
    double coefficient(const Pair& p, const typename Normal::Pair& n, double overlap,
                       double effective_mass) const {
        const double k = stiffness_seen == DashpotStiffness::secant
                             ? Normal::secant_stiffness(n, overlap)
                             : Normal::tangent_stiffness(n, overlap);
        return 2.0 * p.damping_ratio * std::sqrt(effective_mass * k);
    }
};

/// Stiffness-proportional dashpot (Cundall & Strack 1979): c = beta k_tangent, beta [s]
/// (material stiffness_damping, pair mean).
struct StiffnessProportional {
    static constexpr const char* name = "stiffness_proportional";
    static constexpr bool active = true;
    struct Pair {
        double beta = 0.0; ///< [s]
    };
    Pair prepare(const MaterialPair& m) const {
        Pair p{mean_parameter(m.a.stiffness_damping, m.b.stiffness_damping)};
        require_pair_parameter(name, "stiffness_damping", p.beta, 0.0, true);
        return p;
    }
    template <class Normal>
    double coefficient(const Pair& p, const typename Normal::Pair& n, double overlap,
                       double) const {
        return p.beta * Normal::tangent_stiffness(n, overlap);
    }
};

/// LAMMPS `mass_velocity`: c = gamma_n m_c, gamma_n [1/s] (material mass_velocity_damping,
/// pair mean).
struct MassVelocity {
    static constexpr const char* name = "mass_velocity";
    static constexpr bool active = true;
    struct Pair {
        double gamma = 0.0; ///< [1/s]
    };
    Pair prepare(const MaterialPair& m) const {
        Pair p{mean_parameter(m.a.mass_velocity_damping, m.b.mass_velocity_damping)};
        require_pair_parameter(name, "mass_velocity_damping", p.gamma, 0.0, true);
        return p;
    }
    template <class Normal>
    double coefficient(const Pair& p, const typename Normal::Pair&, double,
                       double effective_mass) const {
        return p.gamma * effective_mass;
    }
};

/// LAMMPS `velocity`: a constant coefficient c = eta_n [N s/m] (material velocity_damping,
/// pair mean).
struct Velocity {
    static constexpr const char* name = "velocity";
    static constexpr bool active = true;
    struct Pair {
        double eta = 0.0; ///< [N s/m]
    };
    Pair prepare(const MaterialPair& m) const {
        Pair p{mean_parameter(m.a.velocity_damping, m.b.velocity_damping)};
        require_pair_parameter(name, "velocity_damping", p.eta, 0.0, true);
        return p;
    }
    template <class Normal>
    double coefficient(const Pair& p, const typename Normal::Pair&, double, double) const {
        return p.eta;
    }
};

} // namespace demefg::dem::damping
