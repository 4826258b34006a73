// The oblique one-contact ODE with Coulomb friction and spin: a sphere or disc hits a flat rigid
// wall, integrated with SUNDIALS CVODE to tight tolerance, with root functions for the end of
// contact and for every stick/slip switch. The "any law" oracle of a frictional DEM contact:
// it holds for contact laws that have no closed form, and reduces to the rigid-body impulse map
// (oracles/granular/rigid_impact.hpp) in gross sliding. SI units.
//
// Geometry and signs. The wall is z = 0 with unit normal n = +z into the body; the incident
// tangential centre velocity defines t = +x; the spin omega is the component of the angular
// velocity about n x t = +y (for a 2D disc in the x-y plane on the wall y = 0, omega = -omega_z,
// i.e. clockwise positive). The contact point sits at -R n, so its velocity relative to the
// wall, the slip, is
//   u = v_t - R omega.
// The tangential force F_t (along t, on the body, at the contact point) gives
//   m dv_t/dt = F_t,   I domega/dt = -R F_t,   du/dt = F_t (1 + 1/kappa) / m,
// I = kappa m R^2: kappa = 2/5 (solid sphere), 1/2 (disc, per unit thickness).
//
// Normal part (exactly the contact_ode oracle's law, contact_ode_law.hpp): overlap delta > 0,
// rate delta_dot > 0 approaching, m delta_ddot = m g - F_n(delta, delta_dot), sub-models as
// LAMMPS `pair_style granular` names them: `hooke` (k_n delta) or `hertz` (k_H delta^{3/2}),
// damping `viscous` 2 zeta sqrt(m k_d) delta_dot (or stiffness-proportional), tension `full`:
// the contact ends at delta = 0 (the only policy here). Gravity g pushes into the wall. The
// Coulomb cap uses N = max(F_n, 0): a tensile dashpot force carries no friction.
//
// Tangential part: a spring force S (the elastic force; -k_t times the elongation).
//   `linear_history`: k_t constant [N/m] (storing the elongation or the force is the same);
//   `mindlin` (with hertz): k_t(delta) = k_M delta^{1/2}, k_M = 8 G* sqrt(R*) [N/m^{3/2}]
//     (Mindlin 1949 tangent stiffness at zero tangential load, 8 G* a with a = sqrt(R* delta)),
//     used incrementally on the force,
//       dS/dt = -k_t(delta) u   in stick,
//     as PFC's Hertz-Mindlin model and LAMMPS `mindlin/force` do (LAMMPS `mindlin` stores the
//     elongation xi and takes S = -k_t(delta) xi; `mindlin_rescale` and `mindlin_rescale/force`
//     scale the stored history by a(t)/a(t - dt) while the contact unloads). The incremental
//     spring is not conservative: S^2/(2 k_t) changes with delta at fixed S, and the energy it
//     gains or loses this way is reported (stiffness_change_work).
//   The tangential dashpot (LAMMPS `tangential linear_history kt xgammat mu`, `mindlin/force
//     kt xgammat mu`): eta_t(delta) = xgammat c(delta), c the normal dashpot's coefficient, and
//     F_t = S - eta_t u while it is below the cap. On the cap LAMMPS resets the history so that
//     the capped force is again S - eta_t u: S = F_t + eta_t u, i.e. in slip the spring holds
//     -mu N s + eta_t u (not the cap). xgammat = 0 (or no normal dashpot) is the law without
//     it, integrated exactly as before (the same state, the same right-hand side).
//
// Regimes and their switches (each a CVODE root; on a root the regime switches and a new
// CVODE run starts at (t, y), so no step straddles the discontinuity of the right-hand side):
//   stick: F_t = S - eta_t u, dS/dt = -k_t u. Ends (-> slip) when g_stick = mu N - |F_t| falls
//          through 0. The slip direction is then s = -sign(F_t), and F_t is held on the cap.
//   slip:  F_t = -mu N s (held at the cap, moving with N; S = F_t + eta_t u). Ends (-> stick)
//          when the force would leave the cap: the stick law would change |F_t| at
//          s (k_t u + d(eta_t u)/dt) while the cap changes at mu dN/dt, so slip persists while
//            g_slip = s (k_t u + eta_t' delta_dot u + eta_t du/dt) - mu dN/dt >= 0,
//          du/dt = F_t (1/m + arm^2/I) (+ delta_dot omega / 2 with the mid_overlap arm). Without
//          the dashpot this is g_slip = s k_t u - mu dN/dt:
//          i.e. while the plastic slip rate u_p = u - dS/dt / k_t = u - mu s (dN/dt)/k_t has
//          the sign s. With constant N this is "u reaches zero"; when the cap grows
//          (dN/dt > 0) stick resumes before u = 0, and when it shrinks the spring stays on
//          the cap a little past the reversal of u. For q > 0 Hertz dashpots g_slip is
//          multiplied by delta^{1-q}, which removes the delta^{q-1} singularity of dN/dt (and
//          of eta_t') at delta = 0 and keeps its sign. g_slip = -d g_stick / dt at a switch, so
//          the two tests agree: a run never starts with its switch function already past zero.
//          Where g_stick starts at 0 (at touch, and after a slip -> stick switch) round-off can
//          report a stick -> slip root at once; a switch into slip with g_slip <= 0 is rejected
//          (the contact stays in stick).
//          With the dashpot the force leaves the cap before u = 0 even at constant N (eta_t |u|
//          falls with |u|), and while N = 0 the contact stays in slip (g_slip = 1: no force can
//          stick on a zero cap).
//   initial regime: S = 0 at touch; the contact starts in slip when the stick trial reaches
//          the cap faster than the cap grows, |u0| int_0^eps k_t >= mu N(V eps, V) at
//          eps = 1e-9 t_0 (for matching power laws -- hooke with linear_history, hertz with
//          mindlin -- the ratio is independent of eps and the test exact: slip iff
//          k_t |u0| >= mu k_n V, resp. (2/3) k_M |u0| >= mu k_H V). The dashpot adds
//          eta_t(V eps) |u0| to the trial (with hooke's viscous dashpot it dominates both
//          sides: slip iff xgammat |u0| >= mu V).
//   the cap vanishing: F_n falls through 0 (a tensile dashpot force near the end of contact,
//          from where N = 0). In slip the contact then slides freely, F_t = 0 (S = 0, or eta_t u
//          with the dashpot), and s is reset to sign(u) (recorded as a switch if it changes): the
//          plastic slip direction of a vanishing cap no longer constrains it. In stick g_stick =
//          -|F_t| has already ended the phase; slip entered with N = 0 takes s = sign(u).
//   end of contact: delta falls through 0 (`full`).
//
// Energy (EnergyBudget): with K = m(v_t^2 + delta_dot^2)/2 + I omega^2/2, U_n the normal spring
// energy, E_t = S^2/(2 k_t) (0 where k_t = 0 or S = 0),
//   K + U_n - m g delta + E_t + D_n + D_t + D_slip + W_k = K_0,
// D_n = int c delta_dot^2 dt (normal dashpot); D_t = int eta_t u^2 dt (tangential dashpot, both
// regimes); W_k = -int_stick (S^2/2) d(1/k_t)/dt dt (mindlin's stiffness change; 0 for
// linear_history); D_slip = W_slip - C - D_t,slip the plastic slip work, where W_slip =
// int_slip mu N s u dt is the friction work on the body (mu N |u| while u keeps its sign), C
// the change of the spring energy over the slip phases and D_t,slip the dashpot's part of D_t
// in slip. With the dashpot D_slip is not sign-definite: LAMMPS's reset makes the spring hold
// eta_t u on top of the cap, and the slider's share -S u_p (u_p the plastic slip rate) can be
// negative while eta_t u opposes S; only D_t + D_slip, the tangential force's dissipation, is
// the tangential law's loss. (With mindlin and a q = 1/4 dashpot -- hertz viscous -- S ~
// delta^{1/4} on a vanishing cap and E_t tends to a finite value as delta -> 0, so E_t at the end
// depends on the side of delta = 0 the root lands: the balance is then not a test.)
//
// The rigid limit (rigid_impact.hpp) is met when the contact slides throughout and F_n >= 0
// throughout: then Delta v_t = -mu (1 + e) V s and Delta omega = mu (1 + e) V s / (kappa R).
// A normal dashpot breaks both at the ends: at touch its force dominates N (N(0+) = c V > 0 for
// hooke, N ~ delta^{1/4} or delta^{1/2} for hertz) while S starts at 0, so the contact sticks
// for a short time first; near separation it pulls (F_n < 0), so int N dt > m (1 + e) V.
#pragma once

