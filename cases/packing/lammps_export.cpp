// `demefg export lammps packing`: the packing's scene and contact law as a LAMMPS input deck
// (in.packing) and data file (data.packing), for LAMMPS's GRANULAR package as of the Debian
// build (29 Sep 2021). What each line maps from is said in the deck's comments. Refused
// (UsageError, exit 2) where LAMMPS's pair style cannot express the law: the viscous dashpot of
// constant ratio zeta on grains of unequal mass (gran/hooke's dashpot is gamma_n m_eff, one
// gamma_n per type pair).
#include "cases/packing/case.hpp"

#include "cases/framework/lammps_deck.hpp"
#include "cases/framework/study.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace demefg::cases {

namespace {

struct Dashpots {
    double pair = 0, wall = 0; ///< gamma_n [1/s] of a grain pair and a grain on a wall
};

/// The set-up's gamma_n, refused where they do not reproduce the law: with damping=viscous
/// they are 2 zeta sqrt(k/m_eff) at the mean grains, which is every contact's only when the
/// grains are equal.
Dashpots dashpots_of(const PackingSetup& s, const Parameters& p) {
    if (s.damping != "mass_velocity" && s.radius_min != s.radius_max)
        p.reject("damping", "mass_velocity (or radius_min = radius_max)",
                 "damping=viscous keeps zeta on every contact, c = 2 zeta sqrt(m_eff k); "
                 "LAMMPS's gran/hooke dashpot is gamma_n m_eff with one gamma_n, which gives "
                 "one zeta only where every grain has the same mass");
    return {s.grain_gamma, s.wall_gamma};
}

template <int D> std::string data_file(const PackingSetup& s, const dem::Scene<D>& scene) {
    const auto& p = scene.particles;
    double top = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        top = std::max(top, p.position[i][D - 1] + p.radius[i]);
    std::ostringstream o;
    o << "LAMMPS data file: demefg packing, " << p.size() << " grains (" << D << "D)\n\n";
    o << p.size() << " atoms\n1 atom types\n\n";
    const double L = s.box_width, h = top + 10.0 * s.radius_max;
    o << "0 " << format_number(L) << " xlo xhi\n";
    if constexpr (D == 3) {
        o << "0 " << format_number(L) << " ylo yhi\n0 " << format_number(h) << " zlo zhi\n";
    } else {
        o << "0 " << format_number(h) << " ylo yhi\n"
          << format_number(-s.radius_max) << " " << format_number(s.radius_max) << " zlo zhi\n";
    }
    o << "\nAtoms # sphere\n\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
        // LAMMPS makes the mass density * (4/3) pi r^3, in 2D too: the density column is the
        // grain's mass over its sphere volume (the disc's own density in 3D).
        const double r = p.radius[i];
        const double density = p.mass[i] / (4.0 / 3.0 * M_PI * r * r * r);
        o << i + 1 << " 1 " << format_number(2.0 * r) << " " << format_number(density);
        for (int d = 0; d < 3; ++d)
            o << " " << format_number(d < D ? p.position[i][d] : 0.0);
        o << "\n";
    }
    return o.str();
}

