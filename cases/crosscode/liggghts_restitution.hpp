// The restitution configurations run in LIGGGHTS, and for each the oracle of the law its
// documentation says it implements.
//
// One contact without gravity, as for LAMMPS (comparison.hpp): a sphere on the plane z = 0
// (`fix wall/gran ... primitive type 1 zplane 0.0`, the wall of the particles' material) or
// two equal spheres (`pair_style gran`). Options: `model hooke` and `model hertz`, each with
// `limitForce off` (the default) and `on` ("ensures that the normal force is never
// attractive": our `no_tension`), tangential no_history with zero friction.
//
// Documentation read: LIGGGHTS-PUBLIC 3.8.0's gran_model_hooke, gran_model_hertz and
// fix_wall_gran pages (Debian package liggghts-doc, the version run here). The normal force is
// F = k_n delta - gamma_n v_n (v_n the normal relative velocity, negative approaching), with
// 1/Y* = (1 - nu_1^2)/Y_1 + (1 - nu_2^2)/Y_2, 1/R* = 1/R_1 + 1/R_2, 1/m* = 1/m_1 + 1/m_2 (a
// flat wall: R* = R, m* = m), beta = ln e / sqrt(ln^2 e + pi^2), e the coefficientRestitution:
//   hooke  k_n = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5)   (V the
//          characteristicVelocity), gamma_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2))
//   hertz  k_n = 4/3 Y* sqrt(R* delta), gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*),
//          S_n = 2 Y* sqrt(R* delta)
// So hooke is a linear spring-dashpot with zeta = gamma_n / (2 sqrt(m* k_n)), and hertz a Hertz
// spring k_H delta^3/2, k_H = 4/3 Y* sqrt(R*), with a Tsuji dashpot alpha sqrt(m* k_H)
// delta^1/4, alpha = gamma_n / (sqrt(m* k_H) delta^1/4).
#pragma once

#include "cases/crosscode/comparison.hpp"
#include "cases/crosscode/lammps_driver.hpp"

#include <string>
#include <vector>

namespace demefg::cases::crosscode {

struct LiggghtsOption {
    std::string model; ///< "hooke" or "hertz"
    bool limit_force = false;
    std::string name() const; ///< e.g. "gran model hertz limitForce on"
};
std::vector<LiggghtsOption> liggghts_options();

/// One run: an option, a geometry and the coefficient of restitution it is given.
struct LiggghtsConfiguration {
    LiggghtsOption option;
    Geometry geometry = Geometry::sphere_on_wall;
    double restitution = 0.5;
    Bead bead;
};

/// Our oracle for the documented law.
OracleAnswer liggghts_oracle(const LiggghtsConfiguration& c);

/// The deck: the bead(s) a gap of V dt/2 from contact, run for `run_time` [s] at `dt` [s].
LammpsDeck liggghts_deck(const LiggghtsConfiguration& c, double dt, double run_time);

/// The comparison of one configuration: its oracle, dt = t_c0/2000 and a run of 4 t_c0.
Comparison liggghts_comparison(const LiggghtsConfiguration& c);

} // namespace demefg::cases::crosscode
