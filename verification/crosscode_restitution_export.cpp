// The restitution case's LAMMPS export run by LAMMPS (label crosscode; skipped when LAMMPS is
// absent): the exported deck reproduces the kernel's drop, step for step. Four drops: the
// thesis default (3D, linear viscous, zeta = 0.1, full), a 2D disc at zeta = 0.5 no_tension, a
// linear stiffness-proportional dashpot, and a Hertz spring with the stiffness-proportional
// dashpot, no_tension. The kernel's run (run_restitution_dem with its history) ends at the step
// n where the contact is over; LAMMPS runs the deck to that step (a full contact: its own halt
// must stop it there) and prints the bead's height and speed. Both integrate the same way
// (velocity Verlet gives the leapfrog's positions, both dashpots see the half-step velocity), so
// height and speed agree to round-off unless a constant is mapped wrongly (k, gamma_n, the mass,
// the start, g): any of those moves them by a fraction of the peak overlap and of V.
#define BOOST_TEST_MODULE crosscode_restitution_export
#include <boost/test/unit_test.hpp>

#include "verification/support/lammps_installed.hpp"
#include "verification/support/scratch.hpp"

#include "cases/framework/study.hpp"
#include "cases/restitution/case.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

namespace {

using namespace demefg;
using namespace demefg::cases;
namespace utf = boost::unit_test;
namespace fs = std::filesystem;

using demefg::verification::AnnounceAbsentLammps;
using demefg::verification::lammps;
BOOST_TEST_GLOBAL_FIXTURE(AnnounceAbsentLammps);

/// What the deck printed: "demefg-restitution step N z Z vz V" (y, vy in 2D), then
/// "demefg-restitution e E" once the bead is off the base.
struct Printed {
    long step = -1;
    double height = 0, speed = 0;
    std::optional<double> restitution;
};

Printed printed(const std::string& out) {
    const std::string state = "demefg-restitution step ", rebound = "demefg-restitution e ";
    const auto at = out.find(state);
    BOOST_REQUIRE_MESSAGE(at != std::string::npos, "LAMMPS said:\n" << out);
    std::istringstream line(out.substr(at + state.size()));
    Printed p;
    std::string name;
    line >> p.step >> name >> p.height >> name >> p.speed;
    BOOST_REQUIRE_MESSAGE(line, "not a state line; LAMMPS said:\n" << out);
    const auto e_at = out.find(rebound);
    if (e_at != std::string::npos) p.restitution = std::stod(out.substr(e_at + rebound.size()));
    return p;
}

void compare(const std::vector<std::pair<std::string, std::string>>& settings) {
    Parameters p = restitution_parameters();
    std::string label;
    for (const auto& [name, value] : settings) {
        p.set(name, value);
        label += " " + name + "=" + value;
    }
    const RestitutionSetup s = restitution_setup(p);
    Table history;
    DemControls controls;
    controls.record_history = true;
    const RestitutionMeasurement m = run_restitution_dem(s, controls, &history);
    // The kernel's last row is level n = steps - 1, where it found the contact over (or, for
    // no_tension, its force at zero): overlap and the integer-level velocity there.
    const auto& last = history.rows.back();
    const long n = m.steps - 1;
    const double height = s.radius - std::get<double>(last[1]);
    const double speed = std::get<double>(last[3]);

    const fs::path dir = demefg::verification::scratch_folder("crosscode_restitution_export");
    fs::create_directories(dir);
    for (const auto& f : restitution_lammps_export(p))
        std::ofstream(dir / f.name) << f.text;
    // A full contact must stop there by the deck's own halt; a no_tension one ends (force
    // zero) before the bead is off the base, so LAMMPS is told the step.
    const std::string steps = s.no_tension ? " -var max_steps " + std::to_string(n) : "";
    const std::string out = crosscode::command_output(
        "cd " + crosscode::shell_quoted(dir.string()) + " && OMP_NUM_THREADS=1 " +
        crosscode::shell_quoted(lammps()->executable.string()) + " -in in.restitution -log none" +
        steps);
    fs::remove_all(dir);
    const Printed l = printed(out);
    BOOST_TEST_MESSAGE(label << ": kernel e = " << m.restitution_coefficient << " at step " << n
                             << "; LAMMPS step " << l.step << ", height gap "
                             << std::abs(l.height - height) << " m, speed gap "
                             << std::abs(l.speed - speed) << " m/s, e = "
                             << (l.restitution ? std::to_string(*l.restitution) : "none"));
    BOOST_TEST(l.step == n);
    // Round-off over n steps (~100-1000): heights ~ r = 5 mm carry ~1e-18 m per step, speeds
    // ~ V = 2.6 m/s ~4e-16 m/s per step; 1e-12 m is 1e-8 of the peak overlap (~1e-4 m) and
    // 1e-9 V of the speed, where a wrong constant moves them by order one of those.
    BOOST_TEST(std::abs(l.height - height) <= 1e-12);
    BOOST_TEST(std::abs(l.speed - speed) <= 1e-9 * s.impact_speed);
    BOOST_TEST(l.restitution.has_value() == !s.no_tension); // no_tension: still overlapping
    if (!s.no_tension && l.restitution) {
        // The deck's e takes the speed back to zero overlap by free flight, sqrt(v^2 + 2 g h);
        // the kernel's by the leapfrog's flight inside the step (v^{n-1/2} - g (t - t_half)):
        // they differ by less than g dt / V (and are equal without gravity).
        BOOST_TEST(std::abs(*l.restitution - m.restitution_coefficient) <=
                   s.gravity * s.dt / s.impact_speed + 1e-12);
    }
}

} // namespace

BOOST_AUTO_TEST_CASE(the_exported_drop_moves_in_lammps_as_in_the_kernel,
                     *utf::description("four drops (linear viscous 3D and 2D no_tension, linear "
                                       "and Hertz stiffness-proportional): the bead's height "
                                       "within 1e-12 m and speed within 1e-9 V at the kernel's "
                                       "end of contact, at the same step") *
                         utf::precondition(demefg::verification::lammps_installed)) {
    compare({});
    compare({{"dimension", "2"}, {"damping_ratio", "0.5"}, {"tension", "no_tension"}});
    compare({{"dashpot", "stiffness_proportional"}, {"stiffness_damping", "2e-5"}});
    compare({{"model", "hertz"},
             {"dashpot", "stiffness_proportional"},
             {"stiffness_damping", "2e-5"},
             {"tension", "no_tension"}});
}
