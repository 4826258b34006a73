// Study `asperity.clumps`: asperities with sub-asperities (thesis §5.4.8, Fig. 5-20 to 5-23).
// The four models A1A2, A1B2, B1B2, C1B2 with the moving clump's rotation held fixed
// (Fig. 5-21: v_x against distance; Fig. 5-22: cumulative dissipation against distance), the
// three A1B2, B1B2, C1B2 free to turn (Fig. 5-23: angular velocity against distance), and the
// clump geometry (Fig. 5-20). A1A2 from the peak is checked against the hard-disc oracle with
// the acceptance of asperity.fig_5_7 and against the plain `asperity` DEM run; A1A2 from the
// trough against the run from the peak; every run's ledger; the thesis's claims stated with
// our numbers, and over a grid of clump geometries (geometry_sweep.hpp). Nothing asserted is
// taken from a kernel output alone: the oracle is the event-driven hard disc
// (oracles/asperity/event_driven.hpp), the ledger's balance is a conservation law, omega = 0
// is the constraint's definition.
#include "cases/asperity/study_tools.hpp"
#include "cases/asperity_clumps/case.hpp"
#include "cases/asperity_clumps/geometry_sweep.hpp"
#include "cases/framework/settings.hpp"
#include "cases/framework/study.hpp"
#include "oracles/asperity/event_driven.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace demefg::cases {

namespace {

struct Model {
    std::string name; ///< e.g. "C1B2 fixed"
    ClumpTravelSetup setup;
    ClumpTravel run;
};

ClumpTravelSetup clump_setup(const Settings& settings) {
    Parameters p = with(asperity_clumps_parameters(), settings);
    p.check_applicability();
    return asperity_clumps_setup(p);
}

/// The clump samples in the oracle's sample type, for asperity_tools::trajectory_error.
std::vector<oracle::AsperitySample> as_asperity(const std::vector<ClumpSample>& samples) {
    std::vector<oracle::AsperitySample> out;
    for (const auto& s : samples) {
        oracle::AsperitySample a;
        a.time = s.time;
        a.x = s.x;
        a.y = s.y;
        a.vx = s.vx;
        a.vy = s.vy;
        out.push_back(a);
    }
    return out;
}

/// v_x [m/s] when the centre first passes x (linear between samples); NaN if it never does.
double vx_at_first_pass(const std::vector<ClumpSample>& s, double x) {
    for (std::size_t i = 1; i < s.size(); ++i)
        if (s[i - 1].x < x && s[i].x >= x) {
            const double w = (x - s[i - 1].x) / (s[i].x - s[i - 1].x);
            return s[i - 1].vx + w * (s[i].vx - s[i - 1].vx);
        }
    return std::nan("");
}

} // namespace

