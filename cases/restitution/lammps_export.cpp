// `demefg export lammps restitution`: the drop test's scene and contact law as one LAMMPS input
// deck (in.restitution; the bead is created in the deck, no data file), for LAMMPS's GRANULAR
// package as of the Debian build (29 Sep 2021). What each line maps from is said in the deck's
// comments.
//
// The bead starts where the kernel's run starts (drop_start: a gap above the base, touching at
// 3.5 dt at the impact speed V), the base is `fix wall/gran` on the plane z = 0 (2D: y = 0),
// and the run stops (fix halt) at the first step where the bead has left the base moving up,
// or after the kernel's step cap. The contact against a rigid wall has m_eff = m and R = r, so
// every dashpot of the case whose coefficient does not vary with the overlap has one gamma_n:
//   linear viscous               c = 2 zeta sqrt(m k)       -> gran/hooke, gamma_n = c/m
//   linear stiffness_proportional c = beta k                -> gran/hooke, gamma_n = c/m
//   hertz stiffness_proportional  c = beta 3/2 k_H delta^1/2 -> gran/hertz/history,
//        F = sqrt(delta r) (k_n delta + m gamma_n v_n): k_n = k_H/sqrt(r),
//        gamma_n = 3/2 beta k_H / (m sqrt(r))
// tension=no_tension is LAMMPS's limit_damping (the total normal force clipped at >= 0).
// Refused (UsageError, exit 2): hertz with the viscous dashpot, c = 2 zeta sqrt(m k_t) ~
// delta^1/4 (Tsuji's form): LAMMPS's delta^1/4 dashpot (pair granular, damping tsuji) is given
// a restitution coefficient and turns it into alpha through a fitted polynomial, so no input
// reproduces a given zeta exactly.
#include "cases/restitution/case.hpp"

#include "cases/framework/lammps_deck.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace demefg::cases {

