// Mixed asperities, `asperity.mixed` (thesis §5.4.6-5.4.7, Fig. 5-15 to 5-19): 250 seeded
// surfaces of normally distributed base radii and gap ratios, the disc started on top of the
// first base disc at 0.5 m/s. Per surface: the average actual collision angle, the energy
// dissipated at the 15th collision (Fig. 5-18), the position of the largest collision angle
// L_r (eq. 5.45) and whether the disc rests there (Fig. 5-19). Hard-disc oracle (event-driven,
// oracles/asperity/event_driven.hpp) and DEM side by side; the valley geometry of every first
// contact checked against oracles/asperity/profile.hpp; where they disagree, the disagreeing
// surfaces rerun at a 100 times stiffer G to show the cause.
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

// The distributions (thesis Fig. 5-16, 5-17 give them only as figures): base radius
// N(0.04, 0.004) m, gap ratio N(0.1, 0.1) truncated at 0, "controlled to allow the moving
// object to travel over about 20 base discs" (§5.4.6) so that a 15th collision exists (the
// even surface of these means crosses 29 valleys, asperity.gap); 80 base discs leave room.
Settings mixed_settings(unsigned long seed) {
    return {{"surface", std::string("mixed")},
            {"base_radius", 0.04},
            {"base_radius_sd", 0.004},
            {"gap_ratio", 0.1},
            {"gap_ratio_sd", 0.1},
            {"base_count", 80.0},
            {"seed", double(seed)}};
}

// The oracle without trajectory samples (the rest and the collision record are what this study
// reads), at the studies' rtol 1e-10: at 1e-8 a first contact on these surfaces can lie 1e-6 m
// inside the previous base disc (300 times the touch tolerance, a sliding segment's error),
// which the valley-angle check below detects; at 1e-10 the largest is 1e-16 m.
AsperityMeasurement oracle_record(const AsperitySetup& s) {
    return run_asperity_oracle(s, 0.0, 1e-5, oracle_rtol);
}

} // namespace

