// Study — the energy ledger of a dense, multi-contact frictional assembly: a pour of
// polydisperse discs and spheres (cases/kernel/dem/pour.hpp: hooke + viscous dashpot +
// linear_history with its tangential dashpot + epsd rolling resistance, in a box of plane
// walls) over a fixed window in which the grains collide heavily, at dt = dt0, dt0/2, dt0/4
// with dt0 = 0.2 of the smallest contact's critical step. The balance error |E(t_end) - E(0)|
// of the ledger's total (stored + dissipated - boundary work) relative to the energy the run
// dissipated in the window (dashpots, slip, rolling) must fall as dt^2.
//
// Error model. The ledger books every dissipated and boundary term as a trapezoid of the
// contact's power between integer levels with the levels' velocities v^n = (v^{n-1/2} +
// v^{n+1/2})/2, and the kinetic energies at those velocities; for the leapfrog the change of
// (1/2) m |v^n|^2 equals the trapezoid of the work of the total force exactly, so what is left
// are the stored energies that the ledger takes as state functions rather than as
// trapezoids: gravity (-m g . x^n) and the springs. Inside a contact their mismatch is
// O(dt^2) and telescopes; at each opening and closing the first (last) half-trapezoid of a
// spring whose overlap is delta_1 in (0, |v| dt) misses (1/2) k delta_1 (|v| dt - delta_1), on
// average k (v dt)^2 / 12, i.e. (omega dt)^2/6 of the collision's (1/2) m_c v^2. With many
// collisions of random phase the total is a sum with a non-zero mean, and the balance error
// goes as dt^2 for every run even though the runs at different dt follow different
// trajectories (the pour is chaotic: trajectories differ beyond the first collisions).
//
// Sample runs:
//   demefg report --out /tmp/pour_rep --filter 'dem.pour'
#include "cases/framework/study.hpp"
#include "cases/kernel/dem/pour.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace demefg::cases {

namespace {

// dt0 = 0.2 dt_crit: omega dt0 <= 0.4 (dt_crit <= 2/omega), so (omega dt)^2 <= 0.16 and the
// O(dt^4) terms of the error (relative (omega dt)^2 to the leading one) bend the slope over
// dt0 ... dt0/2 by at most log(1.16)/log(4) ~ 0.1, and by 0.03 over dt0/2 ... dt0/4.
constexpr double coarsest_fraction = 0.2;
constexpr int refinements = 3; // dt0, dt0/2, dt0/4
constexpr double finest_fraction = coarsest_fraction / double(1 << (refinements - 1));

// The band on the least-squares order over dt0 ... dt0/4. The error is a sum over collisions
// whose number and phases differ between runs (different trajectories): with ~1e4 contact
// openings per run the relative scatter of the sum is ~ 1/sqrt(1e4) = 1 %, or 0.01/ln 2 =
// 0.015 on a slope over one halving; the O(dt^4) terms bend it by < 0.1 (above). A first-order
// term (a lagged velocity in a booked power, a missed closing half-trapezoid) would give 1,
// far outside; 0.3 around 2 leaves the scatter and the bend with room and excludes it.
constexpr double order_low = 1.7, order_high = 2.3;

/// Restitution of the linear spring with a viscous dashpot of ratio zeta whose contact lasts
/// while the overlap is positive (Kawaguchi et al. 1992; thesis eq. 4.1): e = exp(-zeta pi /
/// sqrt(1 - zeta^2)), zeta < 1.
double linear_restitution(double zeta) {
    return std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta));
}

// The finest relative error's bound from the error model: (omega dt)^2/6 of each collision's
// energy (1/2) m_c v_n^2, omega dt <= 2 x 0.05 = 0.1 at dt0/4, at the opening and again at the
// closing (x 2); each collision dissipates at least (1 - e^2) = 0.86 of that energy (zeta = 0.3,
// e = exp(-zeta pi / sqrt(1 - zeta^2)) = 0.37), so the collisions' energies summed are at most
// the energy dissipated / 0.86: 2 (0.1)^2/6 / 0.86 = 3.9e-3 of the energy dissipated. A
// first-order error, ~ omega dt = 0.1 of it, would exceed it.
double finest_bound() {
    const double omega_dt = 2.0 * finest_fraction;
    const double e = linear_restitution(pour_damping_ratio);
    return 2.0 * omega_dt * omega_dt / 6.0 / (1.0 - e * e);
}

struct Dimension {
    int dimension;
    Pour pour;
};

std::string series_name(int d) {
    return std::to_string(d) + "D";
}

