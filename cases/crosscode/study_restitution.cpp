// Study `crosscode.restitution` (issue 14, first step): LAMMPS on our restitution oracles.
//
// Experiment: one normal contact without gravity, a sphere on a rigid plane (`fix wall/gran`)
// and two equal spheres (a pair style), in every LAMMPS normal-contact/damping option whose
// documentation states its law (restitution_configs.hpp: the options, the documented
// formulas, the mapping of LAMMPS's coefficients to the oracles' inputs). LAMMPS's e is the
// relative normal velocity after the contact over the approach speed.
// The peer's own time-step error: LAMMPS integrates with velocity Verlet and evaluates the
// dashpot with the half-step velocity, a first-order method whose error in e also depends on
// where in a step the contact ends (the force jumps there), so one difference
// |e(dt) - e(dt/2)| can understate it. Each configuration runs at dt = t_c0/2000, dt/2 and
// dt/4 (t_c0 the undamped contact duration); the estimate for e(dt/4) is the larger of the
// two successive differences.
// Oracles: Kawaguchi et al. (1992) and Schwager & Poeschel (2007) for the linear spring-dashpot
// (full and no-tension), Antypov & Elliott (2011) for Hertz + Tsuji (and its no-tension map),
// the contact ODE (CVODE, rtol 1e-10) for Hertz with a delta^1/2 dashpot.
// Verdict: agrees when |e(dt/4) - e_oracle| <= 2 (dt error) + 1e-6 (the oracles' floor); a
// disagreement is a finding about the peer, never a failed check, and the study tries the
// other readings of the documentation to say which formula LAMMPS applies. Checks assert only
// what is ours: every run parsed or recorded as a failure, every oracle input valid.
// Labels: crosscode (skipped when LAMMPS is absent).
// Sample runs:
//   ./build/cases/demefg report --filter '^crosscode' --out out/crosscode
//   ctest --test-dir build -L crosscode --output-on-failure
#include "cases/crosscode/lammps_driver.hpp"
#include "cases/crosscode/restitution_configs.hpp"
#include "cases/framework/study.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

