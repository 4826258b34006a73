// Study — Chung & Ooi tests 7-8, impacts of two spheres: two identical aluminium-alloy spheres
// head on with incident spins (test 7), and a spinning sphere against a larger, stiffer and
// heavier one at rest (test 8, Kratos's partner). The kernel runs both bodies; the oracle is
// the oblique contact ODE on the reduced one-body problem of the case card (m*, R1, kappa*:
// exact for identical spheres, to (m1/m2)(delta/R1) ~ 1e-8 for test 8), mapped back by the
// impulses; the rigid-body pair map (oracles/granular/rigid_impact.hpp pair_impact) beside it.
#include "cases/framework/study.hpp"
#include "cases/impact_benchmark/case.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demefg::cases {

namespace {

Parameters pair_test(int test, double angle_deg, double steps, const std::string& spins = "") {
    Parameters p = impact_benchmark_parameters();
    p.set("test", std::to_string(test));
    p.set("incident_angle", angle_deg);
    p.set("steps_per_contact", steps);
    if (!spins.empty()) p.set("test7_spins", spins);
    p.check_applicability();
    return p;
}

/// Differences of body 1 and body 2 (v_t', R omega') and of e, in units of V.
double worst_difference(const ImpactBenchmarkSetup& s, const ImpactBenchmarkMeasurement& a,
                        const ImpactBenchmarkMeasurement& b) {
    const double V = s.approach_speed;
    return std::max({std::abs(a.restitution - b.restitution),
                     std::abs(*a.tangential_velocity - *b.tangential_velocity) / V,
                     s.first.radius * std::abs(*a.spin - *b.spin) / V,
                     std::abs(*a.second_tangential_velocity - *b.second_tangential_velocity) / V,
                     s.second.radius * std::abs(*a.second_spin - *b.second_spin) / V});
}

double omega_dt(double steps) {
    return std::sqrt(15.0 / 8.0) * 2.943275 / steps;
}

} // namespace

