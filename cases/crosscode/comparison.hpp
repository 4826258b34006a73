// One peer configuration against our restitution oracle, whatever the peer: the physical
// inputs, the bead set-up common to every LAMMPS-family deck, the peer's e at dt ... dt/8,
// its own time-step error estimate and the verdict, and the study table they fill.
//
// The peer's time-step error: LAMMPS and LIGGGHTS integrate with velocity Verlet and evaluate
// the dashpot with the half-step velocity, a first-order method whose error in e also depends
// on where in a step the contact ends (the force jumps there), so one difference
// |e(dt) - e(dt/2)| can understate it (LIGGGHTS hooke, e = 0.9: three halvings of dt move e
// by 4e-6, 2e-6, then 1e-5). Each configuration runs at dt, dt/2, dt/4 and dt/8; the estimate
// for e(dt/8) is the largest of the three successive differences.
// Verdict: agrees when |e(dt/8) - e_oracle| <= 2 (dt error) + 1e-6 (the oracles' floor).
#pragma once

#include "cases/crosscode/lammps_driver.hpp"
#include "cases/framework/study.hpp"

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace demefg::cases::crosscode {

enum class Geometry { sphere_on_wall, sphere_pair };
const char* geometry_name(Geometry g); ///< "wall" or "pair"

/// The physical inputs shared by every configuration (SI).
struct Bead {
    double radius = 0.005;         ///< R [m]
    double density = 2600.0;       ///< [kg/m^3]
    double impact_speed = 1.0;     ///< relative normal speed V [m/s]
    double hooke_stiffness = 1e4;  ///< k_n of LAMMPS's linear options [N/m]
    double hertz_stiffness = 1e8;  ///< k_n of LAMMPS's gran/hertz/history, granular hertz [Pa]
    double youngs_modulus = 1.5e8; ///< E (Y) of the material models [Pa]
    double poisson_ratio = 0.3;    ///< nu of the material models
};
double bead_mass(const Bead& b); ///< rho 4/3 pi R^3 [kg]

/// Our oracle for the law a peer's documentation states, or none where our library has none.
struct OracleAnswer {
    bool available = false;
    double restitution = 0.0; ///< e
    std::string law;          ///< the oracle and its input, e.g. "Kawaguchi, zeta = 0.3"
    /// The oracle's body never leaves (the contact ODE finds no end by 1e3 contact times):
    /// a peer that shows no rebound agrees with it; `available` is then false.
    bool never_leaves = false;
};

inline constexpr int dt_count = 4; ///< dt, dt/2, dt/4, dt/8

struct Comparison {
    std::string option; ///< the peer's option, e.g. "gran/hooke limit_damping"
    Geometry geometry = Geometry::sphere_on_wall;
    double level = 0.0; ///< the damping level (zeta) or the e the peer is given
    Bead bead;
    OracleAnswer oracle;
    std::string oracle_failure; ///< the oracle refused its input (a defect of ours)
    /// Other readings of the documentation (formula, oracle under it), tried on a disagreement.
    std::vector<std::pair<std::string, OracleAnswer>> readings;
    double dt = 0.0;                       ///< the coarsest step [s]
    double run_time = 0.0;                 ///< each run's simulated time [s]
    std::array<PeerResult, dt_count> runs; ///< at dt, dt/2, dt/4, dt/8
};

/// The bead(s) of a LAMMPS-family deck after create_box: one sphere a gap above the plane z = 0,
/// moving down at V, or two spheres a gap apart about z = 0 approaching at V/2 each.
std::string bead_commands(Geometry g, const Bead& b, double gap);
/// The print command of the positions and velocities measured_rebound reads.
std::string rebound_print_command(Geometry g);
/// The box half-width that holds a run of `run_time` [m].
double box_extent(const Bead& b, double run_time);

/// e and the end separation [m] (> 0: the contact is over) from a deck's printed values.
struct MeasuredRebound {
    double restitution;
    double separation;
};
MeasuredRebound measured_rebound(Geometry g, const Bead& b, const PeerResult& result);

/// One run of a comparison: the comparison and the step it runs at [s].
struct ComparisonRun {
    const Comparison* comparison;
    double dt;
};
/// Runs every comparison at dt, dt/2, ..., dt/2^(dt_count-1) through `run_batch` (all runs in one
/// call, in that order, one result per run) and files the results into them; returns the wall
/// time of the batch [s]. Whatever the peer's input language.
double run_comparison_batch(
    std::vector<Comparison>& comparisons,
    const std::function<std::vector<PeerResult>(const std::vector<ComparisonRun>&)>& run_batch);

/// Runs the comparisons' decks (dt_count per comparison, from `deck(comparison, dt)`) in a
/// LAMMPS-family peer and files the results into them; returns the wall time [s].
double run_comparisons(const PeerProgram& peer, std::vector<Comparison>& comparisons,
                       const std::function<LammpsDeck(const Comparison&, double)>& deck);

/// The coarsest dt, t_c0 / 2000, and the run length 4 t_c0 (a contact at zeta = 0.9 lasts
/// 2.3 t_c0) of a comparison, from the undamped contact duration t_c0 [s].
void set_run_length(Comparison& c, double undamped_contact_duration);

struct Outcome {
    /// agrees / disagrees / no oracle / no rebound by 4 t_c0 / no rebound, as the oracle /
    /// peer error
    std::string verdict;
    std::string failure;              ///< the peer's failure, or why there is no rebound
    std::array<double, dt_count> e{}; ///< at dt, dt/2, dt/4, dt/8
    double dt_error = 0.0, error = 0.0;
    std::string explained_by; ///< the reading that reproduces a disagreement, if any
    bool measured() const {
        return verdict != "peer error" && verdict != no_rebound && verdict != no_rebound_agreed;
    }
    static constexpr const char* no_rebound = "no rebound by 4 t_c0";
    static constexpr const char* no_rebound_agreed = "no rebound, as the oracle";
};
Outcome outcome(const Comparison& c);

/// The study table (one row per comparison) and its outcomes, in order.
Table comparison_table(const std::string& name, const PeerProgram& peer,
                       const std::vector<Comparison>& comparisons,
                       const std::vector<Outcome>& outcomes);

/// The checks that are ours: every run parsed or recorded as a failure; every oracle input
/// valid.
void add_comparison_checks(Study& s, const std::string& peer_name,
                           const std::vector<Comparison>& comparisons);

/// The counts per verdict and every disagreement, with the reading that reproduces it.
std::string verdict_findings(const PeerProgram& peer, const std::vector<Comparison>& comparisons,
                             const std::vector<Outcome>& outcomes, double seconds);

/// The line a study prints (and the test's skip pattern matches) when its peer is absent.
std::string not_installed_line(const std::string& peer_name, const std::string& programs,
                               const std::string& package);

} // namespace demefg::cases::crosscode
