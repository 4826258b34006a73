// ============================================================================================
// Case `nine-disc` — thesis §6.4.2, Fig. 6-13 (Cundall & Strack 1979, rigid walls)
// --------------------------------------------------------------------------------------------
// Experiment: nine discs (r = 50, density 1000, unit thickness, k_n = k_s = 1.35e9) between
//   four rigid plane walls that move inward at the test's speed (Test 1: 0.12 for 40 cycles,
//   Test 2: 0.04 for 120, the same travel 0.0732) and then stop; both run to cycle 150 at
//   dt = 0.01525 with "damping coefficient 0.1". Compared: the normal force at contact C (discs
//   4 and 5) at every cycle. Consistent units without names, as the thesis gives them.
//
//     +-------top------+      discs numbered row by row from the top left:
//     | (1)  (2)  (3)  |         1 2 3
//     | (4)C (5)  (6)  |         4 5 6      C = the contact of discs 4 and 5
//     | (7)  (8)  (9)  |         7 8 9
//     +-----bottom-----+      (the thesis has no drawing: the 3 x 3 lattice touching in a
//                              300 x 300 box is this project's reading, stated in
//                              oracles/nine_disc/cundall_strack_nine_disc.hpp)
//
// Readings and assumptions (the oracle's header gives the evidence): walls frictionless
//   (with wall shear springs the lattice shears); "damping coefficient 0.1" as the contact
//   dashpot c = 0.1 k (damping=stiffness_proportional; the only reading that settles both
//   tests by cycle 150), or as Cundall & Strack's global damping alpha m (damping=global);
//   the disc friction coefficient is not given in the thesis: 0.5 by default (on the square
//   lattice no contact shears, so it never acts; layout=perturbed makes it act).
// layout=perturbed: radii r (1 + p u), u uniform in [-1, 1] from `seed` (portable generator);
//   each disc placed touching its left and upper neighbours (layout.cpp), the right and bottom
//   walls touching the outermost disc, so the reference layout is force-free and loading
//   engages the shear springs.
// left_wall=efg_plate (thesis §6.4.2.1-4, Fig. 6-12 to 6-18, Table 6-2): the left wall is the
//   EFG strip plate 50 x 300 x 1 (plate.hpp: plane stress, E = 2.1e14 by default, nu = 0.3,
//   rho = 2000, undamped, u = 0 on its top and bottom by penalty alpha = 1e5 E or Nitsche,
//   3 x 11 nodes), its right edge the EFG wall (core/coupling), stepped by the staggered
//   scheme with `substeps` cycles per Newmark step. Readings: the plate's supports move with
//   the left wall (plate_supports=moving: the thesis's Fig. 6-13 agrees with Cundall &
//   Strack's four moving walls, which a plate held in place could not: with the left side
//   fixed the force at C halves) and its displacement is relative to them (Table 6-2's fixed
//   nodes read 1e-13, not the wall's travel); the translation is kinematic (no inertial load
//   at the walls' start and stop). Newmark: the thesis's 1.5 / 0.8 by default; average
//   acceleration is refused with the contact dashpot (it grows: the stress test
//   nine_disc_plate_stability), allowed with damping=none or global. A step above the coupled
//   contact's estimate (coupling/interface_stability.hpp) is refused: E = 1e10 at the thesis's
//   step is. Outputs: force_C_*, disc4_vertical_max, ledger_drift, interface_stable_step,
//   interface_inverse_mass; series force_C, disc 4's vertical displacement (Fig. 6-14), the
//   plate's u_x at its 33 nodes at cycles 10, 40 and the last (Table 6-2, Fig. 6-18).
//   Study nine_disc.deformable: against the rigid-wall run as E grows (order 1 in 1/E).
// Oracles: square layout, the exact chain at every cycle (rows and columns are independent
//   chains of 3 masses, 4 springs and dashpots between the moving walls; matrix exponential,
//   oracles/nine_disc/chain_exact.hpp); any layout, the static equilibrium of the contact
//   spring network after the walls' travel (oracles/nine_disc/network_equilibrium.hpp; linear,
//   small displacements, no sliding) — the end state, against the kernel's last cycle.
// Outputs (both engines): force_C_end_of_loading (cycle = loading cycles; chain only),
//   force_C_final (last cycle; the network's static force for the perturbed layout),
//   max_tangential_ratio |F_t|/F_n over the final contacts; kernel: sliding_contact_cycles
//   (disc-disc contact-cycles held at the Coulomb cap) and last_sliding_cycle (-1: none),
//   ledger_drift; oracle:
//   network_zero_energy_modes (the gear modes of discs that may counter-rotate freely).
// Series: force_C against cycle; the final contact forces.
// Labels: verification (studies nine_disc.rigid_walls, nine_disc.perturbed).
// Sample runs:
//   demefg run nine-disc --set test=2
//   demefg run nine-disc --set left_wall=efg_plate --set plate_youngs_modulus=2.1e12
//   demefg run nine-disc --set layout=perturbed --set final_cycle=3000 --set seed=7
//   demefg oracle nine-disc --set layout=perturbed --set final_cycle=3000
// ============================================================================================
#include "cases/nine_disc/case.hpp"

