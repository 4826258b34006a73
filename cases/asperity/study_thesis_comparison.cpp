// Asperity study 7, `asperity.thesis_comparison`: the thesis's statements (§5.3,
// §5.4.1-5.4.3) beside our DEM (G = 100 GPa, thesis set-up) and hard-disc oracle: rest
// valleys, mean deceleration per metre, strain energy after 0.5 m. Oracle: event-driven hard
// disc, e = Antypov-Elliott(sqrt(6) beta_n).
#include "cases/asperity/study_tools.hpp"
#include "cases/framework/study.hpp"

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

namespace demefg::cases {

using namespace asperity_tools;

namespace {

/// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// vx against distance over the travel (to the oracle's first arrival in its rest valley):
/// the mean deceleration per metre of the saw-tooth (thesis §5.3: 0.25 m/s per m).
double velocity_gradient(const AsperityMeasurement& m, double travel_end) {
    std::vector<double> x, v;
    const double x0 = m.samples.front().x;
    for (const auto& s : m.samples) {
        if (s.x - x0 > travel_end) break;
        x.push_back(s.x - x0);
        v.push_back(s.vx);
    }
    return -slope(x, v);
}

/// The thesis's rest valley of the hard disc for beta_n = 0.1 and 0.9 at v0 = 0.5 m/s (§5.4.1):
/// at rest between the 19th and 20th base disc.
constexpr int thesis_rest_valley = 19;

} // namespace

Study asperity_thesis_comparison(const StudyOptions&) {
    Study s;
    s.title = "The thesis's statements (§5.3, §5.4.1-5.4.3) beside our DEM and oracle";
    s.question = "What the thesis reports for the disc on the asperity surface, and what our "
                 "DEM (G = 100 GPa, thesis set-up) and hard-disc oracle give.";
    s.oracle = "Event-driven hard disc, e = Antypov-Elliott(sqrt(6) beta_n).";
    s.acceptance = "The thesis's numbers are read off figures, so most rows are shown, not "
                   "asserted. Asserted: both engines come to rest on the surface; the oracle "
                   "rests where the thesis says (between the 19th and 20th base disc for "
                   "beta_n = 0.1 and 0.9, a whole-valley count, no tolerance); the DEM's rest "
                   "valley depends on beta_n; the oracle's mean deceleration is within a factor "
                   "2 of the thesis's 0.25 m/s per m.";
    Table t;
    t.name = "asperity_thesis_comparison";
    t.columns = {"quantity", "thesis", "dem", "oracle"};
    const AsperitySetup base = asperity_setup(with({}));
    const AsperityMeasurement d = dem(base);
    const AsperityMeasurement o = oracle_for(base);
    const double travel = o.travel_distance;
    const double grad_o = velocity_gradient(o, travel);
    const double grad_d = velocity_gradient(d, std::min(travel, d.travel_distance));
    t.add_row({std::string("rest valley, beta_n = 0.5, v0 = 0.5 m/s"),
               std::string("DEM = analytic (Fig. 5-7)"), (long long)d.rest_valley,
               (long long)o.rest_valley});
    t.add_row(
        {std::string("mean deceleration dvx/dx [m/s per m], v0 = 0.5"), 0.25, grad_d, grad_o});
    t.add_row({std::string("... per base disc [m/s]"), 0.013, grad_d * base.spacing,
               grad_o * base.spacing});
    std::vector<int> dem_valleys, oracle_valleys; // beta_n = 0.1, 0.9
    for (double b : {0.1, 0.9}) {
        const AsperitySetup sb = asperity_setup(with({{"damping_ratio", b}}));
        const AsperityMeasurement db = dem(sb), ob = oracle_for(sb);
        t.add_row({"rest valley, beta_n = " + fmt(b, "%.1f") + ", v0 = 0.5 m/s",
                   std::to_string(thesis_rest_valley) + " (between the 19th and 20th base disc)",
                   (long long)db.rest_valley, (long long)ob.rest_valley});
        dem_valleys.push_back(db.rest_valley);
        oracle_valleys.push_back(ob.rest_valley);
    }
    const AsperitySetup s10 =
        asperity_setup(with({{"damping_ratio", 0.9}, {"initial_velocity", 1.0}}));
    const AsperityMeasurement d10 = dem(s10);
    double max_strain = 0, after = 0;
    for (std::size_t i = 0; i < d10.samples.size(); ++i) {
        max_strain = std::max(max_strain, d10.strain[i]);
        if (d10.samples[i].x - d10.samples.front().x > 0.5) after = std::max(after, d10.strain[i]);
    }
    t.add_row({std::string("strain energy after 0.5 m / its maximum, beta_n = 0.9, v0 = 1"),
               std::string("nearly zero"), after / max_strain, std::string("(no overlap)")});
    s.check("both engines come to rest on the surface", d.rest_valley > 0 && o.rest_valley > 0,
            "valleys " + std::to_string(d.rest_valley) + " and " + std::to_string(o.rest_valley));
    s.check("the oracle rests between the 19th and 20th base disc for beta_n = 0.1 and 0.9, as "
            "the thesis reports",
            oracle_valleys[0] == thesis_rest_valley && oracle_valleys[1] == thesis_rest_valley,
            "valleys " + std::to_string(oracle_valleys[0]) + " and " +
                std::to_string(oracle_valleys[1]));
    s.check("the hard disc's rest valley does not depend on beta_n (0.1, 0.5, 0.9)",
            oracle_valleys[0] == o.rest_valley && oracle_valleys[1] == o.rest_valley,
            "valleys " + std::to_string(oracle_valleys[0]) + ", " + std::to_string(o.rest_valley) +
                ", " + std::to_string(oracle_valleys[1]));
    s.check("the DEM's rest valley depends on beta_n (0.1 against 0.9)",
            dem_valleys[0] != dem_valleys[1],
            "valleys " + std::to_string(dem_valleys[0]) + " and " + std::to_string(dem_valleys[1]));
    s.check("oracle mean deceleration within a factor 2 of the thesis's 0.25 m/s per m",
            grad_o > 0.125 && grad_o < 0.5, fmt(grad_o) + " m/s per m");
    s.discussion =
        "The oracle reproduces the thesis's rest valley (" + std::to_string(thesis_rest_valley) +
        ") for beta_n = 0.1 and 0.9; the DEM at the thesis stiffness rests in valley " +
        std::to_string(dem_valleys[0]) + " for beta_n = 0.1 and " + std::to_string(dem_valleys[1]) +
        " for 0.9 (" + std::to_string(d.rest_valley) +
        " for 0.5): its travel depends on beta_n, the hard disc's does not (study "
        "asperity.damping). The strain energy after 0.5 m is " +
        fmt(after / max_strain) + " of its maximum, not nearly zero as the thesis reads Fig. 5-10.";
    s.tables = {std::move(t)};
    return s;
}

} // namespace demefg::cases