namespace {

/// The wall/gran model and its coefficients: "hooke K 0 GAMMA 0 0 0" or "hertz/history ...".
std::string wall_law(const RestitutionSetup& s, const Parameters& p) {
    const double m = s.mass, r = s.radius;
    std::string law;
    if (s.spring == SpringModel::linear) {
        const double c = s.dashpot == DashpotModel::viscous
                             ? 2.0 * s.damping_ratio * std::sqrt(m * s.stiffness)
                             : s.stiffness_damping * s.stiffness;
        law = "hooke " + format_number(s.stiffness) + " 0 " + format_number(c / m) + " 0 0 0";
    } else {
        if (s.dashpot == DashpotModel::viscous && s.damping_ratio > 0.0)
            p.reject("dashpot", "stiffness_proportional (or damping_ratio = 0) with model=hertz",
                     "the viscous dashpot on a Hertz spring, 2 zeta sqrt(m k_t) ~ delta^1/4, is "
                     "LAMMPS's damping tsuji only through a fitted polynomial alpha(e), which no "
                     "input makes equal to a given zeta");
        const double root_r = std::sqrt(r);
        const double beta =
            s.dashpot == DashpotModel::stiffness_proportional ? s.stiffness_damping : 0.0;
        law = "hertz/history " + format_number(s.stiffness / root_r) + " 0 " +
              format_number(1.5 * beta * s.stiffness / (m * root_r)) + " 0 0 0";
    }
    return law + (s.no_tension ? " limit_damping" : "");
}

std::string deck(const RestitutionSetup& s, const Parameters& p) {
    const bool three_d = s.dimension == 3;
    const DropStart start = drop_start(s);
    const double r = s.radius;
    const std::string up = three_d ? "z" : "y";
    std::ostringstream o;
    o << lammps_deck_header(p, "the drop test's scene and contact law");
    o << "# Derived: mass m = " << format_number(s.mass) << " kg"
      << (three_d ? "" : " (per thickness)")
      << ", impact speed V = " << format_number(s.impact_speed)
      << " m/s, dt = " << format_number(s.dt) << " s (stable limit " << format_number(s.stable_dt)
      << " s)\n";
    o << "# Run: lmp -in in.restitution   (-var max_steps N stops after N steps)\n"
         "# At the end it prints the step, the bead's height and upward speed and, once it is\n"
         "# off the base, e: the speed it had on leaving the base (free flight back to zero "
         "overlap: sqrt(v^2 + 2 g h)),\n"
         "# over V: the coefficient of restitution of a `full` contact. A no_tension contact\n"
         "# ends where its force reaches zero, still overlapping: demefg's e is the speed\n"
         "# there, which differs from the printed one by the gravity over that overlap.\n\n";
    o << "units           si\n";
    o << "dimension       " << s.dimension << "\n";
    o << "boundary        " << (three_d ? "p p m" : "p m p")
      << "           # the bead flies up freely (shrink-wrapped), nothing else\n";
    o << "atom_style      sphere\n";
    o << "atom_modify     map array\n";
    o << "comm_modify     vel yes\n";
    const std::string L = format_number(4.0 * r), top = format_number(2.0 * r + start.gap);
    o << "region          box block -" << L << " " << L << " "
      << (three_d ? "-" + L + " " + L + " 0 " + top : "0 " + top + " -" + L + " " + L)
      << " units box\n";
    o << "create_box      1 box\n";
    o << "# The bead: radius r = " << format_number(r) << " m, its lowest point drop_start's gap "
      << format_number(start.gap) << " m above the base, moving down at "
      << format_number(start.speed) << " m/s:\n# it touches at 3.5 dt at V, as in the kernel.\n";
    o << "create_atoms    1 single 0 " << (three_d ? "0 " : "") << format_number(r + start.gap)
      << (three_d ? "" : " 0") << " units box\n";
    // LAMMPS makes the mass density * (4/3) pi r^3, in 2D too: the density column is the
    // bead's mass over its sphere volume.
    const double density = s.mass / (4.0 / 3.0 * M_PI * r * r * r);
    o << "set             atom 1 diameter " << format_number(2.0 * r) << " density "
      << format_number(density) << "   # mass m / ((4/3) pi r^3)\n";
    o << "velocity        all set 0 " << (three_d ? "0 " : "") << format_number(-start.speed)
      << (three_d ? "" : " 0") << " units box\n";
    o << "pair_style      none\n\n";
    o << "# The base: a rigid wall (m_eff = m, R = r). "
      << (s.spring == SpringModel::linear ? "Linear spring k" : "Hertz spring k_H delta^3/2, k_H")
      << " = " << format_number(s.stiffness)
      << (s.spring == SpringModel::linear ? " N/m" : " N/m^1.5") << ", dashpot "
      << (s.dashpot == DashpotModel::viscous
              ? "2 zeta sqrt(m k), zeta = " + format_number(s.damping_ratio)
              : "beta k_tangent, beta = " + format_number(s.stiffness_damping) + " s")
      << ",\n# tension " << (s.no_tension ? "no_tension (limit_damping)" : "full")
      << "; no tangential force (Kt = gamma_t = mu = 0). gamma_n = c / m"
      << (s.spring == SpringModel::hertz ? " / sqrt(r delta), k_n = k_H / sqrt(r)" : "") << ".\n";
    o << "fix             base all wall/gran " << wall_law(s, p) << " " << up << "plane 0 NULL\n";
    o << "fix             integrate all nve/sphere" << (three_d ? "" : " disc") << "\n";
    if (!three_d) o << "fix             plane all enforce2d\n";
    if (s.gravity > 0)
        o << "fix             gravity all gravity " << format_number(s.gravity)
          << (three_d ? " vector 0 0 -1" : " vector 0 -1 0") << "\n";
    o << "timestep        " << format_number(s.dt) << "   # dt [s]\n\n";
    o << "# Stop once the bead is off the base moving up, or after the kernel's cap of steps.\n";
    o << "variable        max_steps index " << s.step_limit << "\n";
    o << "variable        r equal " << format_number(r) << "\n";
    o << "variable        rebound equal \"v" << up << "[1] > 0 && " << up << "[1] > v_r\"\n";
    o << "fix             stop all halt 1 v_rebound > 0.5 error continue\n";
    o << "thermo          0\n";
    o << "run             ${max_steps}\n";
    o << "variable        leaving equal \"sqrt(v" << up << "[1]^2 + 2 * "
      << format_number(s.gravity) << " * (" << up << "[1] - v_r))\"\n";
    o << "print           \"demefg-restitution step $(step) " << up << " $(" << up << "[1]:%.17g) v"
      << up << " $(v" << up << "[1]:%.17g)\"\n";
    o << "if \"${rebound} > 0.5\" then &\n"
         "  \"print 'demefg-restitution e $(v_leaving / "
      << format_number(s.impact_speed)
      << ":%.17g)'\" &\n"
         "  else \"print 'demefg-restitution: the bead has not left the base (no rebound)'\"\n";
    return o.str();
}

} // namespace

std::vector<ExportFile> restitution_lammps_export(const Parameters& p) {
    const RestitutionSetup s = restitution_setup(p);
    return {{"in.restitution", deck(s, p)}};
}

} // namespace demefg::cases
