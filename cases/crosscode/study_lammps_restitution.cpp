// Study `crosscode.restitution` (issue 14, first step): LAMMPS on our restitution oracles.
//
// Experiment: one normal contact without gravity, a sphere on a rigid plane (`fix wall/gran`)
// and two equal spheres (a pair style), in every LAMMPS normal-contact/damping option whose
// documentation states its law (lammps_restitution.hpp: the options, the documented
// formulas, the mapping of LAMMPS's coefficients to the oracles' inputs). LAMMPS's e is the
// relative normal velocity after the contact over the approach speed, at dt = t_c0/2000,
// dt/2, dt/4 and dt/8 (t_c0 the undamped contact duration); the dt error estimate and the
// verdict are comparison.hpp's.
//
// Oracles: Kawaguchi et al. (1992) and Schwager & Poeschel (2007) for the linear
// spring-dashpot (full and no-tension), Antypov & Elliott (2011) for Hertz + Tsuji (and its
// no-tension map), the contact ODE (CVODE, rtol 1e-10) for Hertz with a delta^1/2 dashpot.
// A disagreement is a finding about the peer, never a failed check; the study tries the
// other readings of the documentation to say which formula LAMMPS applies. Checks assert
// only what is ours: every run parsed or recorded as a failure, every oracle input valid.
//
// Labels: crosscode (skipped when LAMMPS is absent).
// Sample runs:
//   ./build/cases/demefg report --filter '^crosscode' --out out/crosscode
//   ctest --test-dir build -L crosscode --output-on-failure
#include "cases/crosscode/comparison.hpp"
#include "cases/crosscode/lammps_driver.hpp"
#include "cases/crosscode/lammps_restitution.hpp"
#include "cases/framework/study.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace demefg::cases {

using namespace crosscode;

namespace {

/// Damping levels: zeta of the reference dashpot, or for tsuji the e it is given.
std::vector<double> levels(const LammpsOption& o, bool quick) {
    if (o.takes_restitution())
        return quick ? std::vector<double>{0.3} : std::vector<double>{0.9, 0.6, 0.3, 0.1};
    if (quick) return {0.6};
    if (o.limit_damping) return {0.3, 0.6, 0.9}; // zeta = 0 has nothing to limit
    return {0.0, 0.3, 0.6, 0.9};
}

/// The option is a constant dashpot (damping velocity or mass_velocity) on a Hertz spring
/// with tension.
bool constant_dashpot_on_hertz(const std::string& option_name) {
    for (const LammpsOption& o : restitution_options())
        if (o.name() == option_name)
            return o.law() == NormalLaw::hertz && !o.limit_damping &&
                   (o.damping == "velocity" || o.damping == "mass_velocity");
    return false;
}

/// The configurations that ended in contact, and what they have in common.
std::string no_rebound_findings(const std::vector<Comparison>& comparisons,
                                const std::vector<Outcome>& outcomes) {
    std::map<std::string, int> no_rebound; // option -> configurations
    for (std::size_t i = 0; i < comparisons.size(); ++i)
        if (outcomes[i].verdict == Outcome::no_rebound ||
            outcomes[i].verdict == Outcome::no_rebound_agreed)
            ++no_rebound[comparisons[i].option];
    if (no_rebound.empty()) return {};
    std::string d = "\n\nNo rebound by 4 t_c0 (still in contact at the end of the run; not peer "
                    "errors):";
    bool all_constant_dashpot_on_hertz = true;
    for (const auto& [option, count] : no_rebound) {
        d += " " + option + " (" + std::to_string(count) + ");";
        all_constant_dashpot_on_hertz =
            all_constant_dashpot_on_hertz && constant_dashpot_on_hertz(option);
    }
    if (all_constant_dashpot_on_hertz)
        d += " each is a constant dashpot on a Hertz spring without limit_damping, whose "
             "tensile force c |v| outlasts the spring k_H delta^3/2 as delta -> 0 and can hold "
             "the bodies together.";
    int agreed = 0, total = 0;
    for (const auto& o : outcomes) {
        agreed += o.verdict == Outcome::no_rebound_agreed;
        total += o.verdict == Outcome::no_rebound_agreed || o.verdict == Outcome::no_rebound;
    }
    d += " The contact ODE with the same law (a constant dashpot on Hertz) finds no end of "
         "contact by 1e3 contact times on " +
         std::to_string(agreed) + " of these " + std::to_string(total) + " (verdict '" +
         Outcome::no_rebound_agreed +
         "'); on the others it rebounds after the "
         "run's 4 t_c0 or the law has no oracle.";
    return d;
}

/// Tsuji damping is given e: the largest gap between the e given and the e LAMMPS gives,
/// without and with limit_damping.
std::string tsuji_findings(const std::vector<Comparison>& comparisons,
                           const std::vector<Outcome>& outcomes) {
    std::string text;
    for (bool limited : {false, true}) {
        double worst_gap = 0.0;
        std::string worst;
        for (std::size_t i = 0; i < comparisons.size(); ++i) {
            const Comparison& c = comparisons[i];
            const Outcome& o = outcomes[i];
            const double e = o.e[dt_count - 1];
            if (!o.measured() || c.option.find("tsuji") == std::string::npos ||
                (c.option.find("limit_damping") != std::string::npos) != limited ||
                std::abs(e - c.level) <= worst_gap)
                continue;
            worst_gap = std::abs(e - c.level);
            worst = c.option + " (" + geometry_name(c.geometry) + "): e = " + fmt(c.level) +
                    " given, " + fmt(e, "%.4f") + " obtained";
        }
        if (!worst.empty()) text += (text.empty() ? "" : "; ") + worst;
    }
    if (text.empty()) return {};
    return "\n\nDamping tsuji takes a restitution coefficient e, but LAMMPS applies the "
           "documented dashpot alpha(e) sqrt(m_eff k_n) with Tsuji's polynomial fit alpha(e), "
           "and that dashpot's restitution (our oracle, which LAMMPS matches) is not e. The "
           "largest gaps, without and with limit_damping: " +
           text + ".";
}

} // namespace

