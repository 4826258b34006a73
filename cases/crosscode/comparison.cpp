// A peer configuration against our restitution oracle: see comparison.hpp.
#include "cases/crosscode/comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

namespace demefg::cases::crosscode {

namespace {

constexpr double agreement_factor = 2.0; // |error| <= 2 (dt error) + floor
constexpr double oracle_floor = 1e-6;    // the oracles' own error is below this

std::string number(double x) {
    return fmt(x, "%.17g");
}

bool within_band(double e_peer, double e_oracle, double dt_error) {
    return std::abs(e_peer - e_oracle) <= agreement_factor * dt_error + oracle_floor;
}

} // namespace

const char* geometry_name(Geometry g) {
    return g == Geometry::sphere_on_wall ? "wall" : "pair";
}

double bead_mass(const Bead& b) {
    return b.density * 4.0 / 3.0 * std::numbers::pi * std::pow(b.radius, 3);
}

std::string bead_commands(Geometry g, const Bead& b, double gap) {
    const double V = b.impact_speed, R = b.radius;
    std::string d;
    if (g == Geometry::sphere_on_wall) {
        d += "create_atoms 1 single 0 0 " + number(R + gap) + " units box\n";
    } else {
        d += "create_atoms 1 single 0 0 " + number(-(R + gap / 2)) + " units box\n";
        d += "create_atoms 1 single 0 0 " + number(R + gap / 2) + " units box\n";
    }
    d += "set atom * diameter " + number(2 * R) + " density " + number(b.density) + "\n";
    d += "velocity all set 0 0 0 units box\n";
    if (g == Geometry::sphere_on_wall)
        d += "set atom 1 vz " + number(-V) + "\n";
    else
        d += "set atom 1 vz " + number(V / 2) + "\nset atom 2 vz " + number(-V / 2) + "\n";
    return d;
}

std::string rebound_print_command(Geometry g) {
    return g == Geometry::sphere_on_wall
               ? print_result_command({{"v1", "vz[1]"}, {"z1", "z[1]"}})
               : print_result_command(
                     {{"v1", "vz[1]"}, {"v2", "vz[2]"}, {"z1", "z[1]"}, {"z2", "z[2]"}});
}

double box_extent(const Bead& b, double run_time) {
    return 3.0 * b.radius + b.impact_speed * run_time;
}

MeasuredRebound measured_rebound(Geometry g, const Bead& b, const PeerResult& result) {
    const double V = b.impact_speed, R = b.radius;
    const auto& v = result.values;
    if (g == Geometry::sphere_on_wall) // approached at -V
        return {v.at("v1") / V, v.at("z1") - R};
    return {(v.at("v2") - v.at("v1")) / V, v.at("z2") - v.at("z1") - 2.0 * R};
}

double run_comparison_batch(
    std::vector<Comparison>& comparisons,
    const std::function<std::vector<PeerResult>(const std::vector<ComparisonRun>&)>& run_batch) {
    std::vector<ComparisonRun> runs;
    for (const Comparison& c : comparisons)
        for (int k = 0; k < dt_count; ++k)
            runs.push_back({&c, c.dt / (1 << k)});
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<PeerResult> results = run_batch(runs);
    const double seconds = seconds_since(t0);
    if (results.size() != runs.size())
        throw std::logic_error("run_comparison_batch: " + std::to_string(results.size()) +
                               " results for " + std::to_string(runs.size()) + " runs");
    for (std::size_t i = 0; i < comparisons.size(); ++i)
        for (int k = 0; k < dt_count; ++k)
            comparisons[i].runs[k] = results[dt_count * i + k];
    return seconds;
}

double run_comparisons(const PeerProgram& peer, std::vector<Comparison>& comparisons,
                       const std::function<LammpsDeck(const Comparison&, double)>& deck) {
    return run_comparison_batch(comparisons, [&](const std::vector<ComparisonRun>& runs) {
        std::vector<LammpsDeck> decks;
        for (const ComparisonRun& r : runs)
            decks.push_back(deck(*r.comparison, r.dt));
        const std::filesystem::path scratch = scratch_folder(peer.name);
        const std::vector<PeerResult> results = run_lammps_decks(peer, decks, scratch);
        std::filesystem::remove_all(scratch);
        return results;
    });
}

void set_run_length(Comparison& c, double undamped_contact_duration) {
    constexpr double steps_per_contact = 2000.0;
    constexpr double run_contact_times = 4.0;
    c.dt = undamped_contact_duration / steps_per_contact;
    c.run_time = run_contact_times * undamped_contact_duration;
}

Outcome outcome(const Comparison& c) {
    Outcome o;
    for (int k = 0; k < dt_count; ++k) {
        const PeerResult& r = c.runs[k];
        if (!r.ok()) {
            o.verdict = "peer error";
            o.failure = r.failure;
            return o;
        }
        const MeasuredRebound m = measured_rebound(c.geometry, c.bead, r);
        if (!(m.separation > 0.0)) { // the law's outcome, not a failure of the peer
            o.verdict = c.oracle.never_leaves ? Outcome::no_rebound_agreed : Outcome::no_rebound;
            o.failure = "still in contact at the end of the run";
            return o;
        }
        o.e[k] = m.restitution;
    }
    for (int k = 0; k + 1 < dt_count; ++k)
        o.dt_error = std::max(o.dt_error, std::abs(o.e[k] - o.e[k + 1]));
    const double finest = o.e[dt_count - 1];
    if (c.oracle.never_leaves) {
        o.verdict = "disagrees";
        o.failure = "rebounds where the oracle's body never leaves";
        return o;
    }
    if (!c.oracle.available) {
        o.verdict = "no oracle";
        return o;
    }
    o.error = std::abs(finest - c.oracle.restitution);
    if (within_band(finest, c.oracle.restitution, o.dt_error)) {
        o.verdict = "agrees within dt error";
        return o;
    }
    o.verdict = "disagrees";
    for (const auto& [formula, answer] : c.readings)
        if (answer.available && within_band(finest, answer.restitution, o.dt_error)) {
            o.explained_by = formula + " (e = " + fmt(answer.restitution, "%.6f") + ")";
            break;
        }
    return o;
}

Table comparison_table(const std::string& name, const PeerProgram& peer,
                       const std::vector<Comparison>& comparisons,
                       const std::vector<Outcome>& outcomes) {
    Table t;
    t.name = name;
    t.columns = {"peer", "version", "option", "geometry", "level (zeta, or e given)", "dt [s]"};
    for (const char* dt : {"dt", "dt/2", "dt/4", "dt/8"})
        t.columns.push_back(std::string("e_peer(") + dt + ")");
    t.columns.insert(t.columns.end(), {"dt_error", "e_oracle", "error", "verdict", "oracle law",
                                       "explained by", "peer failure"});
    const Cell dash = std::string("-");
    for (std::size_t i = 0; i < comparisons.size(); ++i) {
        const Comparison& c = comparisons[i];
        const Outcome& o = outcomes[i];
        const bool measured = o.measured();
        const bool compared = o.verdict == "agrees within dt error" || o.verdict == "disagrees";
        const std::string law =
            c.oracle_failure.empty() ? c.oracle.law : "oracle refused: " + c.oracle_failure;
        std::vector<Cell> row = {peer.name, peer.version,
                                 c.option,  std::string(geometry_name(c.geometry)),
                                 c.level,   c.dt};
        for (double e : o.e)
            row.push_back(measured ? Cell{e} : dash);
        row.insert(row.end(), {measured ? Cell{o.dt_error} : dash,
                               c.oracle.available ? Cell{c.oracle.restitution} : dash,
                               compared ? Cell{o.error} : dash, o.verdict, law,
                               o.explained_by.empty() ? dash : Cell{o.explained_by},
                               o.failure.empty() ? dash : Cell{o.failure}});
        t.add_row(row);
    }
    return t;
}

void add_comparison_checks(Study& s, const std::string& peer_name,
                           const std::vector<Comparison>& comparisons) {
    int accounted = 0, valid = 0;
    for (const Comparison& c : comparisons) {
        for (const PeerResult& r : c.runs) {
            const bool parsed = r.ok() && !r.values.empty();
            const bool recorded = !r.ok() && r.values.empty();
            accounted += parsed || recorded ? 1 : 0;
        }
        const bool oracle_valid =
            c.oracle_failure.empty() &&
            (!c.oracle.available || (c.oracle.restitution >= 0.0 && c.oracle.restitution <= 1.0));
        valid += oracle_valid ? 1 : 0;
    }
    const int configurations = static_cast<int>(comparisons.size());
    const int runs = dt_count * configurations;
    s.check("every " + peer_name + " run is parsed into finite numbers or recorded as a failure",
            accounted == runs, std::to_string(accounted) + " of " + std::to_string(runs) + " runs");
    s.check("every oracle input is valid (the oracle answers with e in [0, 1], or has no law)",
            valid == configurations,
            std::to_string(valid) + " of " + std::to_string(configurations) + " configurations");
}

std::string verdict_findings(const PeerProgram& peer, const std::vector<Comparison>& comparisons,
                             const std::vector<Outcome>& outcomes, double seconds) {
    std::map<std::string, int> verdicts;
    std::map<std::string, std::vector<std::string>> disagreements; // option -> cases
    double worst_dt_error = 0.0;
    for (std::size_t i = 0; i < comparisons.size(); ++i) {
        const Comparison& c = comparisons[i];
        const Outcome& o = outcomes[i];
        ++verdicts[o.verdict];
        if (o.measured()) worst_dt_error = std::max(worst_dt_error, o.dt_error);
        if (o.verdict == "disagrees")
            disagreements[c.option].push_back(
                std::string(geometry_name(c.geometry)) + " level " + fmt(c.level) + ": e " +
                fmt(o.e[dt_count - 1], "%.5f") + " against " + fmt(c.oracle.restitution, "%.5f") +
                " (dt error " + fmt(o.dt_error, "%.1e") + ")" +
                (o.explained_by.empty() ? std::string(", no reading reproduces it")
                                        : ", reproduced by " + o.explained_by));
    }
    std::string d = peer.name + " " + peer.version + " (" + peer.executable.string() +
                    "): " + std::to_string(comparisons.size()) + " configurations, " +
                    std::to_string(dt_count * comparisons.size()) + " runs in " +
                    fmt(seconds, "%.1f") + " s.";
    for (const auto& [verdict, count] : verdicts)
        d += " " + verdict + ": " + std::to_string(count) + ";";
    d += " largest dt error estimate " + fmt(worst_dt_error) + ".";
    for (const auto& [option, cases] : disagreements) {
        d += "\n\nDisagreement, " + option + ":";
        for (const std::string& text : cases)
            d += " " + text + ";";
    }
    return d;
}

std::string not_installed_line(const std::string& peer_name, const std::string& programs,
                               const std::string& package) {
    return peer_name + " is not installed (" + programs +
           ": not found on PATH): the comparison did "
           "not run; `apt-get install " +
           package + "` enables it.";
}

} // namespace demefg::cases::crosscode
