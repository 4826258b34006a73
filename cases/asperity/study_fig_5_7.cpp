// Asperity study 1, `asperity.fig_5_7`: horizontal velocity against distance for
// v0 = 0.3, 0.5, 1.0 m/s (thesis Fig. 5-7, §5.3), DEM at the thesis stiffness against the
// hard disc: RMS error of vx over the first second, rest valleys. Oracle: event-driven hard
// disc (closed-form flights, CVODE slides at rtol 1e-10), e = Antypov-Elliott(sqrt(6) beta_n), same
// sample instants.
#include "cases/asperity/study_tools.hpp"
#include "cases/framework/study.hpp"

#include <chrono>
#include <string>
#include <utility>

namespace demefg::cases {

using namespace asperity_tools;

Study asperity_fig_5_7(const StudyOptions&) {
    Study s;
    s.title = "Horizontal velocity against distance (thesis Fig. 5-7)";
    s.question = "Does the Hertz DEM at the thesis stiffness (G = 100 GPa) reproduce the hard-disc "
                 "travel for v0 = 0.3, 0.5 and 1.0 m/s: the saw-tooth of vx against distance, "
                 "the rest valley, the distance?";
    s.oracle = "Event-driven hard disc (flights in closed form, slides by CVODE at rtol 1e-10, "
               "chattering ended below 1e-5 m/s), "
               "e = Antypov-Elliott(sqrt(6) beta_n); the same sample instants as the DEM.";
    s.acceptance =
        "Over the first second (five base discs at 0.5 m/s) the RMS of vx_dem - vx_oracle is "
        "below 5 % of v0: the DEM's trajectory differs by its overlap and contact duration, "
        "~(m v_n^2/k_H)^(2/5) = 0.1 mm and 3 ms per impact, which shift the saw-tooth by a few "
        "percent of a period. The DEM adds dashpot dissipation in sustained contacts (a hard "
        "disc has none), so it never rests beyond the oracle: rest_valley_dem <= "
        "rest_valley_oracle.";
    Table t;
    t.name = "asperity_fig_5_7";
    t.columns = {
        "v0 [m/s]",          "rest_valley_dem",      "rest_valley_oracle",      "travel_dem [m]",
        "travel_oracle [m]", "time_to_rest_dem [s]", "time_to_rest_oracle [s]", "collisions_dem",
        "collisions_oracle", "rms_vx_error_1s/v0",   "max_x_error_1s [m]",      "dem_wall_s",
        "oracle_wall_s"};
    Table curves;
    curves.name = "asperity_fig_5_7_curves";
    curves.columns = {"series", "distance [m]", "horizontal_velocity [m/s]"};
    Figure fig;
    fig.name = "asperity_fig_5_7";
    fig.title = "Horizontal velocity against distance, DEM (G = 100 GPa) and hard-disc oracle";
    fig.xlabel = "distance [m]";
    fig.ylabel = "v_x [m/s]";
    for (double v0 : {0.3, 0.5, 1.0}) {
        const AsperitySetup setup = asperity_setup(with({{"initial_velocity", v0}}));
        const AsperityMeasurement d = dem(setup);
        const AsperityMeasurement o = oracle_for(setup);
        const TrajectoryError err = trajectory_error(d.samples, o.samples, trajectory_window);
        const double rel = err.rms_vx / setup.initial_velocity;
        t.add_row({setup.initial_velocity, (long long)d.rest_valley, (long long)o.rest_valley,
                   d.travel_distance, o.travel_distance, d.time_to_rest, o.time_to_rest,
                   (long long)d.collision_count, (long long)o.collision_count, rel, err.max_dx,
                   d.wall_seconds, o.wall_seconds});
        for (const auto& [label, m] : {std::pair{"dem", &d}, std::pair{"oracle", &o}}) {
            const std::string series = std::string(label) + " v0=" + fmt(v0, "%.1f");
            const double x0 = m->samples.front().x;
            for (const auto& smp : m->samples)
                curves.add_row({series, smp.x - x0, smp.vx});
            fig.curves.push_back({curves.name, "distance [m]", "horizontal_velocity [m/s]", series,
                                  "lines", "series", series});
        }
        s.check("RMS vx error over the first second <= 5% of v0, v0 = " + fmt(v0, "%.1f"),
                rel <= 0.05, fmt(100 * rel) + " % (max |dx| " + fmt(err.max_dx) + " m)");
        s.check("the DEM rests no farther than the hard disc, v0 = " + fmt(v0, "%.1f"),
                d.rest_valley <= o.rest_valley,
                "valley " + std::to_string(d.rest_valley) + " (DEM) against " +
                    std::to_string(o.rest_valley) + " (oracle)");
    }
    s.discussion = "The saw-tooth agrees over the first base discs, but at the thesis stiffness "
                   "the DEM loses more energy per base disc than the hard disc (dashpot work in "
                   "contacts that last: gravity-loaded chattering merges into one contact, "
                   "collision_count counts episodes) and rests valleys earlier; study 2 shows the "
                   "DEM's rest valley moving to the oracle's as G grows.";
    s.tables = {std::move(t), std::move(curves)};
    s.figures = {fig};
    return s;
}

} // namespace demefg::cases
