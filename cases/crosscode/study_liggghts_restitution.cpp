// Study `crosscode.liggghts_restitution` (issue 14): LIGGGHTS on our restitution oracles.
//
// Experiment: one normal contact without gravity, a sphere on the plane z = 0 (`fix wall/gran`
// primitive) and two equal spheres (`pair_style gran`), in LIGGGHTS's `model hooke` and
// `model hertz`, limitForce off and on, each given e = 0.9, 0.6, 0.3, 0.1
// (liggghts_restitution.hpp: the documented formulas and their mapping to the oracles). e is
// the relative normal velocity after the contact over the approach speed, at dt = t_c0/2000,
// dt/2, dt/4 and dt/8; the dt error estimate and the verdict are comparison.hpp's.
// Oracles: Kawaguchi et al. (1992) and Schwager & Poeschel (2007) for hooke, Antypov & Elliott
// (2011) and its no-tension map for hertz. Checks assert only what is ours.
// Labels: crosscode (skipped when LIGGGHTS is absent).
// Sample runs:
//   ./build/cases/demefg report --filter '^crosscode' --out out/crosscode
//   ctest --test-dir build -L crosscode --output-on-failure
#include "cases/crosscode/comparison.hpp"
#include "cases/crosscode/lammps_driver.hpp"
#include "cases/crosscode/liggghts_restitution.hpp"
#include "cases/framework/study.hpp"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace demefg::cases {

using namespace crosscode;

namespace {

/// coefficientRestitution is given e: the largest gap between the e given and the e LIGGGHTS
/// gives, without and with limitForce.
std::string given_restitution_findings(const std::vector<Comparison>& comparisons,
                                       const std::vector<Outcome>& outcomes) {
    std::string text;
    bool limited_exceed = true; // every limitForce run rebounds above its e
    for (std::size_t i = 0; i < comparisons.size(); ++i)
        if (outcomes[i].measured() && comparisons[i].option.find("limitForce") != std::string::npos)
            limited_exceed = limited_exceed && outcomes[i].e[dt_count - 1] > comparisons[i].level;
    for (bool limited : {false, true}) {
        double worst_gap = -1.0;
        std::string worst;
        for (std::size_t i = 0; i < comparisons.size(); ++i) {
            const Comparison& c = comparisons[i];
            const Outcome& o = outcomes[i];
            const double e = o.e[dt_count - 1];
            if (!o.measured() || (c.option.find("limitForce") != std::string::npos) != limited ||
                std::abs(e - c.level) <= worst_gap)
                continue;
            worst_gap = std::abs(e - c.level);
            worst = std::string(limited ? "with" : "without") + " limitForce, " + c.option + " (" +
                    geometry_name(c.geometry) + "): e = " + fmt(c.level) + " given, " +
                    fmt(e, "%.5f") + " obtained";
        }
        if (!worst.empty()) text += (text.empty() ? "" : "; ") + worst;
    }
    if (text.empty()) return {};
    text = "\n\ncoefficientRestitution e against the e LIGGGHTS gives, largest gaps: " + text + ".";
    if (limited_exceed)
        text += " Every limitForce run rebounds above its e: limitForce clips the attractive end "
                "of the contact, which the damping derived from e does not account for (our "
                "no-tension oracle gives the same).";
    return text;
}

} // namespace

Study crosscode_liggghts_restitution(const StudyOptions& options) {
    Study s;
    s.title = "Other codes against the oracles: LIGGGHTS restitution";
    s.question = "In LIGGGHTS's hooke and hertz models (limitForce off and on), does the "
                 "restitution coefficient LIGGGHTS computes (sphere on a wall, two equal "
                 "spheres) agree with our oracle for the documented law within LIGGGHTS's own "
                 "time-step error, and with the e it is given?";
    s.oracle = "hooke: Kawaguchi et al. (1992), with limitForce Schwager & Poeschel (2007); "
               "hertz (Tsuji dashpot alpha sqrt(m k_H) delta^1/4): Antypov & Elliott (2011), "
               "with limitForce its no-tension map. The documented formulas and the mapping "
               "are in cases/crosscode/liggghts_restitution.hpp.";
    s.acceptance = "Checks (ours only): every LIGGGHTS run is parsed into finite numbers or "
                   "recorded as a failure; every oracle input is valid (e in [0, 1]). "
                   "Verdicts (findings, not checks): agrees when |e(dt/8) - e_oracle| <= 2 "
                   "(the largest change of e over the three halvings of dt) + 1e-6, dt = "
                   "t_c0/2000.";
    const auto liggghts = find_liggghts();
    if (!liggghts) {
        const std::string line = not_installed_line("LIGGGHTS", "liggghts", "liggghts");
        std::cerr << "crosscode.liggghts_restitution: " << line << "\n";
        s.discussion = line;
        s.check("LIGGGHTS's absence is stated and nothing is run", true, line);
        return s;
    }
    const std::vector<double> restitutions =
        options.quick ? std::vector<double>{0.3} : std::vector<double>{0.9, 0.6, 0.3, 0.1};
    std::vector<LiggghtsConfiguration> configurations;
    std::vector<Comparison> comparisons;
    for (const LiggghtsOption& o : liggghts_options())
        for (Geometry g : {Geometry::sphere_on_wall, Geometry::sphere_pair})
            for (double e : restitutions) {
                configurations.push_back({o, g, e, Bead{}});
                comparisons.push_back(liggghts_comparison(configurations.back()));
            }
    const double seconds =
        run_comparisons(*liggghts, comparisons, [&](const Comparison& c, double dt) {
            const std::size_t i = static_cast<std::size_t>(&c - comparisons.data());
            return liggghts_deck(configurations[i], dt, c.run_time);
        });
    std::vector<Outcome> outcomes;
    for (const Comparison& c : comparisons)
        outcomes.push_back(outcome(c));
    s.tables.push_back(
        comparison_table("crosscode_restitution_liggghts", *liggghts, comparisons, outcomes));
    add_comparison_checks(s, "LIGGGHTS", comparisons);
    s.discussion = verdict_findings(*liggghts, comparisons, outcomes, seconds) +
                   given_restitution_findings(comparisons, outcomes);
    return s;
}

} // namespace demefg::cases