Study impact_benchmark_pairs(const StudyOptions& options) {
    Study s;
    s.title = "Chung & Ooi tests 7-8: impacts of two spheres";
    s.question = "Does the kernel's sphere-sphere contact take both spins into the slip with the "
                 "right signs (test 7: counter-rotating spheres whose contact points move "
                 "together must leave with their spins and no tangential velocity), and do two "
                 "bodies reduce to the one-body problem with m* and kappa* (test 7 with "
                 "same-sense spins, test 8), converging in dt?";
    s.oracle = "Test 7 as transcribed: u0 = 0 exactly, so no tangential force acts (v1_t' = 0, "
               "omega' = omega). Otherwise the oblique contact ODE of the paper's law on the "
               "reduced problem (case card: 1/m* = 1/m1 + 1/m2, 1/(kappa* m*) = 1/(kappa1 m1) + "
               "1/(kappa2 m2), omega_r = (R1 omega1 + R2 omega2)/R1), mapped back by J; the "
               "rigid-body pair map beside it.";
    s.acceptance = "Test 7 (opposite spins): |v_t'| and R |omega' - omega| below 1e-12 of V "
                   "(round-off: the slip is zero in exact arithmetic). Kernel against the "
                   "reduced ODE: order >= 1/2 of the expected 1 on the three finest steps (or "
                   "10 x the ODE's 1e-8), and over the curves at T_c/400 every difference (both "
                   "bodies) within w = omega dt of V.";
    // Test 7 as transcribed: no slip.
    double worst_no_slip = 0;
    const int count = options.quick ? 9 : 17;
    for (int i = 1; i <= count; ++i) {
        const double angle = 90.0 * i / (count + 1);
        const ImpactBenchmarkSetup setup = impact_benchmark_setup(pair_test(7, angle, 200));
        const ImpactBenchmarkMeasurement k = run_impact_benchmark_dem(setup);
        const double V = setup.approach_speed, R = setup.first.radius;
        worst_no_slip = std::max({worst_no_slip, std::abs(*k.tangential_velocity) / V,
                                  R * std::abs(*k.spin - setup.first.spin) / V,
                                  R * std::abs(*k.second_spin - setup.second.spin) / V});
    }
    std::ostringstream d7;
    d7 << "worst " << worst_no_slip << " of V over " << count << " spins";
    s.check("test 7 (opposite spins, contact points moving together): the spheres keep their "
            "spins and gain no tangential velocity",
            worst_no_slip <= 1e-12, d7.str());

    // Convergence against the reduced ODE.
    const std::vector<double> resolutions = options.quick
                                                ? std::vector<double>{50, 100, 200, 400}
                                                : std::vector<double>{50, 100, 200, 400, 800};
    Table t;
    t.name = "impact_benchmark_pairs";
    t.columns = {"series", "T_c/dt", "worst_error [V]", "kernel_wall_s", "oracle_wall_s"};
    struct Point {
        int test;
        double angle;
        std::string spins;
    };
    const Point points[] = {{7, 20, "same"}, {7, 70, "same"}, {8, 30, ""}, {8, 80, ""}};
    std::ostringstream notes;
    for (const Point& c : points) {
        const ImpactBenchmarkSetup base =
            impact_benchmark_setup(pair_test(c.test, c.angle, 200, c.spins));
        const ImpactBenchmarkMeasurement exact = run_impact_benchmark_oracle(base);
        std::ostringstream name;
        name << "test " << c.test << (c.spins.empty() ? "" : " same spins") << " at " << c.angle
             << " deg (" << (*exact.gross_sliding ? "sliding" : "stick-slip") << ")";
        std::vector<double> dt, err;
        for (double steps : resolutions) {
            const ImpactBenchmarkSetup setup =
                impact_benchmark_setup(pair_test(c.test, c.angle, steps, c.spins));
            const ImpactBenchmarkMeasurement k = run_impact_benchmark_dem(setup);
            dt.push_back(1.0 / steps);
            err.push_back(worst_difference(setup, k, exact));
            t.add_row({name.str(), steps, err.back(), k.wall_seconds, exact.wall_seconds});
        }
        // as the wall tests: rtol 1e-11, resolved ~ 1e3 rtol through delta = 0
        s.convergence({name.str(), dt, err, 1.0, 1e-8, std::nullopt});
        notes << name.str() << ": observed order " << observed_order(dt, err) << ", finest "
              << err.back() << ". ";
    }
    s.tables.push_back(t);

    // The curves: test 7 with same-sense spins (omega1' against omega1), test 8 (beta).
    const double curve_steps = 400, band = omega_dt(curve_steps);
    double worst_curve = 0;
    Table c7, c8;
    c7.name = "impact_benchmark_test7";
    c7.columns = {"omega1",      "kernel_omega1", "ode_omega1", "rigid_omega1",
                  "kernel_v1_t", "ode_v1_t",      "rigid_v1_t", "worst_difference [V]"};
    c8.name = "impact_benchmark_test8";
    c8.columns = {"abscissa", "kernel_beta", "ode_beta", "rigid_beta", "worst_difference [V]"};
    for (int i = 1; i <= count; ++i) {
        const double angle = 90.0 * i / (count + 1);
        for (int test : {7, 8}) {
            const ImpactBenchmarkSetup setup = impact_benchmark_setup(
                pair_test(test, angle, curve_steps, test == 7 ? "same" : ""));
            const ImpactBenchmarkMeasurement k = run_impact_benchmark_dem(setup);
            const ImpactBenchmarkMeasurement o = run_impact_benchmark_oracle(setup);
            const ImpactBenchmarkMeasurement r = run_impact_benchmark_rigid(setup);
            const double d = worst_difference(setup, k, o);
            worst_curve = std::max(worst_curve, d / band);
            if (test == 7)
                c7.add_row({setup.first.spin, *k.spin, *o.spin, *r.spin, *k.tangential_velocity,
                            *o.tangential_velocity, *r.tangential_velocity, d});
            else
                c8.add_row({impact_benchmark_abscissa(setup), *k.contact_tangential_restitution,
                            *o.contact_tangential_restitution, *r.contact_tangential_restitution,
                            d});
        }
    }
    s.tables.push_back(c7);
    s.tables.push_back(c8);
    std::ostringstream dc;
    dc << "worst difference / w = " << worst_curve << " (w = " << band << ")";
    s.check("over the curves of tests 7 (same spins) and 8 at T_c/400 both bodies' v_t', "
            "R omega' and e lie within w = omega dt of V of the reduced ODE",
            worst_curve <= 1.0, dc.str());
    Figure f7;
    f7.name = "impact_benchmark_test7_spin";
    f7.title = "Test 7, same-sense spins: rebound spin of sphere 1";
    f7.xlabel = "omega1 [rad/s]";
    f7.ylabel = "omega1' [rad/s]";
    f7.curves = {{c7.name, "omega1", "kernel_omega1", "kernel, T_c/400", "points", "", ""},
                 {c7.name, "omega1", "ode_omega1", "reduced contact ODE", "lines", "", ""},
                 {c7.name, "omega1", "rigid_omega1", "rigid body", "lines", "", ""}};
    s.figures.push_back(f7);
    Figure f8;
    f8.name = "impact_benchmark_test8_beta";
    f8.title = "Test 8: local tangential restitution beta";
    f8.xlabel = "(7/2) mu (1 + e) V / u0";
    f8.ylabel = "beta = -u'/u0";
    f8.log_x = true;
    f8.curves = {{c8.name, "abscissa", "kernel_beta", "kernel, T_c/400", "points", "", ""},
                 {c8.name, "abscissa", "ode_beta", "reduced contact ODE", "lines", "", ""},
                 {c8.name, "abscissa", "rigid_beta", "rigid body", "lines", "", ""}};
    s.figures.push_back(f8);
    s.discussion = notes.str() +
                   "The two-body kernel runs follow the one-body ODE with m* and kappa* "
                   "(kappa* = kappa whenever both bodies have the same kappa, as here): the "
                   "reduction of the case card holds, and the error is first order as on the "
                   "wall.";
    return s;
}

} // namespace demefg::cases
