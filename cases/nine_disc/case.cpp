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
        });
}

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

} // namespace

CaseInfo nine_disc_case_info() {
    CaseInfo info;
    info.parameters = nine_disc_parameters;
    info.run = [](const Parameters& p, const RunOptions&) {
        const NineDiscSetup s = nine_disc_setup(p);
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
        const NineDiscMeasurement m = run_nine_disc_oracle(s);
        CaseResult r;
        r.engine = "oracle";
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
