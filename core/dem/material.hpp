// Materials of particles and walls, and the mixing rules that turn two materials into the
// parameters of one contact (Yade's Ip2 stage: material x material -> pair parameters). A
// contact model's sub-models read the fields they need and ignore the rest; a field a model
// reads must be set (validate_material_pair refuses the pair otherwise). SI units.
#pragma once

#include "dem/contact_parameters.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace demefg::dem {

struct Material {
    /// Per-body normal and shear stiffness of the linear (Hooke) laws [N/m]; a contact takes
    /// the series stiffness of its two bodies (thesis eq. 2.5-2.7). `rigid` (infinity) leaves
    /// the partner's spring alone: a rigid wall.
    double normal_stiffness = rigid;
    double shear_stiffness = rigid;
    /// Hertz-Mindlin elastic constants: shear modulus G [Pa] (`rigid` for a rigid body) and
    /// Poisson's ratio nu in (-1, 0.5].
    double shear_modulus = rigid;
    double poisson_ratio = 0.0;
    /// Coulomb friction coefficient mu >= 0 (a pair takes the smaller, thesis §2.2).
    double friction = 0.0;
    /// The tangential dashpot's ratio to the normal one, LAMMPS's xgammat >= 0 [-] (a pair
    /// takes the mean): eta_t = xgammat eta_n, eta_n the normal damping sub-model's
    /// coefficient. 0 (the default) is no tangential dashpot.
    double tangential_damping = 0.0;
    /// Rolling friction coefficient mu_r >= 0 (a pair takes the smaller) and the rolling
    /// dashpot's ratio eta_r >= 0 (a pair takes the mean): Ai et al. (2011) model C.
    double rolling_friction = 0.0;
    double rolling_damping = 0.0;
    /// Dashpot parameters (a pair takes the mean of its two materials): the critical damping
    /// ratio zeta of the viscous dashpot [-], the stiffness-proportional beta [s], the
    /// mass-velocity gamma_n [1/s] and the constant velocity coefficient eta_n [N s/m].
    double damping_ratio = 0.0;
    double stiffness_damping = 0.0;
    double mass_velocity_damping = 0.0;
    double velocity_damping = 0.0;
};

/// What the mixing rules see of the two sides of a contact: their materials, radii [m]
/// (`rigid` for a wall), masses [kg] (`rigid` for a fixed particle or a wall) and moments of
/// inertia about their centres [kg m^2].
struct MaterialPair {
    const Material& a;
    const Material& b;
    double radius_a, radius_b;
    double mass_a, mass_b;
    double inertia_a = 0.0, inertia_b = 0.0;
};

/// The mean of a dashpot parameter of two materials.
inline double mean_parameter(double a, double b) {
    return 0.5 * (a + b);
}

/// PFC's Hertz-Mindlin rule: two deformable bodies take the mean G and nu; a rigid body
/// (infinite G) contributes nothing, so the contact takes the other body's constants.
/// Both normal::Hertz and tangential::MindlinForce read the contact's stiffness from these G,
/// nu and PFC's radius R~ (hertz_radius_pfc): k_H = 2 G sqrt(2 R~)/(3 (1 - nu)) and
/// k_t = 8 G* sqrt(R* delta) with
///   G* = G / (2 (2 - nu)),  R* = R~ / 2,   i.e. k_t = 2 G sqrt(2 R~ delta) / (2 - nu).
/// For two bodies of the same G, nu this is Mindlin's 1/G* = (2 - nu1)/G1 + (2 - nu2)/G2 with
/// R* = R1 R2/(R1 + R2), and it equals PFC's Hertz-Mindlin shear stiffness
/// k_s = 2 (3 G^2 (1 - nu) R~)^{1/3} / (2 - nu) F_n^{1/3} at F_n = k_H delta^{3/2}. For a body
/// on a rigid wall PFC's rule gives the body's G, nu and R~ = R, so G* = G/(2 (2 - nu)) and
/// R* = R/2: 1/sqrt(8) of Mindlin's rigid-wall value 8 G/(2 - nu) sqrt(R delta), as PFC's k_H is
/// of Hertz's; k_t / (dF_n/d delta) = 2 (1 - nu)/(2 - nu) either way. Two bodies of different
/// G or nu take the mean constants (PFC), not Mindlin's series rule.
struct MixedElasticConstants {
    double shear_modulus; ///< [Pa]
    double poisson_ratio; ///< [-]
};
inline MixedElasticConstants mix_elastic_constants(const Material& a, const Material& b) {
    if (std::isinf(a.shear_modulus)) return {b.shear_modulus, b.poisson_ratio};
    if (std::isinf(b.shear_modulus)) return {a.shear_modulus, a.poisson_ratio};
    return {0.5 * (a.shear_modulus + b.shear_modulus), 0.5 * (a.poisson_ratio + b.poisson_ratio)};
}

/// Thrown when a pair parameter a sub-model needs is missing or out of range: names the
/// sub-model, the parameter, its value and the allowed range.
class MaterialError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

/// A value as the refusals print it (%.6g; "inf" for a rigid body).
inline std::string material_value_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

/// Refuse a material whose own values are out of range, before any mixing can hide one (the
/// mean of -0.1 and 0.3 is a valid damping ratio): stiffnesses and G in (0, inf] (inf:
/// rigid), nu in (-1, 0.5], every coefficient and ratio in [0, inf). `which` names the
/// material in the message ("material 2").
inline void validate_material(const Material& m, const std::string& which) {
    auto refuse = [&](const char* parameter, double value, const char* range) {
        throw MaterialError(which + ": " + parameter + " = " + material_value_text(value) +
                            " is outside " + range);
    };
    auto positive_or_rigid = [&](const char* parameter, double value) {
        if (!(value > 0.0)) refuse(parameter, value, "(0, inf] (inf: rigid)");
    };
    auto non_negative = [&](const char* parameter, double value) {
        if (!(value >= 0.0) || std::isinf(value)) refuse(parameter, value, "[0, inf)");
    };
    positive_or_rigid("normal_stiffness", m.normal_stiffness);
    positive_or_rigid("shear_stiffness", m.shear_stiffness);
    positive_or_rigid("shear_modulus", m.shear_modulus);
    if (!(m.poisson_ratio > -1.0 && m.poisson_ratio <= 0.5))
        refuse("poisson_ratio", m.poisson_ratio, "(-1, 0.5]");
    non_negative("friction", m.friction);
    non_negative("tangential_damping", m.tangential_damping);
    non_negative("rolling_friction", m.rolling_friction);
    non_negative("rolling_damping", m.rolling_damping);
    non_negative("damping_ratio", m.damping_ratio);
    non_negative("stiffness_damping", m.stiffness_damping);
    non_negative("mass_velocity_damping", m.mass_velocity_damping);
    non_negative("velocity_damping", m.velocity_damping);
}

/// Refuse a pair parameter outside (lower, inf) (or [lower, inf) when `closed`).
inline void require_pair_parameter(const char* model, const char* parameter, double value,
                                   double lower, bool closed) {
    const bool ok = std::isfinite(value) && (closed ? value >= lower : value > lower);
    if (!ok)
        throw MaterialError(std::string(model) + ": " + parameter + " = " +
                            material_value_text(value) + " of the contact is outside " +
                            (closed ? "[" : "(") + material_value_text(lower) +
                            ", inf) (set it on a material of the pair)");
}

} // namespace demefg::dem
