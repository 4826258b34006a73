// Asperity gap study, `asperity.gap` (thesis §5.4.4-5.4.5, Fig. 5-11 to 5-14): 44 even
// surfaces, base radius r_b in {0.04, 0.05, 0.06, 0.07} m x gap ratio eta in {0, 0.1, ..., 1},
// the disc started as in the validation case (§5.3: on top of the first base disc at 0.5 m/s).
// The final distance against the surface's mean height and height variance (the intent of
// eq. 5.42-5.43) and its collision angle (eq. 5.44), DEM and hard-disc oracle side by side;
// rank correlations test the thesis's claims: a monotonic relation with the collision angle,
// none with the mean height. Oracles: the profile statistics in closed form checked by GSL
// quadrature, the collision angle by the valley's geometry (oracles/asperity/profile.hpp), the
// travel by the event-driven hard disc (oracles/asperity/event_driven.hpp).
#include "cases/asperity/collision_angles.hpp"
#include "cases/asperity/study_tools.hpp"
#include "cases/framework/parallel_runs.hpp"
#include "cases/framework/progress.hpp"
#include "cases/framework/rank_correlation.hpp"
#include "cases/framework/study.hpp"

#include "oracles/asperity/profile.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

namespace demefg::cases {

using namespace asperity_tools;

namespace {

constexpr double degrees = 180.0 / std::numbers::pi;

} // namespace

Study asperity_gap(const StudyOptions& options) {
    Study s;
    s.title = "Asperity gaps: final distance against height statistics and collision angle "
              "(thesis Fig. 5-11 to 5-14)";
    s.question = "On 44 even surfaces (r_b = 0.04-0.07 m, gap ratio eta = 0-1), how does the "
                 "distance the disc travels relate to the surface's mean height, its height "
                 "variance and its collision angle? Does the thesis's claim hold that the "
                 "distance depends monotonically on the collision angle and not on the mean "
                 "height, for the hard disc and for the DEM?";
    s.oracle = "Height profile h(x) of the base discs: mean pi r_b/(2(2+eta)) and variance "
               "r_b^2 (4/(3(2+eta)) - pi^2/(4(2+eta)^2)) (eq. 5.42-5.43 as intended), checked "
               "by GSL quadrature; collision angle gamma^c = pi - arccos(r_b(1+eta/2)/(r+r_b)) "
               "(eq. 5.44, its range [pi/2, pi]); travel by the event-driven hard disc (CVODE "
               "rtol 1e-10, e = Antypov-Elliott(sqrt(6) beta_n)).";
    s.acceptance =
        "Profile statistics: closed form = quadrature to 1e-11 (QAGP asked for 1e-12). Every "
        "first contact with a new base disc lies at or below gamma^c: hitting disc j while "
        "clear of disc j-1 puts the centre at or past the valley point, to within what a "
        "position error delta allows, delta / (R sin alpha) with alpha the angle at which the "
        "circles of reach cross: delta = the oracle's touch tolerance 100 rtol R, the DEM's peak "
        "Hertz overlap at its hardest impact. Travel: the DEM rests no farther than the hard disc "
        "(its dashpot works in "
        "sustained contacts, a hard disc's slides lose nothing, asperity.fig_5_7), and both "
        "rest on the surface (no run leaves it). The rank correlations are findings, not "
        "checks.";
    std::vector<double> radii = {0.04, 0.05, 0.06, 0.07};
    std::vector<double> gaps;
    for (int i = 0; i <= 10; ++i)
        gaps.push_back(0.1 * i);
    if (options.quick) {
        radii = {0.04, 0.07};
        gaps = {0.0, 0.5, 1.0};
    }
    std::vector<SurfaceRun> runs;
    for (double rb : radii)
        for (double eta : gaps)
            runs.push_back({asperity_setup(with(
                                {{"base_radius", rb}, {"gap_ratio", eta}, {"base_count", 60.0}})),
                            {},
                            {}});
    parallel_runs_with_progress("asperity gap study (" + std::to_string(runs.size()) + " surfaces)",
                                "surfaces", runs.size(), [&](std::size_t i) {
                                    runs[i].dem = dem(runs[i].setup);
                                    runs[i].oracle = oracle_for(runs[i].setup);
                                });

    Table t;
    t.name = "asperity_gap";
    t.columns = {"base_radius [m]",
                 "gap_ratio",
                 "mean_height [m]",
                 "height_variance [m^2]",
                 "collision_angle [deg]",
                 "travel_oracle [m]",
                 "travel_dem [m]",
                 "rest_valley_oracle",
                 "rest_valley_dem",
                 "mean_actual_angle_oracle [deg]",
                 "mean_actual_angle_dem [deg]",
                 "collisions_oracle",
                 "collisions_dem",
                 "oracle_wall_s",
                 "dem_wall_s"};
    double worst_quadrature = 0.0, worst_angle_oracle = -1e9, worst_angle_dem = -1e9;
    double excess_oracle = -1e9, excess_dem = -1e9; // in units of the allowance
    int farther = 0, off_surface = 0;
    double worst_mean_angle_gap = 0.0; // max |mean actual angle - gamma^c|, hard disc [rad]
    std::vector<double> mean_h, var_h, angle, travel_o, travel_d;
    for (const SurfaceRun& r : runs) {
        const AsperitySetup& su = r.setup;
        const oracle::ProfileStatistics exact = oracle::profile_statistics(su.surface);
        const oracle::ProfileStatistics quad = oracle::profile_statistics_by_quadrature(su.surface);
        worst_quadrature =
            std::max({worst_quadrature, std::abs(quad.mean - exact.mean) / exact.mean,
                      std::abs(quad.variance - exact.variance) / exact.variance});
        const double gc = oracle::even_collision_angle(su.radius, su.base_radius, su.gap_ratio);
        for (const auto& f : r.oracle.first_contacts)
            worst_angle_oracle = std::max(worst_angle_oracle, f.angle - gc);
        for (const auto& f : r.dem.first_contacts)
            worst_angle_dem = std::max(worst_angle_dem, f.angle - gc);
        excess_oracle =
            std::max(excess_oracle, first_contact_excess(su, r.oracle, 0.0, oracle_touch_slack));
        excess_dem = std::max(excess_dem, first_contact_excess(su, r.dem, su.peak_overlap, 0.0));
        const bool rests =
            r.dem.outcome == TravelOutcome::rests && r.oracle.outcome == TravelOutcome::rests;
        if (!rests) ++off_surface;
        if (r.dem.rest_valley > r.oracle.rest_valley) ++farther;
        const CollisionAngleSummary co = summarise_collision_angles(su, r.oracle);
        const CollisionAngleSummary cd = summarise_collision_angles(su, r.dem);
        worst_mean_angle_gap = std::max(worst_mean_angle_gap, std::abs(co.mean_angle - gc));
        t.add_row({su.base_radius, su.gap_ratio, exact.mean, exact.variance, gc * degrees,
                   r.oracle.travel_distance, r.dem.travel_distance, (long long)r.oracle.rest_valley,
                   (long long)r.dem.rest_valley, co.mean_angle * degrees, cd.mean_angle * degrees,
                   (long long)co.collisions, (long long)cd.collisions, r.oracle.wall_seconds,
                   r.dem.wall_seconds});
        mean_h.push_back(exact.mean);
        var_h.push_back(exact.variance);
        angle.push_back(gc);
        travel_o.push_back(r.oracle.travel_distance);
        travel_d.push_back(r.dem.travel_distance);
    }
    s.check("mean and variance in closed form = GSL quadrature to 1e-11, every surface",
            worst_quadrature <= 1e-11, "largest relative difference " + fmt(worst_quadrature));
    s.check("the hard disc's first contacts lie at or below gamma^c, within its touch "
            "tolerance",
            excess_oracle <= 1.0,
            "largest gamma - gamma^c " + fmt(worst_angle_oracle) + " rad, " + fmt(excess_oracle) +
                " of the allowance");
    s.check("the DEM's first contacts lie at or below gamma^c, within its peak overlap",
            excess_dem <= 1.0,
            "largest gamma - gamma^c " + fmt(worst_angle_dem) + " rad, " + fmt(excess_dem) +
                " of the allowance");
    s.check("every run rests on the surface (DEM and oracle)", off_surface == 0,
            std::to_string(off_surface) + " of " + std::to_string(runs.size()) + " do not");
    s.check("the DEM rests no farther than the hard disc", farther == 0,
            std::to_string(farther) + " of " + std::to_string(runs.size()) + " rest farther");

    Table c;
    c.name = "asperity_gap_rank_correlation";
    c.columns = {"measure", "spearman_oracle", "spearman_dem"};
    const double rho_angle_o = rank_correlation(angle, travel_o);
    const double rho_mean_o = rank_correlation(mean_h, travel_o);
    const double rho_var_o = rank_correlation(var_h, travel_o);
    const double rho_angle_d = rank_correlation(angle, travel_d);
    const double rho_mean_d = rank_correlation(mean_h, travel_d);
    const double rho_var_d = rank_correlation(var_h, travel_d);
    c.add_row({std::string("collision angle gamma^c"), rho_angle_o, rho_angle_d});
    c.add_row({std::string("mean height"), rho_mean_o, rho_mean_d});
    c.add_row({std::string("height variance"), rho_var_o, rho_var_d});

    const auto figure = [](std::string name, std::string title, std::string xlabel) {
        Figure f;
        f.name = std::move(name);
        f.title = std::move(title);
        f.xlabel = std::move(xlabel);
        f.ylabel = "final distance [m]";
        return f;
    };
    Figure figs[3] = {
        figure("asperity_gap_mean_height", "Final distance against mean height (Fig. 5-12)",
               "mean height [m]"),
        figure("asperity_gap_variance", "Final distance against height variance (Fig. 5-13)",
               "height variance [m^2]"),
        figure("asperity_gap_collision_angle", "Final distance against collision angle (Fig. 5-14)",
               "collision angle gamma^c [deg]")};
    const char* x_columns[3] = {"mean_height [m]", "height_variance [m^2]",
                                "collision_angle [deg]"};
    Table pts; // one row per surface and engine, for the figures' series
    pts.name = "asperity_gap_points";
    pts.columns = {"series", "mean_height [m]", "height_variance [m^2]", "collision_angle [deg]",
                   "final_distance [m]"};
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::string rb = fmt(runs[i].setup.base_radius, "%.2f");
        pts.add_row({"oracle r_b=" + rb, mean_h[i], var_h[i], angle[i] * degrees, travel_o[i]});
        pts.add_row({"dem r_b=" + rb, mean_h[i], var_h[i], angle[i] * degrees, travel_d[i]});
    }
    for (int k = 0; k < 3; ++k)
        for (double rb : radii)
            for (const char* engine : {"oracle", "dem"}) {
                const std::string series = std::string(engine) + " r_b=" + fmt(rb, "%.2f");
                figs[k].curves.push_back({pts.name, x_columns[k], "final_distance [m]", series,
                                          "points", "series", series});
            }
    // Monotonic in the number of valleys crossed: inversions of rest_valley against gamma^c.
    const auto inversions = [&](bool of_dem) {
        int count = 0;
        for (std::size_t i = 0; i < runs.size(); ++i)
            for (std::size_t j = 0; j < runs.size(); ++j) {
                const auto& a = of_dem ? runs[i].dem : runs[i].oracle;
                const auto& b = of_dem ? runs[j].dem : runs[j].oracle;
                if (angle[i] < angle[j] && a.rest_valley < b.rest_valley) ++count;
            }
        return count;
    };
    const int inversions_o = inversions(false), inversions_d = inversions(true);
    std::vector<double> valley_o, valley_d;
    for (const SurfaceRun& r : runs) {
        valley_o.push_back(double(r.oracle.rest_valley));
        valley_d.push_back(double(r.dem.rest_valley));
    }
    c.add_row({std::string("collision angle gamma^c, against the rest valley"),
               rank_correlation(angle, valley_o), rank_correlation(angle, valley_d)});