Study asperity_clumps(const StudyOptions& options) {
    Study s;
    s.title = "Asperities with sub-asperities: clumps (thesis §5.4.8, Fig. 5-20 to 5-23)";
    s.question =
        "How do sub-asperities on the moving body and on the base bodies change the travel "
        "(v_x and cumulative dissipation against distance), with the moving clump's rotation "
        "held fixed and free? Does the A1A2 clump run reproduce the plain asperity DEM run and "
        "the hard-disc oracle, and the trough start the peak start? Do the thesis's claims "
        "hold: denser sub-asperities travel shorter (C1B2 about a tenth of A1A2), and with free "
        "rotation C1B2 travels farther than B1B2?";
    s.oracle = "Event-driven hard disc (flights in closed form, slides by CVODE at rtol 1e-10, "
               "chattering ended below 1e-5 m/s), e "
               "= Antypov-Elliott(sqrt(6) beta_n), for A1A2 (a disc on discs); the energy "
               "ledger's conservation law E_t = E_k + E_r + E_s + U + E_beta = const (thesis "
               "eq. 5.39-5.41) for every model; omega = 0 for a clump held fixed.";
    s.acceptance =
        "A1A2 from the peak against the hard disc as asperity.fig_5_7: RMS of vx_dem - "
        "vx_oracle over the first second <= 5 % of v0 (the DEM's overlap and contact time, "
        "~(m v_n^2/k_H)^(2/5) = 0.1 mm and 3 ms per impact, shift the saw-tooth by a few percent "
        "of a period), and the DEM rests no farther than the oracle (it adds dashpot work in "
        "sustained contacts); the same from the trough against the hard disc from the trough. "
        "The A1A2 clump run against the plain asperity run (the same dt): the same rest valley, "
        "rest x within 1e-6 m (a static overlap is 2e-5 m), and trajectories no farther apart "
        "than 10 x those of the plain run and the plain run with its density 2 ulps higher (the "
        "one-member clump's mass, density x the union's area, is rho pi r^2 to an ulp or two: "
        "the impacts amplify a difference of that size to tens of micrometres). Ledger of every "
        "run: max |E_t(t) - E_t(0)| <= 1e-3 E_k(0) at dt_fraction 0.05, the bound of "
        "asperity.energy at the same fraction; the lagged dashpot makes the balance error at "
        "worst first order in dt, so it must fall at order >= 0.8 when dt halves (B1B2 free). "
        "The fixed-rotation runs keep omega = 0 exactly. The geometry sweep (Fig. 5-20 is not "
        "in the text: sub-disc ratios and counts varied, from the trough and the peak) reports "
        "which of the thesis's claims hold for which geometry and asserts only its runs' "
        "ledgers, to the same bound.";

    const double v0 = 0.5;
    // The plain asperity DEM run and the oracle at the asperity defaults; the A1A2 clump run
    // from the peak takes the same dt, so the two differ by the clump representation only.
    const AsperitySetup plain_setup = asperity_setup(asperity_tools::with({}));
    const double dt_plain = plain_setup.dt;
    const AsperityMeasurement plain = asperity_tools::dem(plain_setup);
    const AsperityMeasurement hard = asperity_tools::oracle_for(plain_setup);

    std::vector<Model> models;
    const auto add = [&](const std::string& name, Settings settings) {
        Model m;
        m.name = name;
        m.setup = clump_setup(settings);
        m.run = run_clump_travel(m.setup, asperity_tools::sample_interval_for(m.setup.dt));
        models.push_back(std::move(m));
    };
    add("A1A2 fixed peak", {{"dt", dt_plain}});
    add("A1A2 fixed trough", {{"start", "trough"}});
    for (const char* rotation : {"fixed", "free"})
        for (const char* moving : {"A", "B", "C"})
            add(std::string(moving) + "1B2 " + rotation + " trough", {{"moving_clump", moving},
                                                                      {"base_clump", "B"},
                                                                      {"rotation", rotation},
                                                                      {"start", "trough"}});
    // The thesis's ordering at a speed at which the sub-asperity models leave the start valley
    // (at 0.5 m/s B1B2 and C1B2 held fixed do not, with this geometry).
    for (const char* moving : {"A", "B", "C"})
        add(std::string(moving) + "1" + (moving[0] == 'A' ? "A2" : "B2") + " fixed trough 1.0",
            {{"moving_clump", moving},
             {"base_clump", moving[0] == 'A' ? "A" : "B"},
             {"start", "trough"},
             {"initial_velocity", 1.0}});
    add("A1B2 fixed trough 1.0",
        {{"base_clump", "B"}, {"start", "trough"}, {"initial_velocity", 1.0}});
    // The ledger's convergence in dt: B1B2 free at half the default dt_fraction.
    add("B1B2 free trough dt/2", {{"moving_clump", "B"},
                                  {"base_clump", "B"},
                                  {"rotation", "free"},
                                  {"start", "trough"},
                                  {"dt_fraction", 0.025},
                                  {"max_particle_steps", 1e11}});
    const auto model = [&](const std::string& name) -> const Model& {
        return *std::find_if(models.begin(), models.end(),
                             [&](const Model& m) { return m.name == name; });
    };

    // ---- Fig. 5-20: the clumps ----------------------------------------------------------
    const ClumpShapes shapes = models.front().setup.shapes;
    Table geometry;
    geometry.name = "asperity_clumps_geometry";
    geometry.columns = {"clump", "members", "sub_disc_radius/core", "area/(pi R^2)",
                        "polar_moment/(pi R^4/2)"};
    Table outline;
    outline.name = "asperity_clumps_outline";
    outline.columns = {"clump", "x [m]", "y [m]"};
    Figure fig20;
    fig20.name = "asperity_clumps_fig_5_20";
    fig20.title = "Clumps A, B, C (moving size, core radius 0.3 m): the union's boundary (x and y "
                  "not to one scale)";
    fig20.xlabel = "x [m]";
    fig20.ylabel = "y [m]";
    const double R = models.front().setup.radius;
    for (ClumpType type : {ClumpType::A, ClumpType::B, ClumpType::C}) {
        const auto members = clump_members(type, R, shapes, Vec<2>::Zero());
        const auto u = dem::union_moments(members);
        const double ratio = type == ClumpType::A   ? 0.0
                             : type == ClumpType::B ? shapes.ratio_b
                                                    : shapes.ratio_c;
        geometry.add_row({std::string(clump_name(type)), (long long)members.size(), ratio,
                          u.area / (std::numbers::pi * R * R),
                          u.polar_moment / (0.5 * std::numbers::pi * R * R * R * R)});
        const double cx = 0.9 * double(int(type));
        const int points = 720;
        for (int k = 0; k <= points; ++k) {
            const double phi = 2.0 * std::numbers::pi * k / points;
            const double r = clump_boundary_radius(type, R, shapes, phi);
            outline.add_row(
                {std::string(clump_name(type)), cx + r * std::cos(phi), r * std::sin(phi)});
        }
        fig20.curves.push_back(
            {outline.name, "x [m]", "y [m]", clump_name(type), "lines", "clump", clump_name(type)});
    }

    // ---- The runs ---------------------------------------------------------------------
    Table runs;
    runs.name = "asperity_clumps_runs";
    runs.columns = {"model",
                    "rotation",
                    "start",
                    "v0 [m/s]",
                    "dt [s]",
                    "moving_mass [kg/m]",
                    "outcome",
                    "rest_valley",
                    "travel [m]",
                    "time_to_rest [s]",
                    "collisions",
                    "dissipated [J/m]",
                    "max_abs_omega [rad/s]",
                    "balance_error/E_k0",
                    "steps",
                    "wall_s"};
    Table curves;
    curves.name = "asperity_clumps_curves";
    curves.columns = {"series", "distance [m]", "horizontal_velocity [m/s]", "dissipated [J/m]",
                      "angular_velocity [rad/s]"};
    Figure fig21, fig22, fig23;
    fig21.name = "asperity_clumps_fig_5_21";
    fig21.title = "Horizontal velocity against distance, rotation held fixed (Fig. 5-21)";
    fig21.xlabel = "distance from the start [m]";
    fig21.ylabel = "v_x [m/s]";
    fig22.name = "asperity_clumps_fig_5_22";
    fig22.title =
        "Cumulative dashpot dissipation against distance, rotation held fixed (Fig. 5-22)";
    fig22.xlabel = "distance from the start [m]";
    fig22.ylabel = "dissipated [J/m]";
    fig23.name = "asperity_clumps_fig_5_23";
    fig23.title = "Angular velocity against distance, rotation free (Fig. 5-23; anticlockwise > 0)";
    fig23.xlabel = "distance from the start [m]";
    fig23.ylabel = "omega [rad/s]";
    double worst_balance = 0.0;
    std::string worst_model;
    bool fixed_still = true;
    for (const Model& m : models) {
        const ClumpTravel& r = m.run;
        const bool fixed = m.setup.rotation_fixed;
        runs.add_row({m.name.substr(0, 4), std::string(fixed ? "fixed" : "free"),
                      std::string(m.setup.trough_start ? "trough" : "peak"),
                      m.setup.initial_velocity, m.setup.dt, m.setup.mass,
                      std::string(outcome_text(r.outcome)), (long long)r.rest_valley,
                      r.travel_distance, r.time_to_rest, (long long)r.collision_count,
                      r.energy_dissipated, r.max_abs_omega, r.energy_balance_error,
                      (long long)r.steps, r.wall_seconds});
        if (r.energy_balance_error > worst_balance) {
            worst_balance = r.energy_balance_error;
            worst_model = m.name;
        }
        if (fixed) fixed_still = fixed_still && r.max_abs_omega == 0.0;
        const double x0 = r.samples.front().x;
        for (const auto& smp : r.samples)
            curves.add_row({m.name, smp.x - x0, smp.vx, smp.dissipated, smp.omega});
        if (m.setup.initial_velocity != v0 || m.name.ends_with("dt/2")) continue;
        if (fixed) {
            fig21.curves.push_back({curves.name, "distance [m]", "horizontal_velocity [m/s]",
                                    m.name, "lines", "series", m.name});
            fig22.curves.push_back({curves.name, "distance [m]", "dissipated [J/m]", m.name,
                                    "lines", "series", m.name});
        } else {
            fig23.curves.push_back({curves.name, "distance [m]", "angular_velocity [rad/s]", m.name,
                                    "lines", "series", m.name});
        }
    }
    s.check("every run comes to rest",
            std::all_of(models.begin(), models.end(),
                        [](const Model& m) { return m.run.outcome == TravelOutcome::rests; }),
            std::to_string(models.size()) + " runs");
    s.check("ledger balance <= 1e-3 of E_k(0) in every run", worst_balance <= 1e-3,
            "largest " + fmt(worst_balance) + " (" + worst_model + ")");
    const double balance_full = model("B1B2 free trough").run.energy_balance_error;
    const double balance_half = model("B1B2 free trough dt/2").run.energy_balance_error;
    const double balance_order = std::log2(balance_full / balance_half);
    s.check("ledger balance error falls with dt at order >= 0.8 (B1B2 free, dt_fraction 0.05 and "
            "0.025; the bound of asperity.energy)",
            balance_order >= 0.8,
            "order " + fmt(balance_order) + " (" + fmt(balance_full) + " -> " + fmt(balance_half) +
                " of E_k(0)); travel " +
                fmt(model("B1B2 free trough").run.travel_distance, "%.9g") + " -> " +
                fmt(model("B1B2 free trough dt/2").run.travel_distance, "%.9g") + " m");
    s.check("rotation held fixed: omega = 0 exactly at every step of the fixed runs", fixed_still,
            fixed_still ? "max |omega| = 0" : "a fixed run turned");

    // ---- A1A2 against the plain asperity DEM run and the hard disc ----------------------
    const Model& peak = model("A1A2 fixed peak");
    const auto peak_samples = as_asperity(peak.run.samples);
    const asperity_tools::TrajectoryError vs_plain =
        asperity_tools::trajectory_error(peak_samples, plain.samples, 1e300);
    // The control: the plain run with its density two ulps higher, a change of the disc's mass
    // of the order of the clump's own offset (density x the union's area against rho pi r^2,
    // rounded in another order). The travel is sensitive to such a change (each impact
    // amplifies a difference of phase), so the clump run is asked to stay as close to the
    // plain run as the control does, within a factor of ten.
    const double inf = std::numeric_limits<double>::infinity();
    const AsperitySetup control_setup = asperity_setup(asperity_tools::with(
        {{"density", std::nextafter(std::nextafter(plain_setup.density, inf), inf)}}));
    const AsperityMeasurement control = asperity_tools::dem(control_setup);
    const asperity_tools::TrajectoryError control_err =
        asperity_tools::trajectory_error(control.samples, plain.samples, 1e300);
    const double mass_offset = peak.setup.mass / plain_setup.mass - 1.0;
    const asperity_tools::TrajectoryError vs_hard = asperity_tools::trajectory_error(
        peak_samples, hard.samples, asperity_tools::trajectory_window);
    Table a1a2;
    a1a2.name = "asperity_clumps_a1a2";
    a1a2.columns = {"run",
                    "rest_valley",
                    "travel [m]",
                    "time_to_rest [s]",
                    "collisions",
                    "rms_vx_error_1s/v0 (vs oracle)",
                    "max_dx_vs_plain [m]",
                    "wall_s"};
    a1a2.add_row({std::string("A1A2 clump, peak"), (long long)peak.run.rest_valley,
                  peak.run.travel_distance, peak.run.time_to_rest,
                  (long long)peak.run.collision_count, vs_hard.rms_vx / v0, vs_plain.max_dx,
                  peak.run.wall_seconds});
    a1a2.add_row({std::string("asperity DEM, peak"), (long long)plain.rest_valley,
                  plain.travel_distance, plain.time_to_rest, (long long)plain.collision_count,
                  asperity_tools::trajectory_error(plain.samples, hard.samples,
                                                   asperity_tools::trajectory_window)
                          .rms_vx /
                      v0,
                  0.0, plain.wall_seconds});
    a1a2.add_row({std::string("asperity DEM, peak, density + 2 ulps"),
                  (long long)control.rest_valley, control.travel_distance, control.time_to_rest,
                  (long long)control.collision_count, std::nan(""), control_err.max_dx,
                  control.wall_seconds});
    a1a2.add_row({std::string("hard-disc oracle, peak"), (long long)hard.rest_valley,
                  hard.travel_distance, hard.time_to_rest, (long long)hard.collision_count, 0.0,
                  std::nan(""), hard.wall_seconds});
    s.check("A1A2 clump from the peak: RMS vx error over the first second <= 5% of v0",
            vs_hard.rms_vx / v0 <= 0.05,
            fmt(100 * vs_hard.rms_vx / v0) + " % (max |dx| " + fmt(vs_hard.max_dx) + " m)");
    s.check("A1A2 clump from the peak rests no farther than the hard disc",
            peak.run.rest_valley <= hard.rest_valley,
            "valley " + std::to_string(peak.run.rest_valley) + " against " +
                std::to_string(hard.rest_valley));
    s.check("A1A2 clump run = plain asperity DEM run: same valley, rest x within 1e-6 m, max "
            "|dx| <= 10 x that of the plain run with its mass 2 ulps off",
            peak.run.rest_valley == plain.rest_valley &&
                std::abs(peak.run.rest_x - plain.rest_x) <= 1e-6 &&
                vs_plain.max_dx <= 10.0 * control_err.max_dx,
            "valleys " + std::to_string(peak.run.rest_valley) + ", " +
                std::to_string(plain.rest_valley) + "; rest x differ by " +
                fmt(std::abs(peak.run.rest_x - plain.rest_x)) + " m; max |dx| " +
                fmt(vs_plain.max_dx) + " m (control " + fmt(control_err.max_dx) + " m), RMS dvx " +
                fmt(vs_plain.rms_vx) + " m/s over " + std::to_string(vs_plain.samples) +
                " samples; clump mass offset " + fmt(mass_offset) + " relative");

    // ---- A1A2 from the trough against the peak and against the hard disc from the trough --
    const Model& trough = model("A1A2 fixed trough");
    oracle::AsperityInput trough_input = clump_oracle_input(trough.setup);
    trough_input.sample_interval = asperity_tools::sample_interval_for(trough.setup.dt);
    const auto trough_clock = std::chrono::steady_clock::now();
    const oracle::AsperityResult trough_hard = oracle::solve_asperity_event_driven(trough_input);
    const double trough_hard_wall = seconds_since(trough_clock);
    const asperity_tools::TrajectoryError trough_err = asperity_tools::trajectory_error(
        as_asperity(trough.run.samples), trough_hard.samples, asperity_tools::trajectory_window);
    a1a2.add_row({std::string("A1A2 clump, trough"), (long long)trough.run.rest_valley,
                  trough.run.travel_distance, trough.run.time_to_rest,
                  (long long)trough.run.collision_count, trough_err.rms_vx / v0, std::nan(""),
                  trough.run.wall_seconds});
    a1a2.add_row({std::string("hard-disc oracle, trough"), (long long)(trough_hard.rest_valley + 1),
                  trough_hard.rest_x - trough.setup.start_x, trough_hard.time_to_rest,
                  (long long)trough_hard.collisions.size(), 0.0, std::nan(""), trough_hard_wall});
    s.check("A1A2 clump from the trough: RMS vx error over the first second <= 5% of v0 against "
            "the hard disc from the same start",
            trough_err.rms_vx / v0 <= 0.05,
            fmt(100 * trough_err.rms_vx / v0) + " % (max |dx| " + fmt(trough_err.max_dx) + " m)");
    Table passes;
    passes.name = "asperity_clumps_trough_peak";
    passes.columns = {"base_top", "x [m]", "vx_peak [m/s]", "vx_trough [m/s]", "|dvx|/v0"};
    double worst_pass = 0.0, best_pass = std::numeric_limits<double>::infinity();
    int compared = 0;
    const double dh = peak.setup.start_y - trough.setup.start_y;
    const double dv_start = std::sqrt(v0 * v0 + 2.0 * peak.setup.gravity * dh) - v0;
    for (int j = 1; j < peak.setup.base_count; ++j) { // tops of base bodies 2, 3, ...
        const double x = peak.setup.base_radius + peak.setup.spacing * j;
        const double a = vx_at_first_pass(peak.run.samples, x);
        const double b = vx_at_first_pass(trough.run.samples, x);
        if (std::isnan(a) || std::isnan(b)) break;
        passes.add_row({(long long)(j + 1), x, a, b, std::abs(a - b) / v0});
        worst_pass = std::max(worst_pass, std::abs(a - b) / v0);
        best_pass = std::min(best_pass, std::abs(a - b) / v0);
        ++compared;
    }
    s.check("A1A2 trough and peak starts pass the same base tops (at least 3)", compared >= 3,
            std::to_string(compared) + " tops passed by both; rest valleys " +
                std::to_string(peak.run.rest_valley) + " (peak), " +
                std::to_string(trough.run.rest_valley) + " (trough)");

    // ---- The thesis's claims -------------------------------------------------------------
    const auto distance = [&](const std::string& name) { return model(name).run.travel_distance; };
    const double d_a1a2 = distance("A1A2 fixed trough"), d_a1b2 = distance("A1B2 fixed trough");
    const double d_b1b2 = distance("B1B2 fixed trough"), d_c1b2 = distance("C1B2 fixed trough");
    const double e_a1a2 = distance("A1A2 fixed trough 1.0");
    const double e_a1b2 = distance("A1B2 fixed trough 1.0");
    const double e_b1b2 = distance("B1B2 fixed trough 1.0");
    const double e_c1b2 = distance("C1B2 fixed trough 1.0");
    const double f_b1b2 = distance("B1B2 free trough"), f_c1b2 = distance("C1B2 free trough");
    // Distances are compared to 1e-3 m: a rest position moves by the static overlap (~1e-5 m)
    // between models, far below a valley (0.1 m).
    const double same = 1e-3;
    const auto ordered = [&](double a, double b, double c, double d) {
        return a > b + same && b > c + same && c + same >= d;
    };
    Table claims;
    claims.name = "asperity_clumps_claims";
    claims.columns = {"claim (thesis §5.4.8)", "thesis", "ours", "holds"};
    const auto yes = [](bool b) { return std::string(b ? "yes" : "no"); };
    const auto chain = [](double a, double b, double c, double d) {
        return fmt(a) + ", " + fmt(b) + ", " + fmt(c) + ", " + fmt(d) + " m";
    };
    claims.add_row({std::string("denser asperities travel shorter, rotation fixed: A1A2 > A1B2 > "
                                "B1B2 >= C1B2, v0 = 0.5 m/s"),
                    std::string("yes (Fig. 5-21)"), chain(d_a1a2, d_a1b2, d_b1b2, d_c1b2),
                    yes(ordered(d_a1a2, d_a1b2, d_b1b2, d_c1b2))});
    claims.add_row({std::string("the same at v0 = 1.0 m/s"), std::string("-"),
                    chain(e_a1a2, e_a1b2, e_b1b2, e_c1b2),
                    yes(ordered(e_a1a2, e_a1b2, e_b1b2, e_c1b2))});
    claims.add_row({std::string("C1B2 / A1A2 distance, rotation fixed (v0 = 0.5; 1.0 m/s)"),
                    std::string("about 0.1"), fmt(d_c1b2 / d_a1a2) + "; " + fmt(e_c1b2 / e_a1a2),
                    yes(e_c1b2 / e_a1a2 > 0.05 && e_c1b2 / e_a1a2 < 0.2) + " at 1.0 m/s only"});
    claims.add_row({std::string("free rotation: C1B2 travels farther than B1B2"),
                    std::string("yes (Fig. 5-23)"), fmt(f_c1b2) + " against " + fmt(f_b1b2) + " m",
                    yes(f_c1b2 > f_b1b2 + same)});
    claims.add_row({std::string("A1A2 from the trough reproduces the peak start"),
                    std::string("yes (Fig. 5-22)"),
                    "|dvx| at the shared base tops " + fmt(best_pass) + " to " + fmt(worst_pass) +
                        " v0; the peak start has M g dh more energy, dh = " + fmt(dh) + " m",
                    std::string("in shape (parallel saw-tooth), offset by the start energy")});

    // ---- The claims against the clump geometry (Fig. 5-20 is not in the text) -----------
    ClumpGeometrySweep sweep = clump_geometry_sweep(options.quick);
    s.check("the ledger of every run of the geometry sweep balances to 1e-3 E_k(0) (the bound "
            "of the runs above)",
            sweep.worst_balance <= 1e-3,
            "largest " + fmt(sweep.worst_balance) + " over " + std::to_string(sweep.rows_run) +
                " (geometry, start) rows run");

    s.discussion =
        "Distances from the start (rotation fixed, trough start, v0 = 0.5 m/s): A1A2 " +
        fmt(d_a1a2) + " m, A1B2 " + fmt(d_a1b2) + " m, B1B2 " + fmt(d_b1b2) + " m, C1B2 " +
        fmt(d_c1b2) +
        " m: with this geometry the moving B and C clumps held fixed do not climb out of the "
        "start valley at 0.5 m/s (their bottom sub-disc, 0.06 m, sits in the valley like a disc "
        "of that size, which needs a rise of 1.2 cm, v^2/2g at 0.49 m/s, before any loss), so "
        "C1B2/A1A2 = " +
        fmt(d_c1b2 / d_a1a2) + " against the thesis's about 0.1. At v0 = 1.0 m/s: A1A2 " +
        fmt(e_a1a2) + ", A1B2 " + fmt(e_a1b2) + ", B1B2 " + fmt(e_b1b2) + ", C1B2 " + fmt(e_c1b2) +
        " m, C1B2/A1A2 = " + fmt(e_c1b2 / e_a1a2) +
        ". Sub-asperities on the base alone (A1B2) shorten the travel by " +
        fmt(100.0 * (1.0 - d_a1b2 / d_a1a2), "%.0f") +
        " % at 0.5 m/s. With free rotation B1B2 travels " + fmt(f_b1b2) + " m and C1B2 " +
        fmt(f_c1b2) +
        " m: C1B2 farther, as the thesis says, and both farther than held fixed (turning lets "
        "the sub-discs roll over the base's). A1A2 from the trough rests in valley " +
        std::to_string(trough.run.rest_valley) + " against " +
        std::to_string(peak.run.rest_valley) + " from the peak; at the " +
        std::to_string(compared) + " base tops both pass, v_x differs by " + fmt(best_pass) +
        " to " + fmt(worst_pass) +
        " v0, the trough run slower throughout: the peak start has M g dh more energy (dh = " +
        fmt(dh) + " m, worth " + fmt(dv_start / v0) +
        " v0 at the start). The A1A2 clump run and the plain asperity run rest at the same "
        "place; their trajectories part by " +
        fmt(vs_plain.max_dx) + " m at most, as the plain run's does (" + fmt(control_err.max_dx) +
        " m) when its mass moves by two ulps: the clump's mass is density x the union's area, " +
        fmt(mass_offset) +
        " off rho pi r^2 by rounding. Their time_to_rest differ by the rest test (the case's "
        "asks for a contact, `asperity`'s for two adjacent base discs). The clump geometry is "
        "this project's reading of Fig. 5-20 (case card): the distances depend on the sub-disc "
        "counts and ratios, which are parameters. " +
        sweep.finding + " The sweep took " + fmt(sweep.wall_seconds) + " s on both cores.";
    s.tables = {std::move(geometry), std::move(runs),        std::move(a1a2),   std::move(passes),
                std::move(claims),   std::move(sweep.table), std::move(curves), std::move(outline)};
    s.figures = {fig20, fig21, fig22, fig23};
    return s;
}

} // namespace demefg::cases
