// The restitution configurations run in LAMMPS, and for each the oracle of the law LAMMPS's
// documentation says it implements.
//
// One contact without gravity: a sphere on a rigid plane (`fix wall/gran`, zplane) or two
// equal spheres (a pair style), approaching at V; e = the relative normal speed after the
// contact over V. The options are the normal-contact/damping models of LAMMPS's GRANULAR
// package whose documentation states the law: `pair_style gran/hooke`, `gran/hertz/history`
// and `pair_style granular` with normal `hooke`, `hertz`, `hertz/material` and damping
// `velocity`, `mass_velocity`, `viscoelastic`, `tsuji`, each without and with
// `limit_damping` (the total normal force clipped at >= 0: our `no_tension`).
//
// Documentation read: the upstream pages doc/src/pair_gran.rst, pair_granular.rst and
// fix_wall_gran.rst (Debian's lammps-doc package holds only PDF manuals, not these pages).
// pair_granular.rst is ambiguous on E_eff: its mixing rule is 1/E_eff = (1 - nu_i^2)/E_i +
// (1 - nu_j^2)/E_j, and the same section also prints E_eff = E_ij/(2(1 - nu_ij)) for explicit i-j
// coefficients; fix_wall_gran.rst (a later page than the 29 Sep 2021 build run here) states the
// first for a wall, with the example E = 960, nu = 0.2 -> E_eff = 500. We take the mixing rule.
// (delta the overlap, v_n the normal approach speed, R = R_i R_j/(R_i + R_j),
// m_eff = m_i m_j/(m_i + m_j); for a wall R = the particle's radius, m_eff its mass)
//   gran/hooke           F = k_n delta + m_eff gamma_n v_n     (k_n N/m, gamma_n 1/s)
//   gran/hertz/history   F = sqrt(delta R) (k_n delta + m_eff gamma_n v_n)
//                        (k_n Pa, gamma_n 1/(s m))
//   granular hooke       F_ne = k_n delta; hertz: k_n R^1/2 delta^3/2;
//                        hertz/material: 4/3 E_eff R^1/2 delta^3/2, E_eff = E/(2(1 - nu^2))
//                        for one material
//   granular damping     F_damp = eta_n v_n with eta_n = velocity: eta_n0 [kg/s];
//                        mass_velocity: eta_n0 m_eff [eta_n0 1/s]; viscoelastic: eta_n0 a m_eff,
//                        a = sqrt(R delta) [eta_n0 1/(s m)]; tsuji: alpha (m_eff k_n)^1/2 with
//                        "k_n = 4/3 E a" for material models, alpha = 1.2728 - 4.2783 e +
//                        11.087 e^2 - 22.348 e^3 + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6
//                        (Tsuji et al. 1992), e the coefficient given in place of eta_n0.
// For `hertz` with tsuji the page defines k_n only for material models; we read it as the
// same secant stiffness F_ne/delta = k_n a (k_n alone is a pressure, and alpha (m_eff k_n)^1/2
// would not be a damping coefficient).
#pragma once

#include "cases/crosscode/comparison.hpp"
#include "cases/crosscode/lammps_driver.hpp"

#include <string>
#include <vector>

namespace demefg::cases::crosscode {

enum class NormalLaw { linear, hertz };

/// One LAMMPS normal-contact/damping option.
struct LammpsOption {
    std::string style;   ///< "gran/hooke", "gran/hertz/history" or "granular"
    std::string normal;  ///< granular: "hooke", "hertz", "hertz/material"; empty for gran/*
    std::string damping; ///< granular: "velocity", ..., "tsuji"; empty for gran/*
    bool limit_damping = false;

    NormalLaw law() const;
    /// tsuji: the damping coefficient is a restitution coefficient, not a dashpot.
    bool takes_restitution() const { return damping == "tsuji"; }
    std::string name() const; ///< e.g. "granular hertz/material damping tsuji limit_damping"
};

/// Every option of the study, gran/* first.
std::vector<LammpsOption> restitution_options();

/// How E_eff of `hertz/material` is formed for one material: the documented mixing rule
/// (E/(2(1 - nu^2)), pair_granular.rst and fix_wall_gran.rst), the form pair_granular.rst also
/// prints for explicitly given i-j coefficients (E/(2(1 - nu))), or a rigid wall
/// (E/(1 - nu^2)). Only the documented one is an oracle; the others are readings tried to
/// explain a disagreement.
enum class ModulusReading { documented, one_minus_nu, rigid_wall };

/// One run: an option, a geometry, and a damping level: the damping ratio zeta of the dashpot
/// at the reference stiffness (linear k; Hertz, the tangent 3/2 k_H delta_0^1/2 at the undamped
/// peak overlap delta_0), or for tsuji the restitution coefficient e it is given.
struct Configuration {
    LammpsOption option;
    Geometry geometry = Geometry::sphere_on_wall;
    double level = 0.0;
    Bead bead;
    ModulusReading modulus = ModulusReading::documented;
};

/// The configuration under the other readings of the documentation that could explain a
/// disagreement (for hertz/material: the undocumented E_eff forms), each with its formula.
struct Reading {
    std::string formula;
    Configuration configuration;
};
std::vector<Reading> alternative_readings(const Configuration& c);

/// The contact's effective quantities as the documentation defines them.
struct ContactScales {
    double effective_mass;   ///< m_eff [kg]
    double effective_radius; ///< R [m]
    double stiffness;        ///< linear k [N/m], or Hertz k_H [N/m^1.5]: F_ne = k_H delta^3/2
    double peak_overlap;     ///< undamped delta_0 [m]
    double contact_duration; ///< undamped t_c0 [s]
};
ContactScales contact_scales(const Configuration& c);

/// The damping coefficient written into the LAMMPS command (gamma_n, eta_n0 or e, in LAMMPS
/// SI units as documented), from the configuration's level.
double lammps_damping_coefficient(const Configuration& c);

/// Our oracle for the law the documentation states, or none where our library has none.
OracleAnswer restitution_oracle(const Configuration& c);

/// The deck: the bead(s) a gap of V dt/2 from contact (comparison.hpp's bead_commands), run for
/// `run_time` [s] at `dt` [s], then the printed rebound (rebound_print_command).
LammpsDeck restitution_deck(const Configuration& c, double dt, double run_time);

/// The comparison of one configuration: its oracle, the other readings, dt = t_c0/2000 and a
/// run of 4 t_c0 (t_c0 the undamped contact duration).
Comparison lammps_comparison(const Configuration& c);

} // namespace demefg::cases::crosscode