    // Work-precision: what the DEM pays to approach the hard disc on three gap surfaces
    // (G sweep, the overlap ~ G^(-2/5) shrinking), and the oracle's own tolerance.
    Table wp;
    wp.name = "asperity_gap_work_precision";
    wp.columns = {"engine",      "gap_ratio",    "setting", "rest_valley",
                  "valleys_off", "rms_vx_1s/v0", "wall_s"};
    struct Precision {
        std::string engine;
        double gap, setting;
        AsperitySetup setup;
        AsperityMeasurement m;
        long long valleys_off = 0; ///< reference rest valley minus the run's
        double rms = 0;            ///< RMS vx over the window / v0, against the reference
    };
    std::vector<Precision> pr;
    const std::vector<double> wp_gaps =
        options.quick ? std::vector<double>{1.0} : std::vector<double>{0.0, 1.0};
    for (double eta : wp_gaps) {
        for (double g : {1e13, 1e12, 1e11}) // the longest first, for the two threads
            pr.push_back({"dem G [Pa]",
                          eta,
                          g,
                          asperity_setup(with({{"gap_ratio", eta}, {"shear_modulus", g}})),
                          {}});
        for (double rtol : {1e-6, 1e-8, 1e-10, 1e-12})
            pr.push_back(
                {"oracle rtol", eta, rtol, asperity_setup(with({{"gap_ratio", eta}})), {}});
    }
    // The reference: the oracle at rtol 1e-12 on the same surface, sampled at the run's
    // instants: for the oracle rows their own rtol 1e-12 row; a DEM run's dt differs with G, so
    // it gets its own.
    constexpr double reference_rtol = 1e-12;
    const auto compare = [](Precision& q, const AsperityMeasurement& reference) {
        q.valleys_off = reference.rest_valley - q.m.rest_valley;
        q.rms = trajectory_error(q.m.samples, reference.samples, trajectory_window).rms_vx /
                q.setup.initial_velocity;
    };
    parallel_runs(pr.size(), [&](std::size_t i) {
        Precision& q = pr[i];
        if (q.engine == "oracle rtol") {
            q.m = oracle_for(q.setup, 1e-5, q.setting);
        } else {
            q.m = dem(q.setup);
            compare(q, oracle_for(q.setup, 1e-5, reference_rtol));
        }
    });
    for (Precision& q : pr)
        if (q.engine == "oracle rtol")
            for (const Precision& o : pr)
                if (o.engine == q.engine && o.gap == q.gap && o.setting == reference_rtol)
                    compare(q, o.m);
    bool approaches = true; // the DEM's valley and RMS error do not grow with G
    std::string approach_detail;
    for (std::size_t i = 0; i < pr.size(); ++i) {
        const Precision& q = pr[i];
        wp.add_row({q.engine, q.gap, q.setting, (long long)q.m.rest_valley, q.valleys_off, q.rms,
                    q.m.wall_seconds});
        if (q.engine == "oracle rtol" || i == 0 || pr[i - 1].engine != q.engine ||
            pr[i - 1].gap != q.gap)
            continue;
        const Precision& stiffer = pr[i - 1]; // the next stiffer G on the same surface
        approaches = approaches && stiffer.valleys_off <= q.valleys_off && stiffer.rms < q.rms;
        approach_detail += "eta = " + fmt(q.gap) + ", G " + fmt(q.setting) + " -> " +
                           fmt(stiffer.setting) + ": RMS " + fmt(q.rms) + " -> " +
                           fmt(stiffer.rms) + "; ";
    }
    s.check("the DEM approaches the hard disc as G grows: valleys off and RMS vx error fall",
            approaches, approach_detail);

