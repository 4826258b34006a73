// Normal sub-models (LAMMPS pair granular names: `hooke`, `hertz`): force, tangent and
// secant stiffness and strain energy as functions of the overlap delta [m] >= 0 and of the
// pair's parameter, which prepare() builds once when the contact opens. Stateless. Also the
// normal part of one evaluation (NormalForce), which the tangential and rolling sub-models read.
#pragma once

#include "dem/contact_parameters.hpp"
#include "dem/material.hpp"

#include <cmath>

namespace demefg::dem {

/// The normal part of one evaluation [N, N/m, N s/m, J].
struct NormalForce {
    double spring = 0.0;              ///< spring force (>= 0)
    double dashpot = 0.0;             ///< dashpot force as applied (after the clamp)
    double total = 0.0;               ///< spring + dashpot, repulsive positive
    double tangent_stiffness = 0.0;   ///< dF_spring/d delta, for the stability check
    double damping_coefficient = 0.0; ///< c, for the stability check
};

} // namespace demefg::dem

namespace demefg::dem::normal {

/// Linear spring F = k delta (thesis eq. 2.2, Cundall & Strack 1979), k the series stiffness
/// of the two bodies' normal_stiffness [N/m].
struct Hooke {
    static constexpr const char* name = "hooke";
    struct Pair {
        double stiffness = 0.0; ///< k [N/m]
    };
    Pair prepare(const MaterialPair& m) const {
        Pair p{series_stiffness(m.a.normal_stiffness, m.b.normal_stiffness)};
        require_pair_parameter(name, "normal_stiffness", p.stiffness, 0.0, false);
        return p;
    }
    static double force(const Pair& p, double overlap) { return p.stiffness * overlap; }
    static double tangent_stiffness(const Pair& p, double) { return p.stiffness; }
    static double secant_stiffness(const Pair& p, double) { return p.stiffness; }
    static double strain_energy(const Pair& p, double overlap) {
        return 0.5 * p.stiffness * overlap * overlap;
    }
};

/// Hertz spring in PFC form F = k_H delta^(3/2), k_H = 2 G sqrt(2 R~) / (3 (1 - nu))
/// [N/m^1.5] from the mixed G, nu (mix_elastic_constants) and R~ of the two radii
/// (hertz_radius_pfc); tangent stiffness 1.5 k_H delta^(1/2), strain energy (2/5) k_H
/// delta^(5/2). 2D discs use the same law, as PFC2D does (it is not the 2D line-contact law).
struct Hertz {
    static constexpr const char* name = "hertz";
    struct Pair {
        double hertz_stiffness = 0.0; ///< k_H [N/m^1.5]
    };
    Pair prepare(const MaterialPair& m) const {
        const auto e = mix_elastic_constants(m.a, m.b);
        require_pair_parameter(name, "shear_modulus", e.shear_modulus, 0.0, false);
        if (!(e.poisson_ratio > -1.0 && e.poisson_ratio <= 0.5))
            throw MaterialError(std::string(name) +
                                ": poisson_ratio = " + material_value_text(e.poisson_ratio) +
                                " of the contact is outside (-1, 0.5]");
        Pair p{hertz_stiffness_pfc(e.shear_modulus, e.poisson_ratio,
                                   hertz_radius_pfc(m.radius_a, m.radius_b))};
        require_pair_parameter(name, "Hertz stiffness k_H", p.hertz_stiffness, 0.0, false);
        return p;
    }
    static double force(const Pair& p, double overlap) {
        return p.hertz_stiffness * overlap * std::sqrt(overlap);
    }
    static double tangent_stiffness(const Pair& p, double overlap) {
        return 1.5 * p.hertz_stiffness * std::sqrt(overlap);
    }
    static double secant_stiffness(const Pair& p, double overlap) {
        return p.hertz_stiffness * std::sqrt(overlap);
    }
    static double strain_energy(const Pair& p, double overlap) {
        return 0.4 * p.hertz_stiffness * overlap * overlap * std::sqrt(overlap);
    }
};

} // namespace demefg::dem::normal