double dissipated(const dem::EnergyLedger& e) {
    return e.dashpot + e.slip + e.rolling + e.body_damping;
}

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Every field of two ledgers identical bit for bit; `which` names the first that differs.
bool ledgers_identical(const dem::EnergyLedger& a, const dem::EnergyLedger& b, std::string& which) {
    const struct {
        const char* name;
        double x, y;
    } fields[] = {{"kinetic", a.kinetic, b.kinetic},
                  {"rotational", a.rotational, b.rotational},
                  {"potential", a.potential, b.potential},
                  {"strain", a.strain, b.strain},
                  {"tangential_strain", a.tangential_strain, b.tangential_strain},
                  {"rolling_strain", a.rolling_strain, b.rolling_strain},
                  {"dashpot", a.dashpot, b.dashpot},
                  {"slip", a.slip, b.slip},
                  {"rolling", a.rolling, b.rolling},
                  {"body_damping", a.body_damping, b.body_damping},
                  {"boundary_work", a.boundary_work, b.boundary_work},
                  {"total", a.total(), b.total()}};
    for (const auto& f : fields)
        if (!same_bits(f.x, f.y)) {
            which = f.name;
            return false;
        }
    return true;
}

} // namespace

Study dem_pour_energy(const StudyOptions&) {
    Study s;
    s.title = "The energy ledger of a frictional pour (discs and spheres)";
    s.question =
        "Does the energy ledger (kinetic, rotational, potential, normal, shear and rolling "
        "strain, dashpot, slip, rolling, body damping, boundary work) balance to second order "
        "in dt in a dense, multi-contact frictional assembly, with thousands of contacts "
        "opening and closing, sliding and sticking, for discs and spheres; and is a run "
        "reproducible bit for bit?";
    s.oracle = "Conservation of energy: E_total = stored + dissipated - boundary work is "
               "constant in exact arithmetic (dem/energy_ledger.hpp). No kernel output enters "
               "the expected value (0); the error is stated per joule the run dissipated in the "
               "window (dashpots, slip, rolling), the energy the contacts handled.";
    s.acceptance =
        "For each dimension: the observed (least-squares) order of the balance error "
        "over dt0, dt0/2, dt0/4 (dt0 = 0.2 dt_crit) in [1.7, 2.3]; the framework's "
        "tail rule at expected order 2; the finest error below 3.9e-3 of the energy "
        "dissipated (error model 2 (omega dt)^2/6 of the collision energies, at most the "
        "dissipated / (1 - e^2)); the run at dt0 repeated, "
        "and again with a different Verlet skin, gives the same ledger bit for bit.";

    // 2,000 discs (50 columns x 40 layers) for 0.04 s and 2,000 spheres (13 x 13 x 12) for
    // 0.03 s: windows in which the stirred grains collide throughout (1e4 - 2e4 contacts open
    // and close) and the lowest layers land and slide on the floor; the settling of the whole
    // column (~0.05 s more of falling) would not fit the study's budget of 30 s at three steps.
    const Dimension dimensions[] = {
        {2, Pour{.dimension = 2, .particles = 2000, .columns = 50, .window = 0.04}},
        {3, Pour{.dimension = 3, .particles = 2000, .columns = 13, .window = 0.03}}};
    Table t;
    t.name = "dem_pour_energy";
    t.columns = {"series",
                 "particles",
                 "dt [s]",
                 "dt/dt_crit",
                 "steps",
                 "contacts_end",
                 "contacts_max",
                 "sliding_end",
                 "sliding_max",
                 "rolling_mobilised_end",
                 "contacts_closed",
                 "available [J]",
                 "dissipated/available",
                 "balance_error [J]",
                 "error/dissipated",
                 "wall_s",
                 "particle_steps_per_s"};
    Table ledger;
    ledger.name = "dem_pour_energy_ledger";
    ledger.columns = {"series",
                      "dt/dt_crit",
                      "kinetic [J]",
                      "rotational [J]",
                      "potential_released [J]",
                      "strain [J]",
                      "tangential_strain [J]",
                      "rolling_strain [J]",
                      "dashpot [J]",
                      "slip [J]",
                      "rolling [J]",
                      "body_damping [J]",
                      "boundary_work [J]",
                      "total_start [J]",
                      "total_end [J]"};
    std::ostringstream notes;
    double total_seconds = 0;
    for (const Dimension& dim : dimensions) {
        const std::string series = series_name(dim.dimension);
        const double dt_crit = pour_critical_step(dim.dimension);
        std::vector<double> dt, relative;
        PourRun coarsest;
        long increments = 0; // ledger increments summed in the finest run
        for (int k = 0; k < refinements; ++k) {
            const double fraction = coarsest_fraction / double(1 << k);
            // The window a whole number of steps: dt = window / round(window / (fraction dt_c)).
            const double step =
                dim.pour.window / std::ceil(dim.pour.window / (fraction * dt_crit) - 1e-9);
            const PourRun r = pour_run(dim.pour, step);
            total_seconds += r.wall_seconds;
            if (k == 0) coarsest = r;
            const double error = std::abs(r.end.total() - r.start.total());
            dt.push_back(step);
            relative.push_back(error / dissipated(r.end));
            increments = r.steps * (r.particles + r.contacts_max);
            t.add_row({series, (long long)r.particles, step, step / dt_crit, (long long)r.steps,
                       (long long)r.contacts_end, (long long)r.contacts_max,
                       (long long)r.sliding_end, (long long)r.sliding_max,
                       (long long)r.rolling_mobilised_end, (long long)r.contacts_closed,
                       r.available_energy, dissipated(r.end) / r.available_energy, error,
                       relative.back(), r.wall_seconds,
                       double(r.particles) * double(r.steps) / r.wall_seconds});
            const dem::EnergyLedger& e = r.end;
            ledger.add_row({series, step / dt_crit, e.kinetic, e.rotational,
                            r.start.potential - e.potential, e.strain, e.tangential_strain,
                            e.rolling_strain, e.dashpot, e.slip, e.rolling, e.body_damping,
                            e.boundary_work, r.start.total(), e.total()});
        }
        // What double precision resolves: the totals are sums of `increments` terms, each of at
        // most the energy dissipated, with a rounding of eps each (worst case, relative).
        const double round_off = std::numeric_limits<double>::epsilon() * double(increments);
        s.convergence({series + " pour: ledger balance error / energy dissipated", dt, relative,
                       2.0, round_off, std::nullopt});
        const double order = observed_order(dt, relative);
        s.check(series + " pour: the least-squares order of the balance error over dt0 ... "
                         "dt0/4 lies in [1.7, 2.3]",
                order >= order_low && order <= order_high, "observed order " + fmt(order));
        s.check(series + " pour: the finest balance error is below 2 (omega dt)^2/6/(1 - e^2) = " +
                    fmt(finest_bound()) + " of the energy dissipated",
                relative.back() <= finest_bound(), "finest relative error " + fmt(relative.back()));
        // The coarsest run again, from a scene built afresh: the same ledger bit for bit (no
        // state outlives a run, no uninitialised read); and with the Verlet skin 0.5 instead of
        // 0.2 of r_min: other pair lists and rebuild steps, the same contacts in the same order,
        // so again bit for bit (the skin is a cost parameter only).
        const PourRun again = pour_run(dim.pour, dt.front());
        Pour wide = dim.pour;
        wide.skin_fraction = 0.5;
        const PourRun skin = pour_run(wide, dt.front());
        total_seconds += again.wall_seconds + skin.wall_seconds;
        std::string differs_again = "none", differs_skin = "none";
        const bool same_again = ledgers_identical(coarsest.end, again.end, differs_again);
        const bool same_skin = ledgers_identical(coarsest.end, skin.end, differs_skin);
        s.check(
            series + " pour: the run at dt0 repeated gives the same ledger bit for bit", same_again,
            "total " + fmt(coarsest.end.total(), "%.17g") + " and " +
                fmt(again.end.total(), "%.17g") + " J; first differing field: " + differs_again);
        s.check(series + " pour: the run at dt0 with the Verlet skin 0.5 r_min instead of 0.2 "
                         "gives the same ledger bit for bit",
                same_skin,
                "total " + fmt(coarsest.end.total(), "%.17g") + " and " +
                    fmt(skin.end.total(), "%.17g") + " J; first differing field: " + differs_skin);
        notes << series << ": " << coarsest.particles << " grains, window " << fmt(dim.pour.window)
              << " s, dt_crit " << fmt(dt_crit) << " s; balance errors per "
              << "energy dissipated " << fmt(relative[0]) << ", " << fmt(relative[1]) << ", "
              << fmt(relative[2]) << " at dt0, dt0/2, dt0/4, observed order " << fmt(order)
              << "; dissipated " << fmt(dissipated(coarsest.end) / coarsest.available_energy)
              << " of the available energy at dt0, " << coarsest.contacts_closed
              << " contacts closed in the window. ";
    }
    s.tables.push_back(t);
    s.tables.push_back(ledger);
    Figure f;
    f.name = "dem_pour_energy";
    f.title = "Pour: energy-ledger balance error against dt";
    f.xlabel = "dt [s]";
    f.ylabel = "|E(t_end) - E(0)| / energy dissipated";
    f.log_x = f.log_y = true;
    for (const Dimension& dim : dimensions) {
        const std::string series = series_name(dim.dimension);
        f.curves.push_back(
            {t.name, "dt [s]", "error/dissipated", series, "linespoints", "series", series});
    }
    s.figures.push_back(f);
    s.discussion = notes.str() + "Runs of the whole study: " + fmt(total_seconds) +
                   " s wall time. The walls are at rest and no body damping is set, so boundary "
                   "work and body damping are 0 by construction.";
    return s;
}

} // namespace demefg::cases