    s.discussion =
        "Spearman's rank correlation of the final distance with gamma^c is " + fmt(rho_angle_o) +
        " (hard disc) and " + fmt(rho_angle_d) + " (DEM); with the mean height " + fmt(rho_mean_o) +
        " and " + fmt(rho_mean_d) + "; with the height variance " + fmt(rho_var_o) + " and " +
        fmt(rho_var_d) +
        ". A strictly monotonic relation gives -1 or +1. In the reading gamma^c in [pi/2, pi] a "
        "larger collision angle (a wider valley or a larger base disc) means a steeper impact "
        "and a shorter travel, so the thesis's 'the smaller the collision angle, the shorter the "
        "distance' holds for the printed angle arccos(r_b(1+eta/2)/(r+r_b)) = pi - gamma^c. "
        "The distance is a whole number of valleys, x_k - x_0 = k (2 + eta) r_b, so it cannot "
        "be strictly monotonic in gamma^c across radii; the number of valleys crossed is: "
        "ordered by gamma^c, the rest valley never rises (" +
        std::to_string(inversions_o) + " inversions among the " +
        std::to_string(runs.size() * (runs.size() - 1) / 2) + " pairs for the hard disc, " +
        std::to_string(inversions_d) +
        " for the DEM). The mean height alone does not order the distances (a correlation of " +
        fmt(rho_mean_o) +
        "): at one radius a wider gap lowers the mean height and shortens the travel, "
        "at one gap a larger radius raises it and shortens it too, as the thesis observes. The "
        "variance orders them nearly as well as gamma^c. A surface's mean actual angle of first "
        "contact differs from gamma^c by at most " +
        fmt(worst_mean_angle_gap * degrees) +
        " degrees (hard disc; table column mean_actual_angle): on an even "
        "surface every new base disc is hit from the valley, as §5.4.5 assumes. The DEM at the "
        "thesis stiffness crosses fewer valleys than the hard disc where the hard disc crosses "
        "many (its dashpot works through the sustained contacts of every valley); the "
        "work-precision table shows the DEM reaching the hard disc's valley as G grows, its cost "
        "growing as the number of steps, G^(2/5). The hard disc's rows differ from its rtol "
        "1e-12 reference by the touch tolerance alone (100 rtol R): its flights and slides are "
        "closed-form, so the first second is the same at every rtol of the table.";
    s.tables = {std::move(t), std::move(c), std::move(pts), std::move(wp)};
    s.figures = {figs[0], figs[1], figs[2]};
    return s;
}

} // namespace demefg::cases