Study asperity_mixed(const StudyOptions& options) {
    Study s;
    s.title = "Mixed asperities: actual collision angles, dissipation and where the disc stops "
              "(thesis Fig. 5-15 to 5-19)";
    s.question = "On 250 surfaces of normally distributed base radii and gaps, how does the "
                 "energy dissipated by the 15th collision depend on the average actual "
                 "collision angle (Fig. 5-18), and how often does the disc come to rest in the "
                 "valley of the largest collision angle, against its relative position L_r "
                 "(eq. 5.45, Fig. 5-19)? Do the hard disc and the DEM agree, and where not, why?";
    s.oracle = "Event-driven hard disc (flights in closed form, slides by CVODE at rtol 1e-10, e = "
               "Antypov-Elliott(sqrt(6) "
               "beta_n)); the valley geometry (oracles/asperity/profile.hpp) bounds every first "
               "contact's angle.";
    s.acceptance =
        "Every first contact lies at or below the valley angle of its base disc (where the "
        "circles of reach of discs j-1 and j meet), within what a position error delta allows, "
        "delta / (R sin alpha) with alpha the circles' crossing angle: delta = the oracle's "
        "touch tolerance 100 rtol R, the DEM's peak Hertz overlap at its hardest impact. Every "
        "run rests on the surface. The DEM's energy ledger balances to 1e-3 of the start energy "
        "(asperity.energy: 1e-4 at this dt on the even surface; the impacts here are no harder, "
        "bounded by the same fall). The same seed gives the same surface bit for bit. Where the "
        "DEM's rest valley differs from the hard disc's, a 100 times stiffer G brings it "
        "closer on average (the overlap and the dashpot's work in sustained contacts shrink as "
        "G^(-2/5)): the disagreement is the finite stiffness, not the geometry.";
    const unsigned long surfaces = options.quick ? 24 : 250;
    std::vector<SurfaceRun> runs;
    for (unsigned long seed = 1; seed <= surfaces; ++seed)
        runs.push_back({asperity_setup(with(mixed_settings(seed))), {}, {}});
    {
        const AsperitySetup again = asperity_setup(with(mixed_settings(1)));
        s.check("the same seed gives the same surface bit for bit",
                again.surface.centre_x == runs[0].setup.surface.centre_x &&
                    again.surface.radius == runs[0].setup.surface.radius,
                "seed 1 drawn twice: " + std::to_string(again.surface.size()) + " base discs");
    }
    const double oracle_seconds = parallel_runs_with_progress(
        "asperity mixed surfaces, oracle", "surfaces", runs.size(),
        [&](std::size_t i) { runs[i].oracle = oracle_record(runs[i].setup); });
    const double dem_seconds =
        parallel_runs_with_progress("asperity mixed surfaces, DEM", "surfaces", runs.size(),
                                    [&](std::size_t i) { runs[i].dem = dem(runs[i].setup); });

    Table t;
    t.name = "asperity_mixed_surfaces";
    t.columns = {"seed",
                 "collisions_oracle",
                 "collisions_dem",
                 "mean_angle_oracle [deg]",
                 "mean_angle_dem [deg]",
                 "dissipated_15_oracle [J/m]",
                 "dissipated_15_dem [J/m]",
                 "max_angle_oracle [deg]",
                 "L_r_oracle",
                 "L_r_dem",
                 "rests_at_max_angle_oracle",
                 "rests_at_max_angle_dem",
                 "rest_valley_oracle",
                 "rest_valley_dem",
                 "travel_oracle [m]",
                 "travel_dem [m]",
                 "energy_balance_dem",
                 "oracle_wall_s",
                 "dem_wall_s"};
    double excess_o = -1e9, excess_d = -1e9, worst_balance = 0.0;
    int off_surface = 0, agree = 0, at_max_o = 0, at_max_d = 0, rests_o = 0, rests_d = 0;
    int dem_earlier = 0, dem_farther = 0;
    std::vector<double> angle_o, angle_d, d15_o, d15_d, lr_o, lr_d;
    std::vector<int> at_o, at_d;
    std::vector<std::size_t> disagree;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const SurfaceRun& r = runs[i];
        // The oracle touches a support within 100 rtol R (study_tools: oracle_touch_slack); the
        // DEM's discs overlap by up to the peak Hertz overlap of its hardest impact.
        const AsperitySetup& su = r.setup;
        excess_o = std::max(excess_o, first_contact_excess(su, r.oracle, 0.0, oracle_touch_slack));
        excess_d = std::max(excess_d, first_contact_excess(su, r.dem, su.peak_overlap, 0.0));
        worst_balance = std::max(worst_balance, r.dem.energy_balance_error);
        const bool rest_o = r.oracle.outcome == TravelOutcome::rests;
        const bool rest_d = r.dem.outcome == TravelOutcome::rests;
        if (!rest_o || !rest_d) ++off_surface;
        rests_o += rest_o;
        rests_d += rest_d;
        if (r.dem.rest_valley == r.oracle.rest_valley)
            ++agree;
        else
            disagree.push_back(i);
        dem_earlier += r.dem.rest_valley < r.oracle.rest_valley;
        dem_farther += r.dem.rest_valley > r.oracle.rest_valley;
        const CollisionAngleSummary co = summarise_collision_angles(r.setup, r.oracle);
        const CollisionAngleSummary cd = summarise_collision_angles(r.setup, r.dem);
        at_max_o += co.rests_at_max_angle;
        at_max_d += cd.rests_at_max_angle;
        const double o15 = dissipated_through_collision(r.oracle, 15);
        const double dm15 = dissipated_through_collision(r.dem, 15);
        t.add_row({(long long)r.setup.seed, (long long)co.collisions, (long long)cd.collisions,
                   co.mean_angle * degrees, cd.mean_angle * degrees, o15, dm15,
                   co.max_angle * degrees, co.relative_distance, cd.relative_distance,
                   (long long)co.rests_at_max_angle, (long long)cd.rests_at_max_angle,
                   (long long)r.oracle.rest_valley, (long long)r.dem.rest_valley,
                   r.oracle.travel_distance, r.dem.travel_distance, r.dem.energy_balance_error,
                   r.oracle.wall_seconds, r.dem.wall_seconds});
        angle_o.push_back(co.mean_angle);
        angle_d.push_back(cd.mean_angle);
        d15_o.push_back(o15);
        d15_d.push_back(dm15);
        lr_o.push_back(co.relative_distance);
        lr_d.push_back(cd.relative_distance);
        at_o.push_back(co.rests_at_max_angle);
        at_d.push_back(cd.rests_at_max_angle);
    }
    const std::string of_n = " of " + std::to_string(runs.size());
    s.check("the hard disc's first contacts lie at or below their valley angle, within its "
            "touch tolerance 100 rtol R",
            excess_o <= 1.0, "largest excess " + fmt(excess_o) + " of the allowance");
    s.check("the DEM's first contacts lie at or below their valley angle, within its peak "
            "overlap",
            excess_d <= 1.0, "largest excess " + fmt(excess_d) + " of the allowance");
    s.check("every run rests on the surface (DEM and oracle)", off_surface == 0,
            std::to_string(off_surface) + of_n + " do not");
    s.check("the DEM's ledger balances to 1e-3 of the start energy on every surface",
            worst_balance <= 1e-3, "largest " + fmt(worst_balance));

    // Fig. 5-19: the fraction of surfaces resting at the largest angle, in bins of L_r.
    Table p;
    p.name = "asperity_mixed_rest_probability";
    p.columns = {"L_r_bin_centre", "surfaces_oracle", "rest_at_max_oracle", "surfaces_dem",
                 "rest_at_max_dem"};
    constexpr int bins = 10;
    for (int b = 0; b < bins; ++b) {
        const double lo = double(b) / bins, hi = double(b + 1) / bins;
        int n_o = 0, k_o = 0, n_d = 0, k_d = 0;
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const auto in_bin = [&](double lr) {
                return lr >= lo && (lr < hi || (b == bins - 1 && lr <= 1.0 + 1e-9));
            };
            if (in_bin(lr_o[i])) {
                ++n_o;
                k_o += at_o[i];
            }
            if (in_bin(lr_d[i])) {
                ++n_d;
                k_d += at_d[i];
            }
        }
        p.add_row({0.5 * (lo + hi), (long long)n_o, n_o ? double(k_o) / n_o : std::nan(""),
                   (long long)n_d, n_d ? double(k_d) / n_d : std::nan("")});
    }

    // The cause of the disagreements: the first disagreeing surfaces (4; 2 quick) at 100 x G.
    Table st;
    st.name = "asperity_mixed_stiffer";
    st.columns = {"seed", "rest_valley_oracle", "rest_valley_dem_G1e11", "rest_valley_dem_G1e13",
                  "dem_G1e13_wall_s"};
    const std::size_t stiff_count = std::min<std::size_t>(disagree.size(), options.quick ? 2 : 4);
    std::vector<SurfaceRun> stiff(stiff_count);
    for (std::size_t k = 0; k < stiff_count; ++k) {
        Settings settings = mixed_settings(runs[disagree[k]].setup.seed);
        settings.push_back({"shear_modulus", 1e13});
        stiff[k].setup = asperity_setup(with(settings));
    }
    parallel_runs(stiff.size(), [&](std::size_t k) { stiff[k].dem = dem(stiff[k].setup); });
    double off_soft = 0.0, off_stiff = 0.0;
    for (std::size_t k = 0; k < stiff_count; ++k) {
        const SurfaceRun& r = runs[disagree[k]];
        st.add_row({(long long)r.setup.seed, (long long)r.oracle.rest_valley,
                    (long long)r.dem.rest_valley, (long long)stiff[k].dem.rest_valley,
                    stiff[k].dem.wall_seconds});
        off_soft += std::abs(r.dem.rest_valley - r.oracle.rest_valley);
        off_stiff += std::abs(stiff[k].dem.rest_valley - r.oracle.rest_valley);
    }
    if (stiff_count > 0)
        s.check("a 100 times stiffer G brings the disagreeing DEM runs closer to the hard disc",
                off_stiff < off_soft,
                "mean |valley difference| over " + std::to_string(stiff_count) +
                    " surfaces: " + fmt(off_soft / double(stiff_count)) + " at G = 1e11 Pa, " +
                    fmt(off_stiff / double(stiff_count)) + " at 1e13 Pa");

    Table summary;
    summary.name = "asperity_mixed_summary";
    summary.columns = {"quantity", "oracle", "dem"};
    const auto mean_of = [](const std::vector<double>& v) {
        double sum = 0;
        int n = 0;
        for (double x : v)
            if (!std::isnan(x)) {
                sum += x;
                ++n;
            }
        return n ? sum / n : std::nan("");
    };
    const auto range_of = [](const std::vector<double>& v, bool high) {
        double r = high ? -1e300 : 1e300;
        for (double x : v)
            if (!std::isnan(x)) r = high ? std::max(r, x) : std::min(r, x);
        return r;
    };
    const double rho_o = rank_correlation(angle_o, d15_o), rho_d = rank_correlation(angle_d, d15_d);
    summary.add_row({std::string("surfaces"), (long long)runs.size(), (long long)runs.size()});
    summary.add_row(
        {std::string("at rest on the surface"), (long long)rests_o, (long long)rests_d});
    summary.add_row({std::string("mean actual collision angle, average [deg]"),
                     mean_of(angle_o) * degrees, mean_of(angle_d) * degrees});
    summary.add_row({std::string("mean actual collision angle, lowest [deg]"),
                     range_of(angle_o, false) * degrees, range_of(angle_d, false) * degrees});
    summary.add_row({std::string("mean actual collision angle, highest [deg]"),
                     range_of(angle_o, true) * degrees, range_of(angle_d, true) * degrees});
    summary.add_row({std::string("Spearman rho(mean angle, dissipated at 15th)"), rho_o, rho_d});
    summary.add_row({std::string("fraction resting at the largest angle"),
                     double(at_max_o) / double(runs.size()),
                     double(at_max_d) / double(runs.size())});
    summary.add_row({std::string("same rest valley as the oracle"), std::nan(""),
                     double(agree) / double(runs.size())});
    summary.add_row(
        {std::string("DEM rests in an earlier valley"), std::nan(""), (long long)dem_earlier});
    summary.add_row(
        {std::string("DEM rests in a farther valley"), std::nan(""), (long long)dem_farther});
    summary.add_row({std::string("pass wall time on both cores [s]"), oracle_seconds, dem_seconds});

    Table points;
    points.name = "asperity_mixed_points";
    points.columns = {"series", "mean_angle [deg]", "dissipated_15 [J/m]"};
    for (std::size_t i = 0; i < runs.size(); ++i) {
        points.add_row({std::string("oracle"), angle_o[i] * degrees, d15_o[i]});
        points.add_row({std::string("dem"), angle_d[i] * degrees, d15_d[i]});
    }
    Figure f18;
    f18.name = "asperity_mixed_dissipation";
    f18.title = "Energy dissipated by the 15th collision against the average actual collision "
                "angle (Fig. 5-18)";
    f18.xlabel = "average actual collision angle [deg]";
    f18.ylabel = "dissipated by the 15th collision [J/m]";
    for (const char* e : {"oracle", "dem"})
        f18.curves.push_back(
            {points.name, "mean_angle [deg]", "dissipated_15 [J/m]", e, "points", "series", e});
    Figure f19;
    f19.name = "asperity_mixed_rest_probability";
    f19.title = "Fraction of surfaces resting at the largest collision angle against L_r "
                "(Fig. 5-19)";
    f19.xlabel = "L_r = S_gamma,max / S_stop";
    f19.ylabel = "fraction resting there";
    f19.curves.push_back(
        {p.name, "L_r_bin_centre", "rest_at_max_oracle", "oracle", "linespoints", "", ""});
    f19.curves.push_back(
        {p.name, "L_r_bin_centre", "rest_at_max_dem", "dem", "linespoints", "", ""});

    // A rank correlation in words: its sign where |rho| >= 0.2, else none.
    const auto trend = [](double rho) {
        return rho >= 0.2    ? std::string("rises with")
               : rho <= -0.2 ? std::string("falls with")
                             : std::string("shows no clear trend with");
    };
    s.discussion =
        "Average actual collision angles lie between " + fmt(range_of(angle_o, false) * degrees) +
        " and " + fmt(range_of(angle_o, true) * degrees) +
        " degrees (hard disc; the thesis "
        "reports 100-105 on its surfaces, whose distributions it gives only as figures). The "
        "energy dissipated by the 15th collision " +
        trend(rho_o) + " the average angle for the hard disc (Spearman rho " + fmt(rho_o) +
        ") and " + trend(rho_d) + " it for the DEM (" + fmt(rho_d) +
        "). In the reading gamma^c in [pi/2, pi] a larger angle is a steeper impact and should "
        "dissipate more; the thesis's 'the dissipated energy increases with the decrease in the "
        "average collision angle' is then the printed angle pi - gamma^c, as in asperity.gap. "
        "The disc "
        "rests in the valley of the largest collision angle on " +
        fmt(100.0 * at_max_o / double(runs.size()), "%.0f") +
        " % of the surfaces (hard disc) and " +
        fmt(100.0 * at_max_d / double(runs.size()), "%.0f") +
        " % (DEM); the thesis states 60 % or more. L_r is close to 1 whenever it does, by "
        "definition (the largest angle is met in the valley where the disc stops), so the "
        "rising curve of Fig. 5-19 is partly built in; the fraction itself is the finding. The "
        "DEM rests in the hard disc's valley on " +
        fmt(100.0 * agree / double(runs.size()), "%.0f") +
        " % of the surfaces; it stops earlier on " + std::to_string(dem_earlier) +
        " and farther on " + std::to_string(dem_farther) +
        ": on a mixed surface a small change in one impact (the finite contact's duration and "
        "the dashpot's work in sustained contacts) can carry the disc over a valley or not, so "
        "the valleys scatter both ways, unlike on the even surface (asperity.gap: never "
        "farther). The stiffer reruns move it towards the hard disc. Wall time on both "
        "cores: " +
        fmt(oracle_seconds) + " s for the oracle pass, " + fmt(dem_seconds) +
        " s for the DEM pass, over " + std::to_string(runs.size()) +
        " surfaces (targets for 250: 5 s and 60 s; the machine is shared, so a figure from "
        "another run may differ).";
    s.tables = {std::move(summary), std::move(t), std::move(p), std::move(st), std::move(points)};
    s.figures = {f18, f19};
    return s;
}

} // namespace demefg::cases
