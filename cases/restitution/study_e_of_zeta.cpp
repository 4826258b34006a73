// Study 1 — e(zeta), thesis Fig. 4-5: the kernel against the one-contact ODE for the four
// normal laws over the thesis's material sets, and what e depends on.
#include "cases/framework/study.hpp"
#include "cases/restitution/study_tools.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace demefg::cases {

using namespace restitution_tools;

Study restitution_e_of_zeta(const StudyOptions& options) {
    Study s;
    s.title = "Restitution coefficient against damping ratio (thesis Fig. 4-5)";
    s.question = "Does the kernel give the restitution coefficient e(zeta) of each normal law, "
                 "for the thesis's drop (r = 5 mm, H = 340 mm, g = 9.81 m/s^2) and material "
                 "sets, and is e independent of contact type, stiffness and density as the "
                 "thesis concludes?";
    s.oracle =
        "One-contact ODE m delta'' = m g - F(delta, delta') by CVODE, rtol 1e-12, root "
        "functions for the end of contact (oracles/contact/contact_ode.hpp). Closed forms with "
        "g = 0 for reference: Kawaguchi et al. (1992), thesis eq. 4.1 (linear full); "
        "Schwager & Poeschel (2007) (linear no_tension); Antypov & Elliott (2011) with "
        "alpha = sqrt(6) zeta (Hertz full) and, by their substitution delta = A x^(4/5), "
        "the linear no_tension law at zeta_eff = alpha/sqrt(5) (Hertz no_tension).";
    s.acceptance =
        "At the default dt_fraction 0.01: |e_dem - e_oracle| <= zeta w (1 + e) + "
        "w^2 with w = omega dt (pi f linear, 4.03 f Hertz): the first-order error of "
        "the lagged dashpot on approach and rebound plus the second-order sampling "
        "of the spring. Where the oracle says the bead rests on the base, the "
        "kernel must say so too, or the rebound it finds must be below that error bound at e = 0 "
        "(a rebound the kernel cannot resolve at this dt).";

    const double f = 0.01;
    std::vector<double> zetas;
    const double step = options.quick ? 0.15 : 0.05;
    for (double z = 0.0; z < 0.951; z += step)
        zetas.push_back(std::round(z * 100.0) / 100.0);

    Table t;
    t.name = "restitution_e_of_zeta";
    t.columns = {"law",         "material",   "series",           "damping_ratio",
                 "e_dem",       "e_oracle",   "e_closed_form_g0", "abs_error",
                 "error_bound", "dem_wall_s", "oracle_wall_s"};
    Table closed;
    closed.name = "restitution_closed_forms";
    closed.columns = {"damping_ratio", "kawaguchi", "schwager_poeschel", "antypov_elliott",
                      "hertz_no_tension"};
    for (double z = 0.0; z < 0.9999; z += 0.01) {
        const double ae = z < std::sqrt(5.0 / 6.0) - 1e-9
                              ? oracle::antypov_elliott_restitution(std::sqrt(6.0) * z)
                              : std::nan("");
        closed.add_row({z, oracle::kawaguchi_restitution(z),
                        oracle::linear_no_tension_restitution(z), ae,
                        oracle::hertz_no_tension_restitution(std::sqrt(6.0) * z)});
    }

    // law -> worst error ratio; law/zeta -> e per material (kernel and oracle)
    std::map<std::string, double> worst_ratio, worst_error;
    std::map<std::string, int> status_mismatch, rest_rows;
    std::map<std::pair<std::string, double>, std::vector<double>> e_dem_by, e_or_by;
    double dem_wall = 0, oracle_wall = 0;
    long runs = 0;
    for (const Law& law : laws()) {
        worst_ratio[law.label] = 0;
        worst_error[law.label] = 0;
        for (const Material& mat : materials(law.hertz)) {
            for (double z : zetas) {
                const double limit = law.label == "linear full"  ? 1.0
                                     : law.label == "hertz full" ? std::sqrt(5.0 / 6.0)
                                                                 : 1e300;
                if (!(z < limit)) continue; // the case refuses it: the contact never ends
                const Parameters p = with(join(join(law.settings, mat.settings),
                                               {{"damping_ratio", z}, {"dt_fraction", f}}));
                const RestitutionSetup setup = restitution_setup(p);
                RestitutionSetup g0 = setup;
                g0.gravity = 0.0;
                const std::optional<double> closed_form = restitution_closed_form(g0);
                std::optional<RestitutionMeasurement> dem, orc;
                try {
                    dem = run_restitution_dem(setup);
                } catch (const BeadAtRest&) {
                }
                try {
                    orc = run_restitution_oracle(setup);
                } catch (const std::runtime_error&) { // the ODE: the bead comes to rest
                }
                ++runs;
                const std::string series = law.label + " | " + mat.label;
                if (!dem || !orc) {
                    ++rest_rows[law.label];
                    // Agreement on "no rebound": a rebound the other side finds must be
                    // below what the kernel resolves at this dt (its error bound at e = 0).
                    const double other = dem ? dem->restitution_coefficient
                                             : (orc ? orc->restitution_coefficient : 0.0);
                    if (other > restitution_error_bound(z, 0.0, f, law.hertz))
                        ++status_mismatch[law.label];
                    t.add_row({law.label, mat.label, series, z,
                               dem ? Cell(dem->restitution_coefficient) : Cell("rests"),
                               orc ? Cell(orc->restitution_coefficient) : Cell("rests"),
                               closed_form ? *closed_form : std::nan(""), std::nan(""),
                               std::nan(""), dem ? dem->wall_seconds : std::nan(""),
                               orc ? orc->wall_seconds : std::nan("")});
                    continue;
                }
                const double err =
                    std::abs(dem->restitution_coefficient - orc->restitution_coefficient);
                const double bound =
                    restitution_error_bound(z, orc->restitution_coefficient, f, law.hertz);
                worst_ratio[law.label] = std::max(worst_ratio[law.label], err / bound);
                worst_error[law.label] = std::max(worst_error[law.label], err);
                e_dem_by[{law.label, z}].push_back(dem->restitution_coefficient);
                e_or_by[{law.label, z}].push_back(orc->restitution_coefficient);
                dem_wall += dem->wall_seconds;
                oracle_wall += orc->wall_seconds;
                t.add_row({law.label, mat.label, series, z, dem->restitution_coefficient,
                           orc->restitution_coefficient, closed_form ? *closed_form : std::nan(""),
                           err, bound, dem->wall_seconds, orc->wall_seconds});
            }
        }
    }

    for (const Law& law : laws()) {
        s.check("kernel e within the dt error bound of the ODE oracle, " + law.label,
                worst_ratio[law.label] <= 1.0,
                "max |error| " + fmt(worst_error[law.label]) + ", max error/bound " +
                    fmt(worst_ratio[law.label]));
        s.check("kernel and oracle agree where the bead rests on the base, " + law.label,
                status_mismatch[law.label] == 0,
                std::to_string(rest_rows[law.label]) + " rows at rest, " +
                    std::to_string(status_mismatch[law.label]) + " disagreements");
    }

    // Independence of stiffness and density: spread of e over the four materials at one zeta.
    Table spread;
    spread.name = "restitution_material_spread";
    spread.columns = {"law", "damping_ratio", "spread_dem", "spread_oracle"};
    std::map<std::string, double> worst_spread_dem, worst_spread_or, spread_mismatch;
    for (const auto& [key, values] : e_dem_by) {
        if (values.size() < 4) continue; // some materials rest: no spread to compare
        const auto& ov = e_or_by[key];
        const auto [dmin, dmax] = std::minmax_element(values.begin(), values.end());
        const auto [omin, omax] = std::minmax_element(ov.begin(), ov.end());
        const double sd = *dmax - *dmin, so = *omax - *omin;
        spread.add_row({key.first, key.second, sd, so});
        worst_spread_dem[key.first] = std::max(worst_spread_dem[key.first], sd);
        worst_spread_or[key.first] = std::max(worst_spread_or[key.first], so);
        const bool hertz = key.first.rfind("hertz", 0) == 0;
        const double bound = 2.0 * restitution_error_bound(key.second, *omax, f, hertz);
        spread_mismatch[key.first] =
            std::max(spread_mismatch[key.first], std::abs(sd - so) / bound);
    }
    for (const Law& law : laws())
        s.check("kernel reproduces the oracle's dependence on stiffness and density, " + law.label,
                spread_mismatch[law.label] <= 1.0,
                "largest spread over materials: kernel " + fmt(worst_spread_dem[law.label]) +
                    ", oracle " + fmt(worst_spread_or[law.label]));

    // Contact type: Hertz against linear at the same zeta (oracle and kernel, first material).
    double type_gap_oracle = 0, type_gap_dem = 0, type_gap_zeta = 0;
    for (double z : zetas) {
        const auto lo = e_or_by.find({"linear full", z}), ho = e_or_by.find({"hertz full", z});
        if (lo == e_or_by.end() || ho == e_or_by.end()) continue;
        const double gap = std::abs(lo->second[0] - ho->second[0]);
        if (gap > type_gap_oracle) {
            type_gap_oracle = gap;
            type_gap_zeta = z;
            type_gap_dem =
                std::abs(e_dem_by[{"linear full", z}][0] - e_dem_by[{"hertz full", z}][0]);
        }
    }
    s.check("the kernel resolves the difference between Hertz and linear e at equal zeta "
            "(larger than 5 times the largest kernel error of the two laws)",
            type_gap_dem > 5.0 * std::max(worst_error["linear full"], worst_error["hertz full"]),
            "largest |e_hertz - e_linear| " + fmt(type_gap_dem) + " (oracle " +
                fmt(type_gap_oracle) + ") at zeta = " + fmt(type_gap_zeta));

    // Discs (2D, mass per unit thickness, Hertz in PFC2D form) on a segment wall.
    Table discs;
    discs.name = "restitution_discs_2d";
    discs.columns = {"law", "damping_ratio", "e_dem", "e_oracle", "abs_error", "error_bound"};
    double worst_disc_ratio = 0;
    for (const Law& law : laws())
        for (double z : {0.0, 0.3, 0.6}) {
            // The stiff material sets: a unit-thickness disc with the soft ones (E = 1e7 Pa,
            // G = 3e7 Pa) would overlap more than half its radius at this drop.
            const Settings stiff = law.hertz
                                       ? Settings{{"shear_modulus", 3e10}, {"poisson_ratio", 0.3}}
                                       : Settings{{"effective_modulus", 1e9}};
            const RestitutionSetup setup = restitution_setup(
                with(join(join(law.settings, stiff), {{"dimension", "2"}, {"damping_ratio", z}})));
            const double e_dem = run_restitution_dem(setup).restitution_coefficient;
            const double e_or = run_restitution_oracle(setup).restitution_coefficient;
            const double bound = restitution_error_bound(z, e_or, f, law.hertz);
            worst_disc_ratio = std::max(worst_disc_ratio, std::abs(e_dem - e_or) / bound);
            discs.add_row({law.label, z, e_dem, e_or, std::abs(e_dem - e_or), bound});
        }
    s.check("2D discs on a segment: kernel e within the dt error bound of the oracle, all laws",
            worst_disc_ratio <= 1.0, "max error/bound " + fmt(worst_disc_ratio));
    s.tables.push_back(std::move(discs));

    s.discussion =
        "The thesis's conclusion that zeta is independent of contact type, stiffness and density "
        "holds only in part. Stiffness and density: for the viscous dashpot the one-contact "
        "equation is scale-free in the spring constant and the mass (linear: e depends on zeta "
        "alone; Hertz with the tangent dashpot: on alpha = sqrt(6) zeta alone), so e is "
        "independent of them but for gravity acting during the contact: the largest spread "
        "over the four materials is " +
        fmt(worst_spread_or["linear full"]) + " (linear full, oracle) and " +
        fmt(worst_spread_or["hertz full"]) +
        " (Hertz full) where all four rebound; at high damping the soft materials rest on the "
        "base while the stiff ones rebound (rows marked 'rests'). Contact type: refuted. At "
        "equal zeta the Hertz contact returns less than the linear one, by up to " +
        fmt(type_gap_oracle) + " at zeta = " + fmt(type_gap_zeta) +
        " (oracle); and the tension policy changes e more than either (no_tension against "
        "full). Kawaguchi's eq. 4.1 is the linear `full` law only. " +
        std::to_string(runs) + " kernel runs took " + fmt(dem_wall) + " s in all (" +
        fmt(1e6 * dem_wall / double(runs)) + " us each); the oracle " + fmt(oracle_wall) + " s (" +
        fmt(1e6 * oracle_wall / double(runs)) + " us each).";

    Figure fig;
    fig.name = "restitution_e_of_zeta";
    fig.title = "Restitution coefficient vs damping ratio (r = 5 mm, H = 340 mm)";
    fig.xlabel = "damping ratio zeta";
    fig.ylabel = "restitution coefficient e";
    fig.curves.push_back({"restitution_closed_forms", "damping_ratio", "kawaguchi",
                          "Kawaguchi eq. 4.1 (linear full)", "lines", "", ""});
    fig.curves.push_back({"restitution_closed_forms", "damping_ratio", "schwager_poeschel",
                          "Schwager-Poeschel (linear no_tension)", "lines", "", ""});
    fig.curves.push_back({"restitution_closed_forms", "damping_ratio", "antypov_elliott",
                          "Antypov-Elliott (Hertz full)", "lines", "", ""});
    fig.curves.push_back({"restitution_closed_forms", "damping_ratio", "hertz_no_tension",
                          "Antypov-Elliott substitution (Hertz no_tension)", "lines", "", ""});
    for (const Law& law : laws())
        fig.curves.push_back({"restitution_e_of_zeta", "damping_ratio", "e_dem",
                              "DEM " + law.label + " (all materials)", "points", "law", law.label});
    s.figures.push_back(fig);

    Figure err;
    err.name = "restitution_e_error";
    err.title = "Kernel error of e at dt_fraction 0.01";
    err.xlabel = "damping ratio zeta";
    err.ylabel = "|e_dem - e_oracle|";
    err.log_y = true;
    for (const Law& law : laws())
        err.curves.push_back({"restitution_e_of_zeta", "damping_ratio", "abs_error", law.label,
                              "points", "law", law.label});
    s.figures.push_back(err);

    s.tables.push_back(std::move(t));
    s.tables.push_back(std::move(spread));
    s.tables.push_back(std::move(closed));
    return s;
}

} // namespace demefg::cases
