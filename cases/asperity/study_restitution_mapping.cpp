// Asperity study 5, `asperity.restitution_mapping`: which restitution mapping, Kawaguchi's
// linear-spring formula (thesis eq. 5.21) or Antypov & Elliott's Hertz-dashpot e, makes the
// hard disc agree with the Hertz DEM, and by how much. Oracle: event-driven hard disc with
// either e; DEM at G = 1e12 Pa (overlap error reduced).
#include "cases/asperity/study_tools.hpp"
#include "cases/framework/study.hpp"

#include <algorithm>
#include <chrono>
#include <string>

namespace demefg::cases {

using namespace asperity_tools;

Study asperity_restitution_mapping(const StudyOptions&) {
    Study s;
    s.title = "Which restitution mapping makes the hard disc agree with the Hertz DEM";
    s.question = "The hard disc needs e; the thesis takes Kawaguchi's linear-spring formula "
                 "(eq. 5.21), the DEM has a Hertz spring with a viscous dashpot whose e is "
                 "Antypov & Elliott's. Which one makes the oracle's trajectory agree with the "
                 "DEM's, and by how much?";
    s.oracle = "Event-driven hard disc with e = kawaguchi(beta_n) and with e = "
               "antypov_elliott(sqrt(6) beta_n); DEM at G = 1e12 Pa (overlap error reduced).";
    s.acceptance = "The hard disc's rest valley is the same with either mapping (the normal "
                   "energy at a new base disc is lost by chattering whatever e is), and the two "
                   "mappings' RMS vx errors over the first second differ by less than a factor "
                   "4: the mapping changes the bounce pattern, not the travel. Which one is "
                   "closer is reported, not assumed.";
    Table t;
    t.name = "asperity_restitution_mapping";
    t.columns = {"damping_ratio",
                 "e_kawaguchi",
                 "e_hertz",
                 "rms_vx_error_kawaguchi [m/s]",
                 "rms_vx_error_hertz [m/s]",
                 "rest_valley_dem",
                 "rest_valley_kawaguchi",
                 "rest_valley_hertz",
                 "wall_s"};
    for (double b : {0.1, 0.5, 0.9}) {
        const auto tb = std::chrono::steady_clock::now();
        const Settings st = {{"damping_ratio", b}, {"shear_modulus", 1e12}};
        Settings sk = st;
        sk.push_back({"restitution_from", "kawaguchi"});
        const AsperitySetup hertz = asperity_setup(with(st));
        const AsperitySetup kaw = asperity_setup(with(sk));
        const AsperityMeasurement d = dem(hertz);
        const AsperityMeasurement oh = oracle_for(hertz);
        const AsperityMeasurement ok = oracle_for(kaw);
        const double eh = trajectory_error(d.samples, oh.samples, trajectory_window).rms_vx;
        const double ek = trajectory_error(d.samples, ok.samples, trajectory_window).rms_vx;
        t.add_row({b, kaw.restitution, hertz.restitution, ek, eh, (long long)d.rest_valley,
                   (long long)ok.rest_valley, (long long)oh.rest_valley, seconds_since(tb)});
        s.check("same hard-disc rest valley with either mapping, beta_n = " + fmt(b),
                oh.rest_valley == ok.rest_valley,
                std::to_string(oh.rest_valley) + " (Hertz) and " + std::to_string(ok.rest_valley) +
                    " (Kawaguchi)");
        const double ratio = std::max(eh, ek) / std::max(std::min(eh, ek), 1e-300);
        s.check("the mappings' trajectory errors differ by < 4x, beta_n = " + fmt(b), ratio < 4.0,
                "RMS vx error " + fmt(eh) + " (Hertz) against " + fmt(ek) +
                    " m/s (Kawaguchi): " + (eh <= ek ? "Hertz" : "Kawaguchi") + " closer");
    }
    s.discussion = "The rest valley does not depend on e (the normal energy at a new base disc "
                   "is lost either way); the bounce pattern does. Neither mapping is uniformly "
                   "closer to the Hertz DEM (table): at low damping the DEM's gravity-loaded, "
                   "oblique contacts rebound less than Antypov-Elliott's free impact, which "
                   "Kawaguchi's larger e happens to offset.";
    s.tables = {std::move(t)};
    return s;
}

} // namespace demefg::cases
