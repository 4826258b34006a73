// ============================================================================================
// Case `cantilever-disc` — thesis §6.4.1, Fig. 6-7, 6-8, 6-11 (the coupled EFG-DE method)
// --------------------------------------------------------------------------------------------
// Experiment: a cantilever 1 x 0.2 m, thickness 0.025 m, rho = 2000 kg/m^3, E = 2.1e8 Pa,
//   nu = 0.3, plane stress, clamped at x = 0 (penalty, thesis), 20 x 4 EFG nodes, 4 x 4 Gauss
//   points; a disc r = 0.05 m, rho = 1000 kg/m^3, linear contact k_n = k_s = 1e6 N/m, released
//   at rest touching the beam's upper right corner with its centroid 1e-3 mm inside the end;
//   gravity on the disc and on the beam, which starts at rest in equilibrium under its weight
//   ("at t = 0 the beam is in equilibrium").
//
//                         ( disc )
//     |################################|  <- the top edge and the end: the EFG wall
//     |################################|
//   x = 0                             x = L
//
// Coupling (core/coupling): the wall is the polyline through the boundary nodes' deformed
//   positions X + u^h(X); disc-segment and disc-point contacts (the corner is one point
//   contact, Fig. 6-4 b); contact velocity consistent (sum phi_I U'_I), thesis_linear
//   (eq. 6.40, nodal parameters interpolated) or polyline (the points' u'^h interpolated, the
//   reaction split between the segment's points: work-consistent with the wall the disc
//   touches); reactions as point loads Phi(X_H)^T(-F);
//   Newmark (gamma, beta; default average acceleration, thesis 1.5 / 0.8) with substeps DEM
//   steps per EFG step (eq. 6.47), the interface force lagged one EFG step.
// Readings: the thesis gives no friction coefficient (k_s without mu); PFC's default friction
//   is 0, so friction = 0 here (frictionless) and friction > 0 engages the shear spring. The
//   disc's mass: a PFC2D disc has unit thickness (disc_thickness = 1, mass 7.85 kg, the
//   thesis's times) or the beam's 0.025 m (0.196 kg); the study shows which fits.
// Oracle: the cantilever with the disc as a tip mass under its suddenly applied weight, by
//   modal superposition, as a Timoshenko beam (oracles/beam/timoshenko_tip_mass; the answer)
//   and as an Euler-Bernoulli one (cantilever_tip_mass; euler_bernoulli_* outputs, which miss
//   the shear deflection, L/D = 5: +3 % static): the tip deflection w(L, t) and the contact
//   force m (g - w''(L, t)). Both leave out the contact spring's compliance (k_beam / k_n
//   ~ 1 %) and the load's offset to the top face.
// Outputs (downward deflections positive, relative to the start): peak_contact_force [N],
//   time_of_peak [s], time_force_equals_weight [s] (first time, linear between steps),
//   tip_deflection_max [m] at (L, 0) and time_of_max_deflection [s]; coupled only:
//   centroid_past_end_time (the centroid's projection leaves the beam end, thesis §6.4.1.2's
//   reading), fall_off_time (the disc's drop and the end's deflection differ by more than 4 m g /
//   k_n, twice the suddenly loaded spring's peak overlap: the thesis's "the two displacement values
//   disagree"), separation_time (the contact ends), interface_stable_step (the contact's stable
//   step estimate, coupling/interface_stability.hpp; a substep above it is refused), energy_drift,
//   interface_energy_error [J], algorithmic_loss [J].
// Series: cantilever_disc_history (time, tip and end deflection, disc drop, contact force);
//   at the first step with the force at the disc's weight (Fig. 6-9's T/4): sigma_xx through
//   the depth at x = 0.3 L and 0.5 L and the deflection line, beside Euler-Bernoulli's static
//   values under the load of that step (eq. 6.63-6.64).
// Labels: verification (study cantilever_disc.thesis), unit (coupling_unit,
//   beam_tip_mass_oracles), stress (coupling_stability: the stable step against its estimate;
//   run_fuzz, parameter_fuzz).
// Sample runs:
//   demefg run cantilever-disc --out out/cd
//   demefg run cantilever-disc --set disc_thickness=0.025 --set newmark=thesis
//   demefg oracle cantilever-disc
// ============================================================================================
#include "cases/cantilever_disc/case.hpp"

