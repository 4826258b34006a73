// Study `crosscode.yade_restitution` (issue 14): Yade on our restitution oracles.
//
// Experiment: one normal contact without gravity, a sphere on a wall (utils.wall, a fixed body)
// and two equal spheres, in Yade's linear visco-elastic law (ViscElMat,
// Ip2_ViscElMat_ViscElMat_ViscElPhys, Law2_ScGeom_ViscElPhys_Basic), given (kn, cn), given
// (tc, en) and given (young, poisson, en), for e = 0.9, 0.6, 0.3, 0.1 under the documented law
// (yade_restitution.hpp: the documented formulas and their mapping to the oracle). e is the
// relative normal velocity after the contact over the approach speed, at dt = t_c0/2000, dt/2, dt/4
// and dt/8; the dt error estimate and the verdict are comparison.hpp's (Yade's NewtonIntegrator is
// a leapfrog whose dashpot sees the half-step velocity: first order in e, as LAMMPS's). Oracle:
// Kawaguchi et al. (1992) for the documented full-tension linear spring-dashpot, and Schwager &
// Poeschel (2007) for the clipped one (young, poisson, en); on a disagreement the study tries the
// readings Yade's own issue tracker and code suggest (series springs, the wall given the sphere's
// mass, the force clipped at zero), then the clipped law with the K_n and C_n Yade's contact holds,
// and prints those over the documented ones. Checks assert only what is ours. Labels: crosscode
// (skipped when Yade is absent). Sample runs:
//   ./build/cases/demefg report --filter '^crosscode.yade' --out out/crosscode
//   ctest --test-dir build -R yade --output-on-failure
#include "cases/crosscode/comparison.hpp"
#include "cases/crosscode/yade_driver.hpp"
#include "cases/crosscode/yade_restitution.hpp"
#include "cases/framework/study.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace demefg::cases {

using namespace crosscode;

namespace {

/// Runs the comparisons' scripts in one Yade batch and files the results; the wall time [s].
double run_yade_comparisons(const PeerProgram& yade, std::vector<Comparison>& comparisons,
                            const std::vector<YadeConfiguration>& configurations) {
    return run_comparison_batch(comparisons, [&](const std::vector<ComparisonRun>& runs) {
        std::vector<YadeScript> scripts;
        for (const ComparisonRun& r : runs) {
            const auto i = static_cast<std::size_t>(r.comparison - comparisons.data());
            scripts.push_back(yade_script(configurations[i], r.dt, r.comparison->run_time));
        }
        const std::filesystem::path scratch = scratch_folder(yade.name);
        const std::vector<PeerResult> results = run_yade_scripts(yade, scripts, scratch);
        std::filesystem::remove_all(scratch);
        return results;
    });
}

/// The K_n and C_n of Yade's contact (ViscElPhys, finest run) over the documented ones, per
/// input and geometry: the trace of a disagreement to its coefficients.
std::string contact_coefficient_findings(const std::vector<YadeConfiguration>& configurations,
                                         const std::vector<Comparison>& comparisons) {
    struct Range {
        double low = std::numeric_limits<double>::infinity();
        double high = -std::numeric_limits<double>::infinity();
        void add(double x) {
            low = std::min(low, x);
            high = std::max(high, x);
        }
        std::string text() const {
            const bool one_value = high - low <= 1e-9 * std::abs(low); // round-off apart
            return one_value ? fmt(low, "%.6g") : fmt(low, "%.6g") + " to " + fmt(high, "%.6g");
        }
    };
    std::map<std::string, std::pair<Range, Range>> ratios; // input, geometry -> K, C ratios
    int missing = 0;
    for (std::size_t i = 0; i < comparisons.size(); ++i) {
        const auto& values = comparisons[i].runs[dt_count - 1].values;
        const YadeContact doc = documented_contact(configurations[i]);
        if (!values.contains("contact_kn") || !values.contains("contact_cn")) {
            ++missing;
            continue;
        }
        auto& [k, c] = ratios[std::string(yade_input_name(configurations[i].input)) + ", " +
                              geometry_name(configurations[i].geometry)];
        k.add(values.at("contact_kn") / doc.stiffness);
        if (doc.dashpot > 0.0) c.add(values.at("contact_cn") / doc.dashpot);
    }
    if (ratios.empty()) return {};
    std::string d = "\n\nThe contact's coefficients as Yade's ViscElPhys holds them (kn, cn, read "
                    "three steps into the contact), over the documented K_n, C_n:";
    for (const auto& [group, kc] : ratios)
        d += " " + group + ": K_n " + kc.first.text() + ", C_n " + kc.second.text() + ";";
    if (missing > 0)
        d += " (" + std::to_string(missing) + " configurations without the contact's values)";
    return d;
}

/// The last reading of each comparison: the clipped law with the K_n, C_n of Yade's contact
/// (finest run), where the script returned them.
void add_contact_readings(const std::vector<YadeConfiguration>& configurations,
                          std::vector<Comparison>& comparisons) {
    for (std::size_t i = 0; i < comparisons.size(); ++i) {
        const auto& values = comparisons[i].runs[dt_count - 1].values;
        if (!comparisons[i].oracle_failure.empty() || !values.contains("contact_kn") ||
            !values.contains("contact_cn") || !(values.at("contact_kn") > 0.0))
            continue;
        comparisons[i].readings.push_back(
            contact_reading(configurations[i], values.at("contact_kn"), values.at("contact_cn")));
    }
}

/// Whether a user would notice: the largest gap between the e the documented law gives and
/// the e Yade gives, per input.
std::string user_findings(const std::vector<Comparison>& comparisons,
                          const std::vector<Outcome>& outcomes) {
    std::map<std::string, std::pair<double, std::string>> worst; // option -> gap, text
    for (std::size_t i = 0; i < comparisons.size(); ++i) {
        const Comparison& c = comparisons[i];
        const Outcome& o = outcomes[i];
        if (o.verdict != "disagrees" || !c.oracle.available) continue;
        const double e = o.e[dt_count - 1];
        auto& [gap, text] = worst[c.option];
        if (std::abs(e - c.oracle.restitution) <= gap) continue;
        gap = std::abs(e - c.oracle.restitution);
        text = std::string(geometry_name(c.geometry)) + ", level " + fmt(c.level) +
               ": the documented law gives e = " + fmt(c.oracle.restitution, "%.4f") + ", Yade " +
               fmt(e, "%.4f");
    }
    if (worst.empty()) return {};
    std::string d = "\n\nWould a user notice? Largest gaps:";
    for (const auto& [option, gap_text] : worst)
        d += " " + option + " (" + gap_text.second + ");";
    return d;
}

} // namespace

