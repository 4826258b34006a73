// The restitution configurations run in Yade, and for each the oracle of the law its
// documentation says it implements.
//
// One contact without gravity, as for LAMMPS (comparison.hpp): a sphere on a wall (utils.wall,
// the plane z = 0, a fixed body of the sphere's material: Ip2_ViscElMat_ViscElMat_ViscElPhys
// needs ViscElMat on both sides) or two equal spheres; engines ForceResetter,
// InsertionSortCollider, InteractionLoop([Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom],
// [Ip2_ViscElMat_ViscElMat_ViscElPhys], [Law2_ScGeom_ViscElPhys_Basic]) and NewtonIntegrator
// with its numerical damping off (damping = 0; its default 0.2 would damp every contact) and
// no gravity. Friction angle zero, ks = cs = 0 (or et = 1): a purely normal contact. ViscElMat
// given (kn, cn), given (tc, en), or given (young, poisson, en).
//
// Documentation read: the docstrings installed with Yade 2023.02a (Debian python3-yade, the
// version run here) of ViscElMat, ViscElPhys, Ip2_ViscElMat_ViscElMat_ViscElPhys ("using the
// rule of consecutive connection") and Law2_ScGeom_ViscElPhys_Basic: "The normal contact is
// modelled as a spring of equivalent stiffness k_n, placed in parallel with a viscous damper of
// equivalent viscosity c_n"; with (kn, cn) given per particle, "the equivalent stiffnesses and
// damping constants of each contact made of two particles 1 and 2 is made A = 2 a_1 a_2/(a_1 +
// a_2)" (so K_n = kn, C_n = cn for one material); with (tc, en) "the equivalent parameters are
// evaluated following the formulation of Pournin [Pournin2001]", which is K_n = m* (pi^2 + ln^2
// en)/tc^2, C_n = -2 m* ln(en)/tc with m* the reduced mass (m/2 for two equal spheres, m on a fixed
// wall), the linear spring-dashpot whose full-tension contact lasts tc and gives e = en. Nothing
// says that the normal force is clipped when attractive, so for these two inputs the documented law
// is F = K_n delta + C_n v_n with tension, zeta = C_n/(2 sqrt(m* K_n)): Kawaguchi et al. (1992).
// With (young, poisson, en): "kn_x = E_x d_x" (d the diameter), K_n = 2 kn_1 kn_2/(kn_1 + kn_2)
// = E d, and "the damping constant is computed at each contact in order to fulfill the normal
// restitution coefficient" by "resolving numerically equation 21 of [Schwager2007]", the
// restitution of the spring-dashpot whose force is clipped at zero: the documented law is then
// Schwager & Poeschel (2007) at the zeta that gives en, so e = en.
// Readings tried on a disagreement: Yade's issue tracker (gitlab yade-dev/trunk issue 85) says
// the code makes A = a_1 a_2/(a_1 + a_2), half the documented value; an older
// pkg/dem/ViscoelasticPM.cpp (the yade-mpi fork on GitHub; the source of 2023.02a was not read)
// clips the normal force at zero and forms Pournin's mass as 2 m_1 m_2/(m_1 + m_2) with a
// body of mass 0 (a wall) given the other's mass, before the series rule: m* = m/2 on a wall.
// After the run, the law with the K_n and C_n Yade's contact holds (ViscElPhys kn, cn, which
// the scripts return) is a last reading, whatever produced them.
#pragma once

#include "cases/crosscode/comparison.hpp"
#include "cases/crosscode/yade_driver.hpp"

#include <string>
#include <utility>
#include <vector>

namespace demefg::cases::crosscode {

/// What ViscElMat is given.
enum class YadeInput {
    stiffness_damping,   ///< kn, cn (and ks = cs = 0)
    time_restitution,    ///< tc, en (and et = 1)
    modulus_restitution, ///< young, poisson, en (and et = 1)
};
const char* yade_input_name(YadeInput input); ///< e.g. "ViscElMat kn, cn"

/// One run: the input, a geometry and the e the documented law should give (for (kn, cn) the
/// cn of the documented zeta of that e, for (tc, en) and (young, poisson, en) en itself).
struct YadeConfiguration {
    YadeInput input = YadeInput::stiffness_damping;
    Geometry geometry = Geometry::sphere_on_wall;
    double restitution = 0.5;
    Bead bead;
};

/// The contact as the documentation makes it: K_n [N/m], C_n [N s/m], m* [kg].
struct YadeContact {
    double stiffness;
    double dashpot;
    double effective_mass;
};
YadeContact documented_contact(const YadeConfiguration& c);

/// The material's inputs written into the script: kn [N/m] and cn [N s/m], tc [s] and en, or
/// young [Pa] and en.
struct YadeMaterialInput {
    double first;
    double second;
};
YadeMaterialInput yade_material_input(const YadeConfiguration& c);

/// Our oracle for the documented law: Kawaguchi with zeta = C_n / (2 sqrt(m* K_n)), or for
/// (young, poisson, en) Schwager & Poeschel at that zeta.
OracleAnswer yade_oracle(const YadeConfiguration& c);

/// The reading of Yade's own contact: the clipped law with the K_n, C_n [N/m, N s/m] that its
/// ViscElPhys holds, for the configuration's m*.
std::pair<std::string, OracleAnswer>
contact_reading(const YadeConfiguration& c, double contact_stiffness, double contact_dashpot);

/// The script: the bead(s) a gap of V dt/2 from contact, run for `run_time` [s] at `dt` [s];
/// it returns v1, z1 (and v2, z2 for a pair) as comparison.hpp's measured_rebound reads them,
/// and contact_kn, contact_cn, the ViscElPhys of the contact a few steps in.
YadeScript yade_script(const YadeConfiguration& c, double dt, double run_time);

/// The comparison of one configuration: its oracle, the other readings, dt = t_c0/2000 and a
/// run of 4 t_c0 (t_c0 = pi sqrt(m*/k), k the bead's hooke_stiffness, or E d for (young,
/// poisson, en)).
Comparison yade_comparison(const YadeConfiguration& c);

} // namespace demefg::cases::crosscode
