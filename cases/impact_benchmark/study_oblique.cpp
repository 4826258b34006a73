// Study — Chung & Ooi tests 4-6, oblique impacts on a rigid plane: the incident angle swept at
// constant speed (test 4, alumina, mu = 0.092, e = 0.98), the tangential speed swept at constant
// normal speed (test 5, steel, R = 10 um, mu = 0.3, e = 1), the incident spin swept (test 6,
// aluminium alloy, mu = 0.4, e = 0.5). The kernel (hertz + mindlin/force with the mapped
// material, viscous dashpot for e < 1) against the oblique contact ODE of the paper's
// Hertz-Mindlin law: dt orders at one stick-slip and one sliding point per test, and the
// paper's curves over Kratos's 17 angles (5 ... 85 deg) with the rigid-body map beside them.
#include "cases/framework/study.hpp"
#include "cases/impact_benchmark/case.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

namespace demefg::cases {

namespace {

Parameters oblique(int test, double angle_deg, double steps) {
    Parameters p = impact_benchmark_parameters();
    p.set("test", std::to_string(test));
    p.set("incident_angle", angle_deg);
    p.set("steps_per_contact", steps);
    p.check_applicability();
    return p;
}

/// One plotted quantity of a test, from a measurement.
struct Quantity {
    std::string name; ///< column stem
    std::function<double(const ImpactBenchmarkSetup&, const ImpactBenchmarkMeasurement&)> of;
};

std::vector<Quantity> quantities(int test) {
    using S = ImpactBenchmarkSetup;
    using M = ImpactBenchmarkMeasurement;
    switch (test) {
    case 4:
        return {{"e_t", [](const S&, const M& m) { return *m.tangential_restitution; }},
                {"rebound_angle_deg",
                 [](const S&, const M& m) { return *m.local_rebound_angle * 180.0 / M_PI; }},
                {"spin", [](const S&, const M& m) { return *m.spin; }}};
    case 5:
        return {{"Psi_2",
                 [](const S& s, const M& m) {
                     return *m.rebound_slip / (s.friction * m.restitution * s.approach_speed);
                 }},
                {"R_omega_over_mu_V", [](const S& s, const M& m) {
                     return -s.first.radius * *m.spin / (s.friction * s.approach_speed);
                 }}};
    default: // 6
        return {{"beta", [](const S&, const M& m) { return *m.contact_tangential_restitution; }},
                {"tan_recoil", [](const S& s, const M& m) {
                     return *m.rebound_slip / (m.restitution * s.approach_speed);
                 }}};
    }
}

/// The kernel's differences to the ODE in units of V: e, v_t', R omega'.
struct Differences {
    double e = 0, v_t = 0, r_omega = 0;
    double worst() const { return std::max({e, v_t, r_omega}); }
};
Differences differences(const ImpactBenchmarkSetup& s, const ImpactBenchmarkMeasurement& k,
                        const ImpactBenchmarkMeasurement& o) {
    const double V = s.approach_speed;
    return {std::abs(k.restitution - o.restitution),
            std::abs(*k.tangential_velocity - *o.tangential_velocity) / V,
            s.first.radius * std::abs(*k.spin - *o.spin) / V};
}

/// w = omega_peak dt at dt = T_c/steps (the normal tangent frequency at the peak overlap).
double omega_dt(double steps) {
    return std::sqrt(15.0 / 8.0) * 2.943275 / steps;
}

} // namespace

Study impact_benchmark_oblique(const StudyOptions& options) {
    Study s;
    s.title = "Chung & Ooi tests 4-6: oblique impacts on a rigid plane";
    s.question = "Does the kernel's Hertz-Mindlin contact, with the material mapped from the "
                 "paper's E and nu, reproduce the exact oblique impacts of tests 4-6 (tangential "
                 "restitution, rebound angle and spin against the incident angle), at what order "
                 "in dt, and where does the rigid-body theory the paper plots beside them hold?";
    s.oracle = "The oblique contact ODE (oracles/contact/oblique_contact_ode.hpp, CVODE rtol "
               "1e-11, stick/slip switches as roots) of the paper's law: k_H = (4/3) E* sqrt(R*), "
               "k_t = 8 G* sqrt(R* delta) incremental on the force (mindlin/force), Coulomb cap "
               "mu max(F_n, 0), the lever arm R - delta/2; the rigid-body impulse map "
               "(oracles/granular/rigid_impact.hpp; Maw, Barber & Fawcett 1976) in gross "
               "sliding.";
    s.acceptance = "e, v_t' and R omega' converge at order >= 1/2 of the expected 1 on the three "
                   "finest steps (or reach 10 x the ODE's 1e-8); over the curves at T_c/400 every "
                   "difference to the ODE is below w = omega dt (a first-order error of unit "
                   "constant in the normal frequency at the peak); where the ODE slides from "
                   "touch to separation without a dashpot (test 5) the ODE equals the rigid map "
                   "to 1e-7 of V.";
    const std::vector<double> resolutions = options.quick
                                                ? std::vector<double>{50, 100, 200, 400}
                                                : std::vector<double>{50, 100, 200, 400, 800};
    // Convergence: one point where the contact sticks and slips, one where it slides.
    Table t;
    t.name = "impact_benchmark_oblique";
    t.columns = {"series",        "T_c/dt",       "e_error", "v_t_error [V]", "R_omega_error [V]",
                 "kernel_wall_s", "oracle_wall_s"};
    struct Point {
        int test;
        double angle;
    };
    const Point points[] = {{4, 10}, {4, 60}, {5, 20}, {5, 70}, {6, 30}, {6, 80}};
    std::ostringstream notes;
    for (const Point& c : points) {
        const ImpactBenchmarkSetup base = impact_benchmark_setup(oblique(c.test, c.angle, 200));
        const ImpactBenchmarkMeasurement exact = run_impact_benchmark_oracle(base);
        std::ostringstream name;
        name << "test " << c.test << " at " << c.angle << " deg ("
             << (*exact.gross_sliding ? "sliding" : "stick-slip") << ")";
        std::vector<double> dt, e_err, v_err, w_err;
        for (double steps : resolutions) {
            const ImpactBenchmarkSetup setup =
                impact_benchmark_setup(oblique(c.test, c.angle, steps));
            const ImpactBenchmarkMeasurement k = run_impact_benchmark_dem(setup);
            const Differences d = differences(setup, k, exact);
            dt.push_back(1.0 / steps);
            e_err.push_back(d.e);
            v_err.push_back(d.v_t);
            w_err.push_back(d.r_omega);
            t.add_row(
                {name.str(), steps, d.e, d.v_t, d.r_omega, k.wall_seconds, exact.wall_seconds});
        }
        // rtol 1e-11 on quantities of order 1; the Hertz law and mindlin's delta^{1/2}
        // integrated in t to delta = 0 resolve ~ 1e3 rtol (the ODE's self-test)
        const double oracle_tolerance = 1e-8;
        s.convergence({name.str() + ": e", dt, e_err, 1.0, oracle_tolerance, std::nullopt});
        // While the contact slides, F_t = -mu N: the error of the normal impulse m V de (the
        // e series above, the lagged dashpot's) passes into v_t' as mu de and into R omega' as
        // mu de / kappa, a floor the tangential errors cannot fall below.
        const double kappa = base.effective_inertia_factor;
        const double mu_de = base.friction * e_err.back();
        const std::optional<ErrorFloor> v_floor =
            mu_de > 0.0 ? std::optional<ErrorFloor>(ErrorFloor{
                              mu_de, "mu x the e error: the normal impulse's error in slip"})
                        : std::nullopt;
        const std::optional<ErrorFloor> w_floor =
            mu_de > 0.0 ? std::optional<ErrorFloor>(ErrorFloor{
                              mu_de / kappa, "mu/kappa x the e error: the normal impulse's "
                                             "error in slip"})
                        : std::nullopt;
        s.convergence({name.str() + ": v_t'", dt, v_err, 1.0, oracle_tolerance, v_floor});
        s.convergence({name.str() + ": R omega'", dt, w_err, 1.0, oracle_tolerance, w_floor});
        notes << name.str() << ": observed orders e " << observed_order(dt, e_err) << ", v_t' "
              << observed_order(dt, v_err) << ", R omega' " << observed_order(dt, w_err)
              << "; finest " << e_err.back() << ", " << v_err.back() << ", " << w_err.back()
              << ". ";
    }
    s.tables.push_back(t);

    // The paper's curves: Kratos's angles 90 i/18, i = 1 ... 17.
    const double curve_steps = 400;
    const double band = omega_dt(curve_steps);
    double worst_curve = 0, worst_rigid = 0;
    int rigid_points = 0, inconsistent_points = 0;
    std::ostringstream inconsistent;
    for (int test : {4, 5, 6}) {
        Table c;
        c.name = "impact_benchmark_test" + std::to_string(test);
        c.columns = {"angle_deg", "abscissa", "ode_regime"};
        const auto qs = quantities(test);
        for (const Quantity& q : qs)
            for (const char* engine : {"kernel_", "ode_", "rigid_"})
                c.columns.push_back(engine + q.name);
        c.columns.push_back("worst_difference [V]");
        c.columns.push_back("kernel_wall_s");
        const int count = options.quick ? 9 : 17;
        for (int i = 1; i <= count; ++i) {
            const double angle = 90.0 * i / (count + 1);
            const ImpactBenchmarkSetup setup =
                impact_benchmark_setup(oblique(test, angle, curve_steps));
            const ImpactBenchmarkMeasurement k = run_impact_benchmark_dem(setup);
            const ImpactBenchmarkMeasurement o = run_impact_benchmark_oracle(setup);
            const ImpactBenchmarkMeasurement r = run_impact_benchmark_rigid(setup);
            const Differences d = differences(setup, k, o);
            const double V = setup.approach_speed;
            // Without a dashpot int N dt = m (1 + e) V, and a contact that sticks at any time
            // has |J_t| < mu int N dt: an ODE result on the cap although it reports a stick
            // phase contradicts itself (not the kernel's error: counted and excluded).
            const bool self_consistent =
                setup.damping_ratio > 0.0 || *o.gross_sliding ||
                std::abs(*o.tangential_velocity - setup.first.tangential_velocity) <
                    (1.0 - 1e-6) * setup.friction * (1.0 + o.restitution) * V;
            if (self_consistent) {
                worst_curve = std::max(worst_curve, d.worst() / band);
            } else {
                inconsistent << "test " << test << " at " << angle << " deg; ";
                ++inconsistent_points;
            }
            // Gross sliding without a dashpot: J_t = -mu m (1 + e) V exactly, so v_t' is the
            // rigid map's to the ODE's tolerance; omega' differs by the lever arm R - delta/2,
            // by at most delta_max/(2R) relative.
            if (*o.gross_sliding && setup.damping_ratio == 0.0 &&
                r.rebound_slip.value() * o.rebound_slip.value() > 0.0) {
                ++rigid_points;
                const double delta_max = setup.contact_duration_elastic * V / 2.943275;
                const double spin_change = std::abs(*r.spin - setup.first.spin);
                const double arm_bound =
                    delta_max / (2.0 * setup.first.radius) * setup.first.radius * spin_change / V;
                const Differences dr = differences(setup, o, r);
                worst_rigid =
                    std::max({worst_rigid, dr.v_t / 1e-7, dr.r_omega / (arm_bound + 1e-7)});
            }
            std::vector<Cell> row = {angle, impact_benchmark_abscissa(setup),
                                     std::string(*o.gross_sliding ? "sliding" : "stick-slip")};
            for (const Quantity& q : qs)
                for (const ImpactBenchmarkMeasurement* m : {&k, &o, &r})
                    row.push_back(q.of(setup, *m));
            row.push_back(d.worst());
            row.push_back(k.wall_seconds);
            c.add_row(row);
        }
        for (const Quantity& q : qs) {
            Figure f;
            f.name = c.name + "_" + q.name;
            f.title = "Test " + std::to_string(test) + ": " + q.name;
            f.xlabel = test == 4   ? "incident angle [deg]"
                       : test == 5 ? "Psi_1 = u0 / (mu V)"
                                   : "(7/2) mu (1 + e) V / u0";
            f.ylabel = q.name;
            f.log_x = test == 6;
            const std::string x = test == 4 ? "angle_deg" : "abscissa";
            f.curves.push_back(
                {c.name, x, "kernel_" + q.name, "kernel, T_c/400", "points", "", ""});
            f.curves.push_back({c.name, x, "ode_" + q.name, "contact ODE", "lines", "", ""});
            f.curves.push_back({c.name, x, "rigid_" + q.name, "rigid body", "lines", "", ""});
            s.figures.push_back(f);
        }
        s.tables.push_back(c);
    }
    std::ostringstream dc, dr;
    dc << "worst difference / w = " << worst_curve << " (w = " << band << ")";
    s.check("over the curves of tests 4-6 at T_c/400 the kernel's e, v_t' and R omega' lie "
            "within w = omega dt of V of the ODE (where the ODE is self-consistent)",
            worst_curve <= 1.0, dc.str());
    dr << rigid_points << " points; worst difference / bound " << worst_rigid;
    s.check("where the undamped contact slides throughout and the rigid map slides too (test 5), "
            "the ODE's v_t' equals the rigid map's to 1e-7 of V and R omega' to within the lever "
            "arm's delta_max/(2R) relative",
            rigid_points >= 3 && worst_rigid <= 1.0, dr.str());
    std::ostringstream di;
    di << inconsistent_points << " points: " << inconsistent.str();
    s.check("the oblique ODE is self-consistent at every curve point (no stick phase with "
            "|J_t| = mu int N dt)",
            inconsistent_points == 0, di.str());
    s.discussion =
        notes.str() +
        "The kernel follows the ODE of the paper's contact over every curve; its error is first "
        "order (the stick/slip switches and the ends fall inside steps, the dashpot acts on the "
        "lagged velocity). The rigid-body curves depart from the compliant ones where the "
        "contact sticks or the tangential spring reverses the slip (small incident angles in "
        "tests 4 and 5, large (7/2) mu (1 + e) V / u0 in test 6: beta > 0, which the rigid "
        "theory cannot give), and meet them in gross sliding; with the dashpot of tests 4 and 6 "
        "they differ there too, by its pull near separation (int N dt > m (1 + e) V) and the "
        "brief stick at touch.";
    return s;
}

} // namespace demefg::cases