#include "dem/particles.hpp"

#include <chrono>
#include <cmath>

namespace demefg::cases {

double CantileverDiscSetup::disc_mass() const {
    return dem::particle_mass<2>(disc_density, disc_radius, disc_thickness);
}
double CantileverDiscSetup::disc_weight() const {
    return disc_mass() * gravity;
}

Parameters cantilever_disc_parameters() {
    const CantileverDiscSetup d;
    return Parameters(
        "cantilever-disc",
        {
            number("length", "m", 1.0, closed(0.01, 100.0), "beam length L"),
            number("depth", "m", 0.2, closed(1e-3, 10.0), "beam depth D (at most L)"),
            number("beam_thickness", "m", 0.025, closed(1e-4, 10.0), "plane-stress thickness t"),
            number("beam_density", "kg/m^3", 2000.0, closed(1.0, 1e5), "beam density"),
            number("youngs_modulus", "Pa", 2.1e8, closed(1e3, 1e13), "beam Young's modulus E"),
            number("poisson_ratio", "-", 0.3, Range{-1.0, 0.5, false, false},
                   "beam Poisson's ratio nu"),
            number("nodes_x", "-", 20.0, Range{2.0, 80.0, true, true}, "EFG nodes along x"),
            number("nodes_y", "-", 4.0, Range{2.0, 16.0, true, true}, "EFG nodes along y"),
            number("gauss_order", "-", 4.0, Range{1.0, 8.0, true, true},
                   "Gauss points per cell and axis"),
            number("d_max", "-", 2.0, Range{1.0, 4.0, false, true},
                   "support half-width / node spacing"),
            choice("enforcement", {"penalty", "nitsche"}, "penalty",
                   "u = 0 at x = 0 by penalty (thesis) or Nitsche's method"),
            number("penalty_factor", "1/m", 1e5, positive(), "alpha / E (thesis 1e5)")
                .when("enforcement", {"penalty"}),
            number("disc_radius", "m", d.disc_radius, closed(1e-4, 10.0), "disc radius r"),
            number("disc_density", "kg/m^3", d.disc_density, closed(1.0, 1e5), "disc density"),
            number("disc_thickness", "m", d.disc_thickness, closed(1e-4, 10.0),
                   "disc mass = rho pi r^2 thickness (1: PFC2D's unit thickness)"),
            number("normal_stiffness", "N/m", d.normal_stiffness, closed(1.0, 1e12), "contact k_n"),
            number("shear_stiffness", "N/m", d.shear_stiffness, closed(1.0, 1e12),
                   "contact k_s (with friction > 0)"),
            number("friction", "-", d.friction, closed(0.0, 10.0),
                   "disc-beam Coulomb coefficient (thesis: none given; 0 frictionless)"),
            number("start_inset", "m", d.start_inset, non_negative(),
                   "the centroid's distance inside the beam end at release"),
            number("gravity", "m/s^2", d.gravity, closed(1e-3, 1e3), "g"),
            choice("beam_gravity", {"on", "off"}, "on",
                   "on: the beam weighs and starts in equilibrium under its weight"),
            choice("newmark", {"average", "thesis"}, "average",
                   "average acceleration (gamma 1/2, beta 1/4) or the thesis's 1.5 / 0.8"),
            number("efg_time_step", "s", d.efg_time_step, positive(), "EFG Newmark step Dt_E"),
            number("substeps", "-", double(d.substeps), Range{1.0, 1e5, true, true},
                   "DEM steps per EFG step (eq. 6.47)"),
            number("end_time", "s", d.end_time, Range{0.0, 10.0, false, true}, "simulated time"),
            choice("contact_velocity", {"polyline", "consistent", "thesis_linear"},
                   d.contact_velocity,
                   "v_H = sum phi_I(X_H) U'_I and the load Phi(X_H)^T F; eq. 6.40 on nodal "
                   "parameters; or the points' velocities and the load split along the segment"),
        });
}

namespace {

int whole(const Parameters& p, const std::string& name, const std::string& allowed) {
    const double v = p.number(name);
    if (v != std::floor(v)) p.reject(name, allowed);
    return int(v);
}

} // namespace

CantileverDiscSetup cantilever_disc_setup(const Parameters& p) {
    CantileverDiscSetup s;
    CantileverEfgParameters& b = s.beam;
    b.length = p.number("length");
    b.depth = p.number("depth");
    b.thickness = p.number("beam_thickness");
    b.density = p.number("beam_density");
    b.youngs_modulus = p.number("youngs_modulus");
    b.poisson_ratio = p.number("poisson_ratio");
    b.nodes_x = whole(p, "nodes_x", "whole numbers in [2, 80]");
    b.nodes_y = whole(p, "nodes_y", "whole numbers in [2, 16]");
    b.gauss_order = whole(p, "gauss_order", "whole numbers in [1, 8]");
    b.d_max = p.number("d_max");
    b.enforcement = p.choice("enforcement");
    if (b.enforcement == "penalty") b.penalty_factor = p.number("penalty_factor");
    b.load = 0.0;
    b.tip_mass = 0.0;
    s.disc_radius = p.number("disc_radius");
    s.disc_density = p.number("disc_density");
    s.disc_thickness = p.number("disc_thickness");
    s.normal_stiffness = p.number("normal_stiffness");
    s.shear_stiffness = p.number("shear_stiffness");
    s.friction = p.number("friction");
    s.start_inset = p.number("start_inset");
    if (!(s.start_inset < s.disc_radius))
        p.reject("start_inset", "[0, disc_radius = " + format_number(s.disc_radius) + ")");
    s.gravity = p.number("gravity");
    s.beam_gravity = p.choice("beam_gravity") == "on";
    if (p.choice("newmark") == "thesis") {
        s.newmark_gamma = 1.5; // thesis beta1 = 1.5, beta2 = 1.6 (Table 6-1, eq. 6.60-6.62)
        s.newmark_beta = 0.8;
    }
    s.efg_time_step = p.number("efg_time_step");
    s.substeps = whole(p, "substeps", "whole numbers in [1, 1e5]");
    s.end_time = p.number("end_time");
    s.contact_velocity = p.choice("contact_velocity");
    if (!(b.depth <= b.length))
        p.reject("depth", "[1e-3, length = " + format_number(b.length) + "]",
                 "a beam deeper than long is no cantilever for the beam oracles");
    if (!(s.disc_radius < 0.5 * b.length))
        p.reject("disc_radius", "(0, length / 2)", "the disc must fit on the beam's end");
    // The DEM substep against the disc's own contact spring (the EFG step against the
    // contact with the body, after the body is built: coupled_run.cpp): dt < 2 sqrt(m / k),
    // k the stiffer of the two springs.
    const double k = std::max(s.normal_stiffness, s.friction > 0 ? s.shear_stiffness : 0.0);
    const double dt_limit = 2.0 * std::sqrt(s.disc_mass() / k);
    if (!(s.efg_time_step / s.substeps < dt_limit))
        p.reject("efg_time_step",
                 "(0, " + format_number(dt_limit * s.substeps) +
                     ") with substeps = " + std::to_string(s.substeps),
                 "the DEM substep must stay below 2 sqrt(m/k) = " + format_number(dt_limit) + " s");
    if (!(s.end_time >= s.efg_time_step))
        p.reject("end_time", "[efg_time_step, 10]", "at least one EFG step");
    // A cap on the work: 1e6 EFG steps (the oracle samples each) and 1e7 DEM substeps.
    const double efg_steps = s.end_time / s.efg_time_step;
    if (!(efg_steps <= 1e6))
        p.reject("efg_time_step",
                 "[end_time / 1e6, ...) = [" + format_number(s.end_time / 1e6) + ", ...)",
                 "at most 1e6 EFG steps");
    if (!(efg_steps * s.substeps <= 1e7))
        p.reject("substeps", "[1, " + format_number(std::floor(1e7 / efg_steps)) + "]",
                 "at most 1e7 DEM substeps");
    return s;
}

namespace {

/// The outputs both engines give, in one order.
void put_common(CaseResult& r, double peak, double time_of_peak, std::optional<double> time_weight,
                double tip_max, double time_of_max) {
    r.output("peak_contact_force", peak);
    r.output("time_of_peak", time_of_peak);
    r.output("time_force_equals_weight", time_weight);
    r.output("tip_deflection_max", tip_max);
    r.output("time_of_max_deflection", time_of_max);
}

} // namespace

CaseInfo cantilever_disc_case_info() {
    CaseInfo info;
    info.parameters = cantilever_disc_parameters;
    info.run = [](const Parameters& p, const RunOptions&) {
        const CantileverDiscSetup s = cantilever_disc_setup(p);
        const CantileverDiscMeasurement m = run_cantilever_disc(s);
        CaseResult r;
        r.engine = "coupled";
        put_common(r, m.peak_contact_force, m.time_of_peak, m.time_force_equals_weight,
                   m.tip_deflection_max, m.time_of_max_deflection);
        r.output("centroid_past_end_time", m.centroid_past_end_time);
        r.output("fall_off_time", m.fall_off_time);
        r.output("separation_time", m.separation_time);
        r.output("interface_stable_step", m.interface_stable_step);
        r.output("energy_drift", m.energy_drift);
        r.output("interface_energy_error", m.interface_energy_error);
        r.output("algorithmic_loss", m.algorithmic_loss);
        r.output("efg_steps", double(m.efg_steps));
        r.output("dem_steps", double(m.dem_steps));
        r.series.push_back(m.history);
        if (!m.stress.rows.empty()) {
            r.series.push_back(m.stress);
            r.series.push_back(m.deflection_line);
        }
        r.wall_seconds = m.wall_seconds;
        if (!m.fall_off_time)
            r.notes.push_back("the disc stayed on the beam end to end_time (no fall-off)");
        return r;
    };
    info.oracle = [](const Parameters& p) {
        const CantileverDiscSetup s = cantilever_disc_setup(p);
        const auto start = std::chrono::steady_clock::now();
        const CantileverDiscOracle o = cantilever_disc_oracle(s);
        const CantileverDiscOracle eb = cantilever_disc_oracle(s, 12, BeamTheory::euler_bernoulli);
        CaseResult r;
        r.engine = "oracle";
        put_common(r, o.peak_contact_force, o.time_of_peak, o.time_force_equals_weight,
                   o.tip_deflection_max, o.time_of_max_deflection);
        r.output("first_period", o.first_period);
        r.output("euler_bernoulli_tip_deflection_max", eb.tip_deflection_max);
        r.output("euler_bernoulli_time_of_max_deflection", eb.time_of_max_deflection);
        r.output("euler_bernoulli_first_period", eb.first_period);
        r.series.push_back(o.history);
        r.notes.push_back("Timoshenko tip-mass cantilever under the suddenly applied weight, " +
                          std::to_string(o.modes) +
                          " modes (all below the cut-off): a rigid contact at the neutral axis; "
                          "euler_bernoulli_*: the same without shear deformation, 12 modes");
        r.wall_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return r;
    };
    return info;
}

} // namespace demefg::cases