Study crosscode_yade_restitution(const StudyOptions& options) {
    Study s;
    s.title = "Other codes against the oracles: Yade restitution";
    s.question = "In Yade's linear visco-elastic law (ViscElMat given kn, cn, or tc, en, or "
                 "young, poisson, en), does "
                 "the restitution coefficient Yade computes (sphere on a wall, two equal "
                 "spheres) agree with our oracle for the documented law within Yade's own "
                 "time-step error, and if not, which formula reproduces it?";
    s.oracle = "Kawaguchi et al. (1992) for the documented full-tension linear spring-dashpot "
               "(K_n = kn, C_n = cn for one material; Pournin et al. (2001)'s K_n, C_n from tc, "
               "en); Schwager & Poeschel (2007) for young, poisson, en (documented as solving "
               "their eq. 21: the force clipped at zero), and for the readings with the force "
               "clipped tried on a disagreement. The documented formulas and the mapping are in "
               "cases/crosscode/yade_restitution.hpp.";
    s.acceptance = "Checks (ours only): every Yade run is parsed into finite numbers or "
                   "recorded as a failure; every oracle input is valid (e in [0, 1]). "
                   "Verdicts (findings, not checks): agrees when |e(dt/8) - e_oracle| <= 2 "
                   "(the largest change of e over the three halvings of dt) + 1e-6, dt = "
                   "t_c0/2000.";
    const auto yade = find_yade();
    if (!yade) {
        const std::string line = not_installed_line("Yade", "yade", "yade");
        std::cerr << "crosscode.yade_restitution: " << line << "\n";
        s.discussion = line;
        s.check("Yade's absence is stated and nothing is run", true, line);
        return s;
    }
    const std::vector<double> restitutions =
        options.quick ? std::vector<double>{0.3} : std::vector<double>{0.9, 0.6, 0.3, 0.1};
    std::vector<YadeConfiguration> configurations;
    std::vector<Comparison> comparisons;
    for (YadeInput input : {YadeInput::stiffness_damping, YadeInput::time_restitution,
                            YadeInput::modulus_restitution})
        for (Geometry g : {Geometry::sphere_on_wall, Geometry::sphere_pair})
            for (double e : restitutions) {
                configurations.push_back({input, g, e, Bead{}});
                comparisons.push_back(yade_comparison(configurations.back()));
            }
    const double seconds = run_yade_comparisons(*yade, comparisons, configurations);
    add_contact_readings(configurations, comparisons);
    std::vector<Outcome> outcomes;
    for (const Comparison& c : comparisons)
        outcomes.push_back(outcome(c));
    s.tables.push_back(
        comparison_table("crosscode_restitution_yade", *yade, comparisons, outcomes));
    add_comparison_checks(s, "Yade", comparisons);
    s.discussion = verdict_findings(*yade, comparisons, outcomes, seconds) +
                   contact_coefficient_findings(configurations, comparisons) +
                   user_findings(comparisons, outcomes);
    return s;
}

} // namespace demefg::cases