namespace demefg::cases {

using namespace crosscode;

namespace {

constexpr double steps_per_contact = 2000.0; // the coarsest dt = t_c0 / 2000
constexpr int dt_count = 3;                  // dt, dt/2, dt/4
constexpr double run_contact_times = 4.0;    // each run covers 4 t_c0 (zeta = 0.9: 2.3 t_c0)
constexpr double agreement_factor = 2.0;     // |error| <= 2 (dt error) + floor
constexpr double oracle_floor = 1e-6;        // the oracles' own error is below this

const char* geometry_name(Geometry g) {
    return g == Geometry::sphere_on_wall ? "wall" : "pair";
}

/// Damping levels: zeta of the reference dashpot, or for tsuji the e it is given.
std::vector<double> levels(const LammpsOption& o, bool quick) {
    if (o.takes_restitution())
        return quick ? std::vector<double>{0.3} : std::vector<double>{0.9, 0.6, 0.3, 0.1};
    if (quick) return {0.6};
    if (o.limit_damping) return {0.3, 0.6, 0.9}; // zeta = 0 has nothing to limit
    return {0.0, 0.3, 0.6, 0.9};
}

struct Comparison {
    Configuration configuration;
    OracleAnswer oracle;
    std::string oracle_failure;            ///< the oracle refused its input (a defect of ours)
    double dt = 0.0;                       ///< the coarsest step [s]
    std::array<PeerResult, dt_count> runs; ///< at dt, dt/2, dt/4
};

std::vector<Comparison> comparisons_to_run(bool quick) {
    std::vector<Comparison> comparisons;
    for (const LammpsOption& o : restitution_options())
        for (Geometry g : {Geometry::sphere_on_wall, Geometry::sphere_pair})
            for (double level : levels(o, quick)) {
                Comparison cmp;
                cmp.configuration = {o, g, level, Bead{}};
                try {
                    cmp.oracle = restitution_oracle(cmp.configuration);
                } catch (const std::exception& e) {
                    cmp.oracle_failure = e.what();
                }
                cmp.dt = contact_scales(cmp.configuration).contact_duration / steps_per_contact;
                comparisons.push_back(cmp);
            }
    return comparisons;
}

/// Runs every comparison's decks in LAMMPS and files the results back.
double run_in_lammps(const LammpsInstallation& lammps, std::vector<Comparison>& comparisons) {
    std::vector<LammpsDeck> decks;
    for (const Comparison& cmp : comparisons) {
        const double run_time =
            run_contact_times * contact_scales(cmp.configuration).contact_duration;
        for (int k = 0; k < dt_count; ++k)
            decks.push_back(restitution_deck(cmp.configuration, cmp.dt / (1 << k), run_time));
    }
    const std::filesystem::path scratch =
        std::filesystem::temp_directory_path() / ("demefg-crosscode-" + std::to_string(::getpid()));
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<PeerResult> results = run_lammps_decks(lammps, decks, scratch);
    const double seconds = seconds_since(t0);
    std::filesystem::remove_all(scratch);
    for (std::size_t i = 0; i < comparisons.size(); ++i)
        for (int k = 0; k < dt_count; ++k)
            comparisons[i].runs[k] = results[dt_count * i + k];
    return seconds;
}

std::string not_installed_line() {
    return "LAMMPS is not installed (neither lmp nor lmp_serial on PATH): the comparison did "
           "not run; `apt-get install lammps` enables it.";
}

/// A comparison's outcome: the three e values, or why there are none.
struct Outcome {
    std::string verdict;              ///< agrees / disagrees / no oracle / no rebound / peer error
    std::string failure;              ///< the peer's failure, or why there is no rebound
    std::array<double, dt_count> e{}; ///< at dt, dt/2, dt/4
    double dt_error = 0.0, error = 0.0;
    std::string explained_by; ///< the reading that reproduces a disagreement, if any
};

bool within_band(double e_peer, double e_oracle, double dt_error) {
    return std::abs(e_peer - e_oracle) <= agreement_factor * dt_error + oracle_floor;
}

Outcome outcome(const Comparison& cmp) {
    Outcome o;
    for (int k = 0; k < dt_count; ++k) {
        const PeerResult& r = cmp.runs[k];
        if (!r.ok()) {
            o.verdict = "peer error";
            o.failure = r.failure;
            return o;
        }
        const MeasuredRebound m = measured_rebound(cmp.configuration, r);
        if (!(m.separation > 0.0)) { // the law's outcome, not a failure of LAMMPS
            o.verdict = "no rebound by 4 t_c0";
            o.failure = "still in contact at the end of the run";
            return o;
        }
        o.e[k] = m.restitution;
    }
    o.dt_error = std::max(std::abs(o.e[0] - o.e[1]), std::abs(o.e[1] - o.e[2]));
    if (!cmp.oracle.available) {
        o.verdict = "no oracle";
        return o;
    }
    o.error = std::abs(o.e[2] - cmp.oracle.restitution);
    if (within_band(o.e[2], cmp.oracle.restitution, o.dt_error)) {
        o.verdict = "agrees within dt error";
        return o;
    }
    o.verdict = "disagrees";
    for (const Reading& r : alternative_readings(cmp.configuration)) {
        const OracleAnswer alternative = restitution_oracle(r.configuration);
        if (alternative.available && within_band(o.e[2], alternative.restitution, o.dt_error)) {
            o.explained_by = r.formula + " (e = " + fmt(alternative.restitution, "%.6f") + ")";
            break;
        }
    }
    return o;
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

/// Every run accounted for: parsed into numbers, or a failure with its reason and no number.
int accounted_runs(const std::vector<Comparison>& comparisons) {
    int n = 0;
    for (const Comparison& cmp : comparisons)
        for (const PeerResult& r : cmp.runs) {
            const bool parsed = r.ok() && !r.values.empty();
            const bool recorded = !r.ok() && r.values.empty();
            n += parsed || recorded ? 1 : 0;
        }
    return n;
}

bool oracle_input_valid(const Comparison& cmp) {
    return cmp.oracle_failure.empty() && (!cmp.oracle.available || (cmp.oracle.restitution >= 0.0 &&
                                                                    cmp.oracle.restitution <= 1.0));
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
    s.oracle = "Linear: Kawaguchi et al. (1992) e = exp(-zeta pi/sqrt(1-zeta^2)), with "
               "limit_damping Schwager & Poeschel (2007); Hertz + Tsuji dashpot alpha "
               "sqrt(m k_H) delta^1/4: Antypov & Elliott (2011), with limit_damping its "
               "no-tension map; Hertz + delta^1/2 dashpot: the contact ODE (CVODE, rtol "
               "1e-10). The documented law of each option and the mapping of its coefficients "
               "are in cases/crosscode/restitution_configs.hpp.";
    s.acceptance = "Checks (ours only): every LAMMPS run is parsed into finite numbers or "
                   "recorded as a failure; every oracle input is valid (e in [0, 1]). "
                   "Verdicts (findings, not checks): agrees when |e(dt/4) - e_oracle| <= 2 "
                   "max(|e(dt) - e(dt/2)|, |e(dt/2) - e(dt/4)|) + 1e-6, dt = t_c0/2000.";
    const auto lammps = find_lammps();
    if (!lammps) {
        std::cerr << "crosscode.restitution: " << not_installed_line() << "\n";
        s.discussion = not_installed_line();
        s.check("LAMMPS's absence is stated and nothing is run", true, not_installed_line());
        return s;
    }
    std::vector<Comparison> comparisons = comparisons_to_run(options.quick);
    const double peer_seconds = run_in_lammps(*lammps, comparisons);

    Table t;
    t.name = "crosscode_restitution_lammps";
    t.columns = {
        "peer",        "version",    "option",       "geometry",     "level (zeta, or e given)",
        "dt [s]",      "e_peer(dt)", "e_peer(dt/2)", "e_peer(dt/4)", "dt_error",
        "e_oracle",    "error",      "verdict",      "oracle law",   "explained by",
        "peer failure"};
    std::map<std::string, int> verdicts;
    std::map<std::string, int> no_rebound;                         // option -> configurations
    std::map<std::string, std::vector<std::string>> disagreements; // option -> cases
    double worst_dt_error = 0.0, worst_tsuji_gap = 0.0;
    std::string worst_tsuji;
    const Cell dash = std::string("-");
    for (const Comparison& cmp : comparisons) {
        const Configuration& c = cmp.configuration;
        const Outcome o = outcome(cmp);
        ++verdicts[o.verdict];
        const bool measured = o.verdict != "peer error" && o.verdict != "no rebound by 4 t_c0";
        const bool compared = o.verdict == "agrees within dt error" || o.verdict == "disagrees";
        const std::string law =
            cmp.oracle_failure.empty() ? cmp.oracle.law : "oracle refused: " + cmp.oracle_failure;
        t.add_row({std::string("LAMMPS"), lammps->version, c.option.name(),
                   std::string(geometry_name(c.geometry)), c.level, cmp.dt,
                   measured ? Cell{o.e[0]} : dash, measured ? Cell{o.e[1]} : dash,
                   measured ? Cell{o.e[2]} : dash, measured ? Cell{o.dt_error} : dash,
                   cmp.oracle.available ? Cell{cmp.oracle.restitution} : dash,
                   compared ? Cell{o.error} : dash, o.verdict, law,
                   o.explained_by.empty() ? dash : Cell{o.explained_by},
                   o.failure.empty() ? dash : Cell{o.failure}});
        if (measured) worst_dt_error = std::max(worst_dt_error, o.dt_error);
        if (measured && c.option.takes_restitution() &&
            std::abs(o.e[2] - c.level) > worst_tsuji_gap) {
            worst_tsuji_gap = std::abs(o.e[2] - c.level);
            worst_tsuji = c.option.name() + " (" + geometry_name(c.geometry) +
                          "): e = " + fmt(c.level) + " given, " + fmt(o.e[2], "%.4f") + " obtained";
        }
        if (o.verdict == "no rebound by 4 t_c0") ++no_rebound[c.option.name()];
        if (o.verdict == "disagrees")
            disagreements[c.option.name()].push_back(
                std::string(geometry_name(c.geometry)) + " level " + fmt(c.level) + ": e " +
                fmt(o.e[2], "%.5f") + " against " + fmt(cmp.oracle.restitution, "%.5f") +
                " (dt error " + fmt(o.dt_error, "%.1e") + ")" +
                (o.explained_by.empty() ? std::string(", no reading reproduces it")
                                        : ", reproduced by " + o.explained_by));
    }
    s.tables.push_back(t);

    const int configurations = static_cast<int>(comparisons.size());
    const int runs = dt_count * configurations;
    const int accounted = accounted_runs(comparisons);
    const int valid =
        static_cast<int>(std::count_if(comparisons.begin(), comparisons.end(), oracle_input_valid));
    s.check("every LAMMPS run is parsed into finite numbers or recorded as a failure",
            accounted == runs, std::to_string(accounted) + " of " + std::to_string(runs) + " runs");
    s.check("every oracle input is valid (the oracle answers with e in [0, 1], or has no law)",
            valid == configurations,
            std::to_string(valid) + " of " + std::to_string(configurations) + " configurations");

    std::string d = "LAMMPS " + lammps->version + " (" + lammps->executable.string() +
                    "): " + std::to_string(configurations) + " configurations, " +
                    std::to_string(runs) + " runs in " + fmt(peer_seconds, "%.1f") + " s.";
    for (const auto& [verdict, count] : verdicts)
        d += " " + verdict + ": " + std::to_string(count) + ";";
    d += " largest dt error estimate " + fmt(worst_dt_error) + ".";
    for (const auto& [option, cases] : disagreements) {
        d += "\n\nDisagreement, " + option + ":";
        for (const std::string& text : cases)
            d += " " + text + ";";
    }
    if (!no_rebound.empty()) {
        d += "\n\nNo rebound by 4 t_c0 (still in contact at the end of the run; not peer "
             "errors):";
        bool all_constant_dashpot_on_hertz = true;
        for (const auto& [option, count] : no_rebound) {
            d += " " + option + " (" + std::to_string(count) + ");";
            all_constant_dashpot_on_hertz =
                all_constant_dashpot_on_hertz && constant_dashpot_on_hertz(option);
        }
        if (all_constant_dashpot_on_hertz)
            d += " each is a constant dashpot on a Hertz spring without limit_damping, whose "
                 "tensile force c |v| outlasts the spring k_H delta^3/2 as delta -> 0 and can "
                 "hold the bodies together; our library has no oracle for that law.";
    }
    if (!worst_tsuji.empty())
        d += "\n\nDamping tsuji takes a restitution coefficient e, but LAMMPS applies the "
             "documented dashpot alpha(e) sqrt(m_eff k_n) with Tsuji's polynomial fit "
             "alpha(e), and that dashpot's restitution (our oracle, which LAMMPS matches) "
             "is not e: the largest gap is " +
             worst_tsuji + ".";
    s.discussion = d;
    return s;
}

} // namespace demefg::cases
