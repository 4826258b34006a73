// Asperity study 3, `asperity.damping`: beta_n = 0.1 ... 0.9: collisions and energy lost per
// base disc, primary collision against total (thesis Fig. 5-8, 5-9, §5.4.1), and whether the
// travel depends on beta_n. Oracle: event-driven hard disc, e = Antypov-Elliott(sqrt(6)
// beta_n); DEM per-base-disc dashpot work from the contact list (thesis eq. 5.39-5.41).
#include "cases/asperity/study_tools.hpp"
#include "cases/framework/study.hpp"

#include <algorithm>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace demefg::cases {

using namespace asperity_tools;

Study asperity_damping(const StudyOptions& options) {
    Study s;
    s.title = "Damping ratio: collisions and energy lost per base disc (thesis Fig. 5-8, 5-9)";
    s.question = "How many collisions and how much energy does each base disc take for beta_n = "
                 "0.1 ... 0.9 (primary collision against total), and does the total travel "
                 "barely depend on beta_n, as the thesis claims (§5.4.1: both 0.1 and 0.9 stop "
                 "between the 19th and 20th base disc)?";
    s.oracle = "Event-driven hard disc, e = Antypov-Elliott(sqrt(6) beta_n); DEM per-base-disc "
               "dashpot work from the contact list (thesis eq. 5.39-5.41).";
    s.acceptance = "Hard disc: the rest valley varies by at most one over beta_n (the normal "
                   "energy at each new base disc is lost whatever e is, by chattering). Both: "
                   "more collisions on a base disc at beta_n = 0.1 than at 0.9. DEM: the primary "
                   "contact takes a larger share of a base disc's loss at 0.9 than at 0.1.";
    Table t;
    t.name = "asperity_damping";
    t.columns = {"damping_ratio",
                 "restitution",
                 "rest_valley_dem",
                 "rest_valley_oracle",
                 "collisions_disc2_dem",
                 "collisions_disc2_oracle",
                 "primary_share_disc2_dem",
                 "primary_share_disc2_oracle",
                 "energy_dissipated_dem [J/m]",
                 "energy_dissipated_oracle [J/m]",
                 "dem_wall_s",
                 "oracle_wall_s"};
    Table per;
    per.name = "asperity_loss_per_base_disc";
    per.columns = {"series", "base_disc", "distance [m]", "primary_loss [J/m]", "total_loss [J/m]"};
    std::vector<double> betas = {0.1, 0.2, 0.3, 0.4, 0.5, 0.9};
    if (options.quick) betas = {0.1, 0.5, 0.9};
    int valley_min = 1 << 30, valley_max = 0, dem_min = 1 << 30, dem_max = 0;
    double share_dem_01 = 0, share_dem_09 = 0;
    long coll_dem_01 = 0, coll_dem_09 = 0, coll_or_01 = 0, coll_or_09 = 0;
    Figure fig;
    fig.name = "asperity_loss_per_base_disc";
    fig.title = "Energy lost per base disc against distance: primary collision and total";
    fig.xlabel = "distance [m]";
    fig.ylabel = "energy lost [J/m]";
    for (double b : betas) {
        const AsperitySetup setup = asperity_setup(with({{"damping_ratio", b}}));
        const AsperityMeasurement d = dem(setup);
        const AsperityMeasurement o = oracle_for(setup);
        // Base disc 2 (index 1) is the first one the disc falls onto.
        auto share = [](const AsperityMeasurement& m) {
            return m.total_loss[1] > 0 ? m.primary_loss[1] / m.total_loss[1] : 0.0;
        };
        t.add_row({b, setup.restitution, (long long)d.rest_valley, (long long)o.rest_valley,
                   (long long)d.contacts_per_disc[1], (long long)o.contacts_per_disc[1], share(d),
                   share(o), d.energy_dissipated, o.energy_dissipated, d.wall_seconds,
                   o.wall_seconds});
        valley_min = std::min(valley_min, o.rest_valley);
        valley_max = std::max(valley_max, o.rest_valley);
        dem_min = std::min(dem_min, d.rest_valley);
        dem_max = std::max(dem_max, d.rest_valley);
        if (b == 0.1) {
            share_dem_01 = share(d);
            coll_dem_01 = d.contacts_per_disc[1];
            coll_or_01 = o.contacts_per_disc[1];
        }
        if (b == 0.9) {
            share_dem_09 = share(d);
            coll_dem_09 = d.contacts_per_disc[1];
            coll_or_09 = o.contacts_per_disc[1];
        }
        if (b == 0.1 || b == 0.9) {
            for (const auto& [label, m] : {std::pair{"dem", &d}, std::pair{"oracle", &o}}) {
                const std::string series = std::string(label) + " beta=" + fmt(b);
                for (std::size_t j = 1; j < m->total_loss.size(); ++j) {
                    if (m->total_loss[j] <= 0.0) break;
                    per.add_row({series, (long long)(j + 1), setup.spacing * double(j),
                                 m->primary_loss[j], m->total_loss[j]});
                }
                fig.curves.push_back({per.name, "distance [m]", "total_loss [J/m]",
                                      series + " total", "linespoints", "series", series});
                fig.curves.push_back({per.name, "distance [m]", "primary_loss [J/m]",
                                      series + " primary", "points", "series", series});
            }
        }
    }
    s.check("hard disc: rest valley varies by at most one over beta_n",
            valley_max - valley_min <= 1,
            "valleys " + std::to_string(valley_min) + " to " + std::to_string(valley_max));
    s.check("more collisions on base disc 2 at beta_n = 0.1 than at 0.9 (oracle)",
            coll_or_01 > coll_or_09,
            std::to_string(coll_or_01) + " against " + std::to_string(coll_or_09));
    s.check("more contacts on base disc 2 at beta_n = 0.1 than at 0.9 (DEM)",
            coll_dem_01 > coll_dem_09,
            std::to_string(coll_dem_01) + " against " + std::to_string(coll_dem_09));
    s.check("DEM: the primary contact's share of base disc 2's loss is larger at 0.9 than at 0.1",
            share_dem_09 > share_dem_01, fmt(share_dem_09) + " against " + fmt(share_dem_01));
    s.discussion = "Hard disc: rest valleys " + std::to_string(valley_min) + " to " +
                   std::to_string(valley_max) +
                   " over beta_n: the thesis's claim holds for the hard disc. DEM at G = 100 GPa: "
                   "rest valleys " +
                   std::to_string(dem_min) + " to " + std::to_string(dem_max) +
                   ": the DEM travel does depend on beta_n there (dashpot work in sustained "
                   "contacts grows with beta_n), so the claim does not hold for the DEM at the "
                   "thesis stiffness.";
    s.tables = {std::move(t), std::move(per)};
    s.figures = {fig};
    return s;
}

} // namespace demefg::cases