template <int D>
std::string deck(const PackingSetup& s, const Parameters& p, const dem::Scene<D>& scene) {
    const Dashpots gamma = dashpots_of(s, p);
    const bool friction = s.tangential == "linear_history";
    const double kn = s.pair_normal_stiffness(), kn_wall = s.wall_contact_normal_stiffness();
    const double kt = friction ? s.pair_shear_stiffness() : 0.0;
    const double kt_wall = friction ? s.wall_contact_shear_stiffness() : 0.0;
    const double r_min =
        *std::min_element(scene.particles.radius.begin(), scene.particles.radius.end());
    std::ostringstream o;
    o << lammps_deck_header(p, "the packing case's scene and contact law");
    o << "# Derived: box_width = " << format_number(s.box_width)
      << " m, dt = " << format_number(s.dt) << " s (stable limit " << format_number(s.stable_dt)
      << " s), steps = " << s.steps << "\n";
    o << "# Run: lmp -in in.packing   (under MPI: mpirun -np N lmp -in in.packing)\n"
         "# Optional: -var dump_every K writes every grain's position, velocity and force (with\n"
         "# gravity) every K steps, to forces.<step>.txt.\n\n";
    o << "units           si\n";
    o << "dimension       " << D << "\n";
    o << "boundary        f f " << (D == 3 ? "f" : "p")
      << "          # the box's faces are the walls (2D: z periodic, as LAMMPS requires)\n";
    o << "atom_style      sphere          # per grain: diameter, density -> mass\n";
    o << "atom_modify     map array\n";
    o << "comm_modify     vel yes         # ghost velocities for the dashpots\n";
    o << "newton          off\n";
    o << "read_data       data.packing    # positions, diameters; velocities 0\n\n";
    o << "# Grain-grain contacts: demefg's hooke + "
      << (s.damping == "viscous" ? "viscous (equal grains)" : "mass_velocity") << " + "
      << (friction ? "linear_history" : "no tangential force") << ".\n"
      << "#   F_n = k_n delta + gamma_n m_eff v_n, k_n = series of the grains' "
      << format_number(s.grain_normal_stiffness) << " N/m (thesis eq. 3.1)\n"
      << "#   gamma_n = 2 zeta sqrt(k_n / m_eff) at the mean pair (m_eff = m/2), zeta = "
      << format_number(s.damping_ratio) << "\n"
      << "#   (LAMMPS's first force sees v(0), demefg's leapfrog the lagged v(0) - (dt/2) a(0):\n"
         "#   with a dashpot the first kicks differ by ~ gamma_n dt/2 of dt a(0), then damped)\n";
    if (friction)
        o << "#   shear spring k_t = series of " << format_number(s.grain_shear_stiffness)
          << " N/m, no tangential dashpot (gamma_t = 0), Coulomb mu = " << format_number(s.friction)
          << "\n#   (LAMMPS caps on |F_n| with its dashpot, demefg on max(F_n, 0); LAMMPS's"
             " lever arms are the radii, demefg's r - delta/2: relative differences ~ delta/r)\n";
    o << "pair_style      " << (friction ? "gran/hooke/history " : "gran/hooke ")
      << format_number(kn) << " " << format_number(kt) << " " << format_number(gamma.pair) << " 0 "
      << format_number(friction ? s.friction : 0) << " 1\n";
    o << "pair_coeff      * *\n\n";
    o << "# Verlet skin: demefg's skin_fraction x the smallest radius; rebuilt when a grain has\n"
         "# moved half of it (both codes)\n";
    o << "neighbor        " << format_number(s.skin_fraction * r_min) << " bin\n";
    o << "neigh_modify    delay 0 every 1 check yes\n\n";
    o << "# Walls (demefg's plane walls, material 1): grain-wall k_n = series of "
      << format_number(s.grain_normal_stiffness) << " and "
      << format_number(s.wall_normal_stiffness)
      << " N/m,\n#   m_eff = the grain's mass, mu = min(grain, wall) = "
      << format_number(friction ? std::min(s.friction, s.wall_friction) : 0.0) << "\n";
    const std::string wall_law =
        std::string(friction ? "hooke/history " : "hooke ") + format_number(kn_wall) + " " +
        format_number(kt_wall) + " " + format_number(gamma.wall) + " 0 " +
        format_number(friction ? std::min(s.friction, s.wall_friction) : 0.0) + " 1";
    o << "fix             side_x all wall/gran " << wall_law << " xplane 0 "
      << format_number(s.box_width) << "\n";
    if constexpr (D == 3) {
        o << "fix             side_y all wall/gran " << wall_law << " yplane 0 "
          << format_number(s.box_width) << "\n";
        o << "fix             floor all wall/gran " << wall_law
          << " zplane 0 NULL   # open top\n\n";
    } else {
        o << "fix             floor all wall/gran " << wall_law
          << " yplane 0 NULL   # open top\n\n";
    }
    o << "# Velocity Verlet on translation and rotation (demefg's leapfrog gives the same\n"
         "# positions); I = 2/5 m r^2"
      << (D == 2 ? " (sphere) -> disc: 1/2 m r^2 as demefg's discs" : "") << "\n";
    o << "fix             integrate all nve/sphere" << (D == 2 ? " disc" : "") << "\n";
    if constexpr (D == 2) o << "fix             plane all enforce2d\n";
    o << "fix             gravity all gravity " << format_number(s.gravity)
      << (D == 3 ? " vector 0 0 -1" : " vector 0 -1 0") << "\n\n";
    o << "timestep        " << format_number(s.dt) << "   # dt [s]\n";
    o << "variable        dump_every index 0\n";
    o << "if \"${dump_every} > 0\" then \"dump forces all custom ${dump_every} forces.*.txt id x y "
         "z vx vy vz fx fy fz\" \"dump_modify forces format float %.17g\"\n";
    o << "thermo          " << std::max(1L, s.steps) << "\n";
    o << "run             " << s.steps << "   # duration " << format_number(s.duration) << " s\n";
    return o.str();
}

template <int D>
std::vector<ExportFile> export_packing(const PackingSetup& s, const Parameters& p) {
    const auto scene = packing_scene<D>(s);
    std::vector<ExportFile> files;
    files.push_back({"in.packing", deck<D>(s, p, scene)});
    files.push_back({"data.packing", data_file<D>(s, scene)});
    return files;
}

} // namespace

std::vector<ExportFile> packing_lammps_export(const Parameters& p) {
    const PackingSetup s = packing_setup(p);
    return s.dimension == 3 ? export_packing<3>(s, p) : export_packing<2>(s, p);
}

} // namespace demefg::cases