Study crosscode_restitution(const StudyOptions& options) {
    Study s;
    s.title = "Other codes against the oracles: LAMMPS restitution";
    s.question = "In each LAMMPS normal-contact/damping option that documents its law, does "
                 "the restitution coefficient LAMMPS computes (sphere on a wall, two equal "
                 "spheres; linear and Hertz; damping ratio 0-0.9, tsuji e 0.1-0.9) agree with "
                 "our oracle for that law within LAMMPS's own time-step error? Where not, "
                 "which formula does LAMMPS apply?";
    s.oracle =
        "Linear: Kawaguchi et al. (1992) e = exp(-zeta pi/sqrt(1-zeta^2)), with "
        "limit_damping Schwager & Poeschel (2007); Hertz + Tsuji dashpot alpha "
        "sqrt(m k_H) delta^1/4: Antypov & Elliott (2011), with limit_damping its "
        "no-tension map; Hertz + delta^1/2 dashpot and Hertz + constant dashpot: the "
        "contact ODE (CVODE, rtol 1e-10; with a constant dashpot it may find that the "
        "body never leaves). The documented law of each option and the mapping of its coefficients "
        "are in cases/crosscode/lammps_restitution.hpp.";
    s.acceptance = "Checks (ours only): every LAMMPS run is parsed into finite numbers or "
                   "recorded as a failure; every oracle input is valid (e in [0, 1]). "
                   "Verdicts (findings, not checks): agrees when |e(dt/8) - e_oracle| <= 2 "
                   "(the largest change of e over the three halvings of dt) + 1e-6, dt = "
                   "t_c0/2000.";
    const auto lammps = find_lammps();
    if (!lammps) {
        const std::string line = not_installed_line("LAMMPS", "lmp and lmp_serial", "lammps");
        std::cerr << "crosscode.restitution: " << line << "\n";
        s.discussion = line;
        s.check("LAMMPS's absence is stated and nothing is run", true, line);
        return s;
    }
    std::vector<Configuration> configurations;
    std::vector<Comparison> comparisons;
    for (const LammpsOption& o : restitution_options())
        for (Geometry g : {Geometry::sphere_on_wall, Geometry::sphere_pair})
            for (double level : levels(o, options.quick)) {
                configurations.push_back({o, g, level, Bead{}});
                comparisons.push_back(lammps_comparison(configurations.back()));
            }
    const double seconds =
        run_comparisons(*lammps, comparisons, [&](const Comparison& c, double dt) {
            const std::size_t i = static_cast<std::size_t>(&c - comparisons.data());
            return restitution_deck(configurations[i], dt, c.run_time);
        });
    std::vector<Outcome> outcomes;
    for (const Comparison& c : comparisons)
        outcomes.push_back(outcome(c));
    s.tables.push_back(
        comparison_table("crosscode_restitution_lammps", *lammps, comparisons, outcomes));
    add_comparison_checks(s, "LAMMPS", comparisons);
    s.discussion = verdict_findings(*lammps, comparisons, outcomes, seconds) +
                   no_rebound_findings(comparisons, outcomes) +
                   tsuji_findings(comparisons, outcomes);
    return s;
}

} // namespace demefg::cases