#include "oracles/contact/contact_ode.hpp"

#include <optional>
#include <vector>

namespace demefg::oracle {

/// Tangential sub-model (LAMMPS `pair_style granular` names).
enum class TangentialSpring { linear_history, mindlin };

enum class ContactRegime { stick, slip };

/// Where the tangential force acts: at distance R from the centre (`fixed`, the rigid-body
/// convention), or at the middle of the overlap, R - delta/2 (`mid_overlap`, the contact point
/// LAMMPS and PFC take). With mid_overlap the slip is u = v_t - (R - delta/2) omega and the
/// torque -(R - delta/2) F_t; the moment of inertia stays kappa m R^2, and the energy
/// identity holds unchanged (the power of F_t on the body is F_t u either way).
enum class LeverArm { fixed, mid_overlap };

struct ObliqueContactInput {
    /// The normal law, body mass, approach speed V, gravity and relative tolerance, as for
    /// solve_contact_ode. tension must be `full`; end_variable is not used (t throughout).
    ContactOdeInput normal;
    TangentialSpring tangential = TangentialSpring::linear_history;
    /// k_t [N/m] (linear_history) or k_M [N/m^1.5] with k_t = k_M delta^{1/2} (mindlin), > 0
    double tangential_stiffness = 0.0;
    double friction = 0.0;            ///< mu [-], >= 0
    double radius = 0.0;              ///< R [m], > 0: centre to contact point
    double inertia_factor = 0.0;      ///< kappa = I/(m R^2) [-] in (0, 1]
    double tangential_velocity = 0.0; ///< v_t [m/s] of the centre at touch
    double spin = 0.0;                ///< omega [rad/s] about n x t at touch
    LeverArm lever_arm = LeverArm::fixed;
    /// xgammat [-], >= 0: the tangential dashpot eta_t = xgammat c(delta), c the normal
    /// dashpot's coefficient (LAMMPS); 0 is none
    double tangential_damping = 0.0;
};

/// One stick/slip switch.
struct RegimeSwitch {
    double time;           ///< [s]
    ContactRegime to;      ///< the regime entered
    double slip_direction; ///< s = +-1 after the switch in slip, 0 in stick
};

/// The energy terms of the balance in the header comment, at the end of contact [J].
struct EnergyBudget {
    double initial_kinetic = 0.0;                ///< K_0
    double final_kinetic = 0.0;                  ///< K at the end (translation and rotation)
    double tangential_strain = 0.0;              ///< E_t at the end
    double normal_dissipation = 0.0;             ///< D_n
    double tangential_dashpot_dissipation = 0.0; ///< D_t = int eta_t u^2 dt
    double slip_work = 0.0;                      ///< W_slip = int_slip mu N s u dt
    double slip_dissipation = 0.0;               ///< D_slip = W_slip - C - D_t,slip
    double stiffness_change_work = 0.0;          ///< W_k
    double imbalance = 0.0;                      ///< K_0 - (K + E_t + D_n + D_t + D_slip + W_k)
};

struct ObliqueContactResult {
    double restitution_coefficient = 0.0; ///< e_n = |delta_dot at end| / V
    double contact_duration = 0.0;        ///< [s]
    double tangential_velocity = 0.0;     ///< v_t' [m/s]
    double spin = 0.0;                    ///< omega' [rad/s]
    double incident_slip = 0.0;           ///< u0 [m/s]
    double rebound_slip = 0.0;            ///< u' [m/s]
    /// beta = -u'/u0 [-]; absent when u0 = 0
    std::optional<double> contact_tangential_restitution;
    /// e_t = v_t'/v_t [-]; absent when v_t = 0
    std::optional<double> centre_tangential_restitution;
    double rebound_angle = 0.0;      ///< atan2(v_t', v_n') [rad], v_n' = e_n V away from the wall
    double normal_impulse = 0.0;     ///< int N dt = int max(F_n, 0) dt [N s]
    double tangential_impulse = 0.0; ///< int F_t dt = m (v_t' - v_t) [N s]
    ContactRegime initial_regime = ContactRegime::stick;
    std::vector<RegimeSwitch> switches; ///< in time order
    EnergyBudget energy;
    long steps = 0; ///< CVODE internal steps over all runs
};

/// k_M = 8 G* sqrt(R*) [N/m^1.5] (Mindlin 1949; LAMMPS `mindlin`), so that k_t = k_M delta^{1/2}
/// = 8 G* a with a = sqrt(R* delta). G* [Pa] effective shear modulus, R* [m] effective radius.
double mindlin_stiffness_coefficient(double effective_shear_modulus, double effective_radius);

/// Integrate one oblique contact from touch to its end. Throws std::invalid_argument naming a bad
/// argument, std::runtime_error naming a failing CVODE function, and BodyAtRest when gravity
/// holds the body in contact (no end within 1e3 undamped contact times).
ObliqueContactResult solve_oblique_contact_ode(const ObliqueContactInput& input);

} // namespace demefg::oracle
