// Shared pieces of the restitution studies: parameter sets in the user's own names, the
// contact laws compared, and the thesis's material sets (§4.2.2).
#pragma once

#include "cases/framework/parameters.hpp"
#include "cases/framework/settings.hpp"
#include "cases/framework/study.hpp"
#include "cases/restitution/case.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace demefg::cases::restitution_tools {

/// The case's parameters with the given settings applied (validated as from the command line).
inline Parameters with(const Settings& settings) {
    return cases::with(restitution_parameters(), settings);
}

struct Law {
    std::string label;
    Settings settings;
    bool hertz;
};

/// The four normal laws of Fig. 4-5's comparison (viscous dashpot, tangent stiffness).
inline std::vector<Law> laws() {
    return {{"linear full", {{"model", "linear"}, {"tension", "full"}}, false},
            {"linear no_tension", {{"model", "linear"}, {"tension", "no_tension"}}, false},
            {"hertz full", {{"model", "hertz"}, {"tension", "full"}}, true},
            {"hertz no_tension", {{"model", "hertz"}, {"tension", "no_tension"}}, true}};
}

struct Material {
    std::string label;
    Settings settings;
};

/// The thesis's material sets: linear E = 1e7, 1e9 Pa; Hertz G = 3e7 Pa nu = 0.5 and
/// G = 3e10 Pa nu = 0.3; densities 1300 and 2600 kg/m^3.
/// A number as the labels write it: "%g" with the exponent's "+" and leading zeros dropped
/// (1e7 -> "1e7", 3e-10 -> "3e-10", 2600 -> "2600").
inline std::string label_number(double x) {
    std::string s = fmt(x, "%g");
    const auto e = s.find('e');
    if (e == std::string::npos) return s;
    std::string exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent.erase(0, exponent.find_first_not_of("+-0"));
    return s.substr(0, e + 1) + (negative ? "-" : "") + exponent;
}

inline std::vector<Material> materials(bool hertz) {
    std::vector<Material> out;
    for (double rho : {1300.0, 2600.0}) {
        const std::string density = " rho=" + label_number(rho);
        if (!hertz) {
            for (double E : {1e7, 1e9})
                out.push_back({"E=" + label_number(E) + density,
                               {{"effective_modulus", E}, {"density", rho}}});
        } else {
            for (auto [G, nu] : {std::pair{3e7, 0.5}, std::pair{3e10, 0.3}})
                out.push_back({"G=" + label_number(G) + " nu=" + label_number(nu) + density,
                               {{"shear_modulus", G}, {"poisson_ratio", nu}, {"density", rho}}});
        }
    }
    return out;
}

/// The thesis drop's impact speed V = sqrt(2 g (H - r)) [m/s] at the case defaults (H = 340 mm,
/// r = 5 mm, g = 9.81 m/s^2): the studies that run without gravity start the bead at this speed.
inline double thesis_drop_impact_speed() {
    return restitution_setup(restitution_parameters()).impact_speed;
}

/// Hertz's elastic contact duration in units of delta_max / V: t_c = 2 integral_0^1 dx /
/// sqrt(1 - x^(5/2)) delta_max / V = 2 sqrt(pi) Gamma(7/5) / Gamma(9/10) delta_max / V
/// = 2.943275 delta_max / V, in closed form (oracles/contact/restitution_closed_form.cpp
/// computes the same integral by quadrature for the Hertz impact oracle).
inline double hertz_duration_factor() {
    return 2.0 * std::sqrt(std::numbers::pi) * std::tgamma(1.4) / std::tgamma(0.9);
}

/// omega dt per unit dt_fraction: pi for the linear spring (dt = f pi sqrt(m/k)); for Hertz
/// the tangent frequency at the elastic peak overlap, sqrt(1.5 k_H delta_max^(1/2) / m) =
/// sqrt(15/8) V / delta_max (from (1/2) m V^2 = (2/5) k_H delta_max^(5/2)), times the Hertz
/// duration hertz_duration_factor() delta_max / V: sqrt(15/8) * 2.943275 = 4.0302.
inline double omega_dt_per_fraction(bool hertz) {
    return hertz ? std::sqrt(15.0 / 8.0) * hertz_duration_factor() : std::numbers::pi;
}

/// Error bound of the restitution coefficient at dt_fraction f: the lagged dashpot (a
/// first-order term zeta omega dt on both the approach and the rebound, e + 1) and the
/// sampling of the spring at the touch and the end of contact ((omega dt)^2).
inline double restitution_error_bound(double zeta, double e, double f, bool hertz) {
    const double w = omega_dt_per_fraction(hertz) * f;
    return zeta * w * (1.0 + e) + w * w;
}

} // namespace demefg::cases::restitution_tools
