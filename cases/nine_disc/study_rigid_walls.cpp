// Study — Cundall & Strack's nine-disc test (thesis §6.4.2, Fig. 6-13, rigid walls) through
// the kernel: the force at contact C at every cycle of both tests against the chain oracle,
// exact (matrix exponential) and under the kernel's own scheme, and the end state against the
// network equilibrium. With frictionless walls and a square lattice the rows and columns are
// independent chains (oracles/nine_disc), so the oracle is exact for this layout.
#include "cases/framework/study.hpp"
#include "cases/nine_disc/case.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demefg::cases {

namespace nd = oracle::nine_disc;

namespace {

NineDiscSetup square_setup(const nd::NineDiscParameters& p, const nd::NineDiscTest& test,
                           NineDiscDamping damping, double friction) {
    NineDiscSetup s;
    s.block = p;
    s.test = test;
    s.damping = damping;
    s.friction = friction;
    s.layout = square_nine_disc_layout(p.radius);
    return s;
}

} // namespace

Study nine_disc_rigid_walls(const StudyOptions&) {
    Study s;
    s.title = "Nine discs between rigid walls (Cundall & Strack 1979; thesis Fig. 6-13)";
    s.question = "Does the kernel reproduce the force at contact C of the nine-disc test at "
                 "every cycle, in both tests, and settle at the equilibrium force? Which part "
                 "of the difference to the exact motion is the time step's?";
    s.oracle = "The row through C as a chain of three discs between the moving walls "
               "(oracles/nine_disc): exactly by the matrix exponential; under the kernel's "
               "central-difference scheme with contacts acting while they overlap "
               "(TimeScheme::central_difference_detected); the static force k_n travel/2. "
               "Damping read as c = 0.1 k (the only reading that settles both tests, "
               "cundall_strack_nine_disc.hpp); global damping alpha = 0.1 as a second run.";
    s.acceptance = "Against the kernel's scheme: 1e-9 of F_eq at every cycle (round-off: the "
                   "kernel sums the forces of nine discs in another order). Against the exact "
                   "chain: 5 % of F_eq from cycle 3 (detected contacts close one cycle after "
                   "touching, C at cycle 2; then the scheme's first-order error, largest where "
                   "the walls stop) and 1e-3 at cycles 40, 120 and 150; F_C(150) within 1e-4 of "
                   "F_eq.";
    const nd::NineDiscParameters p;
    Table t;
    t.name = "dem_nine_disc";
    t.columns = {"series", "cycle", "kernel_force_C", "scheme_chain_force_C", "exact_force_C"};
    Table summary;
    summary.name = "dem_nine_disc_summary";
    summary.columns = {"test",
                       "damping",
                       "F_C(40)",
                       "F_C(120)",
                       "F_C(150)",
                       "F_eq",
                       "max_vs_scheme/F_eq",
                       "max_vs_exact/F_eq (cycles >= 3)",
                       "ledger_drift/boundary_work",
                       "kernel_wall_s"};
    std::ostringstream notes;
    for (const nd::NineDiscTest& test : {nd::nine_disc_test_1, nd::nine_disc_test_2}) {
        for (NineDiscDamping damping : {NineDiscDamping::contact_stiffness_proportional,
                                        NineDiscDamping::global_mass_proportional}) {
            const bool contact = damping == NineDiscDamping::contact_stiffness_proportional;
            const auto reading = contact ? nd::DampingReading::contact_stiffness_proportional
                                         : nd::DampingReading::global_mass_proportional;
            const NineDiscMeasurement k = run_nine_disc_dem(square_setup(p, test, damping, 0.0));
            const auto own = nd::contact_c_forces(
                p, nd::nine_disc_history(p, test, reading,
                                         nd::TimeScheme::central_difference_detected));
            const auto exact = nd::contact_c_forces(
                p, nd::nine_disc_history(p, test, reading, nd::TimeScheme::exact));
            const double f_eq = nd::nine_disc_equilibrium_force(p, test);
            const std::string series =
                std::string(test.name) + (contact ? ", c = 0.1 k" : ", global alpha = 0.1");
            double vs_own = 0, vs_exact = 0;
            for (std::size_t n = 0; n < k.force_c.size(); ++n) {
                t.add_row({series, (long long)n, k.force_c[n], own[n], exact[n]});
                vs_own = std::max(vs_own, std::abs(k.force_c[n] - own[n]) / f_eq);
                if (n >= 3) vs_exact = std::max(vs_exact, std::abs(k.force_c[n] - exact[n]) / f_eq);
            }
            summary.add_row({std::string(test.name),
                             std::string(contact ? "c = 0.1 k" : "alpha = 0.1"), k.force_c[40],
                             k.force_c[120], k.force_c[150], f_eq, vs_own, vs_exact,
                             *k.ledger_drift, k.wall_seconds});
            std::ostringstream d;
            d << vs_own << " of F_eq";
            s.check(series + ": the force at C equals the chain under the kernel's scheme to 1e-9 "
                             "of F_eq at every cycle",
                    vs_own <= 1e-9, d.str());
            if (contact) {
                std::ostringstream e;
                e << vs_exact << " of F_eq";
                s.check(series + ": within 5 % of the exact chain from cycle 3", vs_exact <= 0.05,
                        e.str());
                for (std::size_t n : {std::size_t(40), std::size_t(120), std::size_t(150)}) {
                    std::ostringstream c;
                    c << "kernel " << k.force_c[n] << ", exact " << exact[n];
                    s.check(series + ": within 1e-3 of F_eq of the exact chain at cycle " +
                                std::to_string(n),
                            std::abs(k.force_c[n] - exact[n]) <= 1e-3 * f_eq, c.str());
                }
                // Friction on (mu = 0.5, shear springs k_s at the disc contacts): on the square
                // lattice between frictionless walls no contact shears, so the force at C is
                // the frictionless one but for round-off (1e-9 of F_eq as above).
                const NineDiscMeasurement f =
                    run_nine_disc_dem(square_setup(p, test, damping, 0.5));
                double vs_frictionless = 0;
                for (std::size_t n = 0; n < k.force_c.size(); ++n)
                    vs_frictionless =
                        std::max(vs_frictionless, std::abs(f.force_c[n] - k.force_c[n]) / f_eq);
                std::ostringstream w;
                w << vs_frictionless << " of F_eq; max |F_t|/F_n " << f.max_tangential_ratio
                  << ", contact-cycles sliding " << f.sliding_contact_cycles;
                s.check(series + ": with friction 0.5 the force at C is the frictionless one "
                                 "(no contact shears)",
                        vs_frictionless <= 1e-9 && f.sliding_contact_cycles == 0, w.str());
                std::ostringstream q;
                q << "F_C(150) " << k.force_c[150] << ", F_eq " << f_eq;
                s.check(series + ": F_C(150) within 1e-4 of the equilibrium force k_n travel/2",
                        std::abs(k.force_c[150] - f_eq) <= 1e-4 * f_eq, q.str());
            }
            notes << series << ": F_C(40) " << k.force_c[40] << ", F_C(120) " << k.force_c[120]
                  << ", F_C(150) " << k.force_c[150] << "; ";
        }
    }
    s.tables.push_back(summary);
    s.tables.push_back(t);
    Figure f;
    f.name = "dem_nine_disc";
    f.title = "Nine discs: normal force at contact C (thesis Fig. 6-13), c = 0.1 k";
    f.xlabel = "cycle";
    f.ylabel = "force at C";
    for (const char* series : {"Test 1, c = 0.1 k", "Test 2, c = 0.1 k"}) {
        f.curves.push_back({t.name, "cycle", "kernel_force_C", std::string(series) + " kernel",
                            "lines", "series", series});
        f.curves.push_back({t.name, "cycle", "exact_force_C", std::string(series) + " exact",
                            "lines", "series", series});
    }
    s.figures.push_back(f);
    s.discussion =
        notes.str() +
        "Under c = 0.1 k both tests load to the static force plus the dashpots' share of the "
        "compression rate (F_eq + beta k V/2) and relax to F_eq = k_n travel/2 by cycle 150, as "
        "the thesis says its curves approach an equilibrium. Global damping alpha = 0.1 leaves "
        "them oscillating (the oracle's damping discussion); the kernel follows its own scheme "
        "there too. The ledger drift is relative to the walls' work at the thesis's coarse step "
        "(dt = T/10 of one disc on one spring).";
    return s;
}

} // namespace demefg::cases