#include "dem/stability.hpp"

#include <cmath>
#include <string>

namespace demefg::cases {

namespace nd = oracle::nine_disc;

Parameters nine_disc_parameters() {
    return Parameters(
        "nine-disc",
        {
            choice("test", {"1", "2"}, "1",
                   "1: walls at 0.12 for 40 cycles; 2: at 0.04 for 120 cycles"),
            number("wall_speed", "length/time", std::nullopt, positive(),
                   "each wall's inward speed (default: the test's)"),
            number("loading_cycles", "-", std::nullopt, Range{1.0, 5e4, true, true},
                   "cycles the walls move (default: the test's)"),
            number("final_cycle", "-", 150.0, Range{1.0, 5e4, true, true},
                   "the last cycle (one cycle is one time step; the exact chain oracle costs "
                   "about 20 us a cycle)"),
            choice("layout", {"square", "perturbed"}, "square",
                   "square: the 3 x 3 lattice touching in a 6 r box; perturbed: radii +-p r"),
            number("radius_perturbation", "-", 0.05, closed(0.0, 0.2),
                   "perturbed: p, the largest relative change of a radius")
                .when("layout", {"perturbed"}),
            number("seed", "-", 1.0, Range{0.0, 1.8e19, true, true},
                   "perturbed: seed of the radii (an integer)")
                .when("layout", {"perturbed"}),
            number("radius", "length", 50.0, positive(), "disc radius r (before perturbation)"),
            number("density", "mass/length^3", 1000.0, positive(), "disc density"),
            number("thickness", "length", 1.0, positive(), "disc thickness (mass per thickness)"),
            number("normal_stiffness", "force/length", 1.35e9, positive(), "k_n of a contact"),
            number("shear_stiffness", "force/length", 1.35e9, positive(), "k_s of a contact"),
            number("friction", "-", 0.5, non_negative(),
                   "disc-disc Coulomb coefficient (walls frictionless; 0: no shear springs)"),
            choice("damping", {"stiffness_proportional", "global", "none"},
                   "stiffness_proportional",
                   "c = beta k at every contact, or global -alpha m v on every disc, or none"),
            number("damping_coefficient", "-", 0.1, non_negative(),
                   "beta [time] or alpha [1/time] (\"damping coefficient 0.1\")")
                .when("damping", {"stiffness_proportional", "global"}),
            number("time_step", "time", 0.01525, positive(), "dt, one calculation cycle"),
            choice("left_wall", {"rigid", "efg_plate"}, "rigid",
                   "rigid: a plane; efg_plate: the deformable EFG plate of thesis §6.4.2 (square "
                   "layout)"),
            number("plate_youngs_modulus", "force/length^2", 2.1e14, closed(1e6, 1e17),
                   "plate E (thesis 2.1e14, 2.1e13, 2.1e12, 1e10)")
                .when("left_wall", {"efg_plate"}),
            number("plate_poisson_ratio", "-", 0.3, Range{-1.0, 0.5, false, false},
                   "plate nu (plane stress)")
                .when("left_wall", {"efg_plate"}),
            number("plate_density", "mass/length^3", 2000.0, positive(), "plate density")
                .when("left_wall", {"efg_plate"}),
            number("plate_width", "length", 50.0, positive(), "plate width L1 (height: the box's)")
                .when("left_wall", {"efg_plate"}),
            number("plate_thickness", "length", 1.0, positive(), "plate thickness D")
                .when("left_wall", {"efg_plate"}),
            number("plate_nodes_x", "-", 3.0, Range{2.0, 9.0, true, true},
                   "EFG nodes across the plate")
                .when("left_wall", {"efg_plate"}),
            number("plate_nodes_y", "-", 11.0, Range{2.0, 41.0, true, true},
                   "EFG nodes along the plate")
                .when("left_wall", {"efg_plate"}),
            choice("plate_enforcement", {"penalty", "nitsche"}, "penalty",
                   "u = 0 on the plate's top and bottom by penalty (thesis, alpha = 1e5 E) or "
                   "Nitsche (beta = 100 E / h)")
                .when("left_wall", {"efg_plate"}),
            choice("plate_supports", {"moving", "fixed"}, "moving",
                   "moving: the supports translate with the left wall (the plate rides along); "
                   "fixed: they stay")
                .when("left_wall", {"efg_plate"}),
            choice("contact_velocity", {"polyline", "consistent", "thesis_linear"}, "polyline",
                   "the plate's material velocity under a contact (coupling/efg_boundary.hpp)")
                .when("left_wall", {"efg_plate"}),
            choice("newmark", {"average", "thesis", "dissipative"}, "thesis",
                   "average acceleration (gamma 1/2, beta 1/4), the thesis's 1.5 / 0.8, or "
                   "gamma = newmark_gamma with beta = (gamma + 1/2)^2 / 4 (damps the unresolved "
                   "modes, first order)")
                .when("left_wall", {"efg_plate"}),
            number("newmark_gamma", "-", 0.6, Range{0.5, 2.0, false, true},
                   "dissipative: Newmark's gamma")
                .when("newmark", {"dissipative"}),
            number("substeps", "-", 1.0, Range{1.0, 150.0, true, true},
                   "DEM cycles per EFG step (divides final_cycle)")
                .when("left_wall", {"efg_plate"}),
        });
}

namespace {

int whole(const Parameters& p, const std::string& name, const std::string& allowed) {
    const double v = p.number(name);
    if (v != std::floor(v)) p.reject(name, allowed);
    return int(v);
}

/// The deformable variant's parameters (left_wall = efg_plate).
void set_plate(const Parameters& p, NineDiscSetup& s) {
    if (s.perturbed)
        p.reject("left_wall", "rigid with layout=perturbed",
                 "the plate's variant is the square "
                 "lattice's (thesis Fig. 6-12)");
    s.left_wall = NineDiscLeftWall::efg_plate;
    NineDiscPlateSetup& ps = s.plate;
    NineDiscPlateParameters& b = ps.plate;
    b.youngs_modulus = p.number("plate_youngs_modulus");
    b.poisson_ratio = p.number("plate_poisson_ratio");
    b.density = p.number("plate_density");
    b.width = p.number("plate_width");
    b.thickness = p.number("plate_thickness");
    // Caps 9 x 41 (the study's finest coupled plate): the setup prints nothing and stays
    // near 0.3 s, so a refusal of the step is the run's one line.
    b.nodes_x = whole(p, "plate_nodes_x", "whole numbers in [2, 9]");
    b.nodes_y = whole(p, "plate_nodes_y", "whole numbers in [2, 41]");
    b.enforcement = p.choice("plate_enforcement");
    ps.supports_move = p.choice("plate_supports") == "moving";
    ps.contact_velocity = p.choice("contact_velocity");
    if (p.choice("newmark") == "thesis") {
        ps.newmark_gamma = 1.5; // thesis beta1 = 1.5, beta2 = 1.6 (Table 6-1, eq. 6.60-6.62)
        ps.newmark_beta = 0.8;
    } else if (p.choice("newmark") == "dissipative") {
        ps.newmark_gamma = p.number("newmark_gamma");
        ps.newmark_beta = 0.25 * (ps.newmark_gamma + 0.5) * (ps.newmark_gamma + 0.5);
    }
    // Measured (stress test nine_disc_plate_stability): with the contact dashpot on, Newmark
    // without numerical damping (gamma = 1/2) keeps the plate's unresolved modes (omega Dt >>
    // 1, mapped to the Nyquist frequency), whose acceleration the dashpot reads through the
    // wall's velocity V_n + (Dt/2) A_n and feeds back: the force at C grows (x 4 by cycle 150
    // at E = 2.1e13); gamma = 0.55 still grows at E = 2.1e12; gamma >= 0.6 and the thesis's
    // 1.5 do not (E = 2.1e12 to 1e16, 1200 cycles).
    if (s.damping == NineDiscDamping::contact_stiffness_proportional && ps.newmark_gamma < 0.6)
        p.reject("newmark",
                 "thesis, or dissipative with newmark_gamma >= 0.6, with "
                 "damping=stiffness_proportional",
                 "with the contact dashpot, Newmark gamma = " + format_number(ps.newmark_gamma) +
                     " lets the plate's unresolved modes grow (measured in the stress test "
                     "nine_disc_plate_stability)");
    ps.substeps = whole(p, "substeps", "whole numbers in [1, 150]");
    if (s.block.final_cycle % ps.substeps != 0)
        p.reject("substeps", "divisors of final_cycle = " + std::to_string(s.block.final_cycle));
}

} // namespace

NineDiscSetup nine_disc_setup(const Parameters& p) {
    NineDiscSetup s;
    s.test = p.choice("test") == "2" ? nd::nine_disc_test_2 : nd::nine_disc_test_1;
    if (auto v = p.optional_number("wall_speed")) s.test.wall_speed = *v;
    if (auto n = p.optional_number("loading_cycles")) {
        if (*n != std::floor(*n)) p.reject("loading_cycles", "whole numbers in [1, 5e4]");
        s.test.loading_cycles = int(*n);
    }
    nd::NineDiscParameters& b = s.block;
    const double final_cycle = p.number("final_cycle");
    if (final_cycle != std::floor(final_cycle))
        p.reject("final_cycle", "whole numbers in [1, 5e4]");
    b.final_cycle = int(final_cycle);
    if (!(b.final_cycle >= s.test.loading_cycles))
        p.reject("final_cycle",
                 "[loading_cycles = " + std::to_string(s.test.loading_cycles) + ", 1e7]",
                 "the run must reach the walls' stop");
    b.radius = p.number("radius");
    b.density = p.number("density");
    b.thickness = p.number("thickness");
    b.normal_stiffness = p.number("normal_stiffness");
    b.shear_stiffness = p.number("shear_stiffness");
    b.time_step = p.number("time_step");
    s.friction = p.number("friction");
    const std::string damping = p.choice("damping");
    s.damping = damping == "global" ? NineDiscDamping::global_mass_proportional
                : damping == "none" ? NineDiscDamping::none
                                    : NineDiscDamping::contact_stiffness_proportional;
    b.damping_coefficient =
        s.damping == NineDiscDamping::none ? 0.0 : p.number("damping_coefficient");
    const double mass = b.density * M_PI * b.radius * b.radius * b.thickness;
    require_on_scale(p, "the disc mass", mass, "mass", {"radius", "density", "thickness"});
    s.perturbed = p.choice("layout") == "perturbed";
    if (s.perturbed) {
        s.radius_perturbation = p.number("radius_perturbation");
        const double seed = p.number("seed");
        if (seed != std::floor(seed)) p.reject("seed", "whole numbers in [0, 1.8e19]");
        s.seed = (unsigned long long)seed;
        s.layout = perturbed_nine_disc_layout(b.radius, s.radius_perturbation, s.seed);
    } else {
        s.layout = square_nine_disc_layout(b.radius);
    }
    // The undamped assembly's limit (Gershgorin): a disc has at most 4 contacts, so the
    // highest translational frequency of M^-1 K is below sqrt(8 k/m) (the smallest disc sets
    // m), and dt < 2 sqrt(m/(8 k)) is sufficient without dashpots. A dashpot lowers the limit;
    // the kernel checks every contact's own limit with its dashpot at every step, and a
    // blow-up stops the run with the step and the contact.
    double r_min = b.radius;
    for (double r : s.layout.radius)
        r_min = std::min(r_min, r);
    const double m_min = b.density * M_PI * r_min * r_min * b.thickness;
    const double k = std::max(b.normal_stiffness, b.shear_stiffness);
    const double limit = dem::critical_time_step(4.0 * k, 0.0, 0.5 * m_min);
    if (!(b.time_step < limit))
        p.reject("time_step", "(0, " + format_number(limit) + ")",
                 "the undamped assembly's stability bound 2 sqrt(m/(8 k)), the smallest disc");
    if (p.choice("left_wall") == "efg_plate") set_plate(p, s);
    const double travel = s.test.wall_speed * s.test.loading_cycles * b.time_step;
    if (!(travel <= 0.05 * r_min))
        throw UsageError("parameters wall_speed, loading_cycles and time_step give a wall travel " +
                         format_number(travel) + " above 0.05 of the smallest radius " +
                         format_number(r_min) +
                         ": the linear (small-displacement) oracles no longer apply");
    if (s.damping == NineDiscDamping::global_mass_proportional &&
        !(b.damping_coefficient * b.time_step < 2.0))
        p.reject("damping_coefficient", "[0, 2/time_step) for damping=global");
    return s;
}

namespace {

Table contact_table(const NineDiscMeasurement& m) {
    Table t;
    t.name = "nine_disc_contacts";
    t.columns = {"disc", "partner", "normal_x", "normal_y", "normal_force", "tangential_force"};
    for (const auto& c : m.contacts)
        t.add_row({(long long)(c.disc + 1),
                   c.wall ? std::string(c.partner == 0   ? "left wall"
                                        : c.partner == 1 ? "right wall"
                                        : c.partner == 2 ? "top wall"
                                                         : "bottom wall")
                          : "disc " + std::to_string(c.partner + 1),
                   c.normal.x(), c.normal.y(), c.normal_force, c.tangential_force});
    return t;
}

Table force_c_table(const NineDiscMeasurement& m) {
    Table t;
    t.name = "nine_disc_force_C";
    t.columns = {"cycle", "force_C"};
    for (std::size_t n = 0; n < m.force_c.size(); ++n)
        t.add_row({(long long)n, m.force_c[n]});
    return t;
}

std::optional<double> network_force_c(const NineDiscMeasurement& m) {
    for (const auto& c : m.contacts)
        if (!c.wall && std::min(c.disc, c.partner) == 3 && std::max(c.disc, c.partner) == 4)
            return c.normal_force;
    return std::nullopt;
}

Table disc4_table(const NineDiscMeasurement& m) {
    Table t;
    t.name = "nine_disc_disc4_vertical";
    t.columns = {"cycle", "disc4_vertical_displacement"};
    for (std::size_t n = 0; n < m.disc4_vertical.size(); ++n)
        t.add_row({(long long)n, m.disc4_vertical[n]});
    return t;
}

/// The deformable variant's run (coupled EFG-DE).
CaseResult plate_result(const NineDiscSetup& s) {
    const NineDiscMeasurement m = run_nine_disc_coupled(s);
    CaseResult r;
    r.engine = "efg-de";
    r.output("force_C_end_of_loading", m.force_c[std::size_t(s.test.loading_cycles)]);
    r.output("force_C_final", m.force_c.back());
    r.output("disc4_vertical_max", largest_magnitude(m.disc4_vertical));
    r.output("max_tangential_ratio", m.max_tangential_ratio);
    r.output("ledger_drift", m.ledger_drift);
    r.output("interface_stable_step", m.interface_stable_step);
    r.output("interface_inverse_mass", m.interface_inverse_mass);
    r.wall_seconds = m.wall_seconds;
    r.series.push_back(force_c_table(m));
    r.series.push_back(disc4_table(m));
    Table plate;
    plate.name = "nine_disc_plate_displacement";
    plate.columns = {"node"};
    for (const auto& snap : m.plate_snapshots)
        plate.columns.push_back("u_x_cycle_" + std::to_string(snap.cycle));
    if (!m.plate_snapshots.empty())
        for (std::size_t k = 0; k < m.plate_snapshots[0].displacement_x.size(); ++k) {
            std::vector<Cell> row(m.plate_snapshots.size() + 1);
            row[0] = (long long)(k + 1);
            for (std::size_t j = 0; j < m.plate_snapshots.size(); ++j)
                row[j + 1] = m.plate_snapshots[j].displacement_x[k];
            plate.add_row(std::move(row));
        }
    r.series.push_back(plate);
    r.series.push_back(contact_table(m));
    r.notes.push_back("plate displacements relative to its supports, nodes numbered column by "
                      "column from the left, each from the top (thesis Table 6-2's numbering, "
                      "this project's reading)");
    return r;
}

} // namespace

CaseInfo nine_disc_case_info() {
    CaseInfo info;
    info.parameters = nine_disc_parameters;
    info.run = [](const Parameters& p, const RunOptions&) {
        const NineDiscSetup s = nine_disc_setup(p);
        if (s.left_wall == NineDiscLeftWall::efg_plate) return plate_result(s);
        const NineDiscMeasurement m = run_nine_disc_dem(s);
        CaseResult r;
        r.engine = "dem";
        r.output("force_C_end_of_loading", m.force_c[std::size_t(s.test.loading_cycles)]);
        r.output("force_C_final", m.force_c.back());
        r.output("max_tangential_ratio", m.max_tangential_ratio);
        r.output("sliding_contact_cycles", double(m.sliding_contact_cycles));
        r.output("last_sliding_cycle", double(m.last_sliding_cycle));
        r.output("ledger_drift", m.ledger_drift);
        r.wall_seconds = m.wall_seconds;
        r.series.push_back(force_c_table(m));
        r.series.push_back(contact_table(m));
        if (m.sliding_contact_cycles > 0)
            r.notes.push_back("some disc-disc contact slid: the network equilibrium (no sliding) "
                              "does not describe the end state");
        return r;
    };
    info.oracle = [](const Parameters& p) {
        const NineDiscSetup s = nine_disc_setup(p);
        if (s.left_wall == NineDiscLeftWall::efg_plate && !s.plate.supports_move)
            p.reject("plate_supports", "moving for the oracle",
                     "the oracle is the rigid-wall limit E -> infinity of four moving walls");
        const NineDiscMeasurement m = run_nine_disc_oracle(s);
        CaseResult r;
        r.engine = "oracle";
        if (s.left_wall == NineDiscLeftWall::efg_plate)
            r.notes.push_back("left_wall=efg_plate: the oracle is the rigid-wall limit (E -> "
                              "infinity); the plate's effect falls as 1/E (study "
                              "nine_disc.deformable)");
        if (s.perturbed) {
            r.output("force_C_end_of_loading", std::nullopt);
            r.output("force_C_final", network_force_c(m));
            r.notes.push_back("perturbed layout: the static equilibrium of the contact spring "
                              "network after the walls' travel (the end state only)");
        } else {
            r.output("force_C_end_of_loading", m.force_c[std::size_t(s.test.loading_cycles)]);
            r.output("force_C_final", m.force_c.back());
            r.output("force_C_static", network_force_c(m));
            r.series.push_back(force_c_table(m));
            r.notes.push_back("square layout: the exact chain at every cycle; force_C_static is "
                              "the network equilibrium k_n travel / 2");
        }
        r.output("max_tangential_ratio", m.max_tangential_ratio);
        r.output("network_zero_energy_modes", double(m.zero_energy_modes));
        if (m.max_tangential_ratio > s.friction && s.friction > 0)
            r.warnings.push_back(
                "the network equilibrium needs |F_t|/F_n = " + fmt(m.max_tangential_ratio) +
                " above friction = " + p.text("friction") +
                ": some contact must slide and the static "
                "network does not apply");
        r.wall_seconds = m.wall_seconds;
        r.series.push_back(contact_table(m));
        return r;
    };
    return info;
}

} // namespace demefg::cases
