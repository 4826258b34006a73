// Study — Chung & Ooi tests 1-3, the normal impacts: two identical spheres head on (test 1) and
// a sphere on a rigid plane (test 2), elastic; and the restitution sweep (test 3). The kernel
// against the contact ODE of the paper's Hertz law (m*, k_H = (4/3) E* sqrt(R*)) over dt =
// T_c/50 ... T_c/800, and the ODE against Hertz's impact theory: this tests the material
// mapping of the case card (the kernel's PFC-form constants G_k, nu_k give the paper's contact
// on a plane, where PFC's k_H is 1/sqrt(8) of Hertz's, and between two spheres).
#include "cases/framework/study.hpp"
#include "cases/impact_benchmark/case.hpp"

#include "oracles/contact/restitution_closed_form.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demefg::cases {

namespace {

Parameters benchmark(const std::string& test, double steps, std::optional<double> e = {}) {
    Parameters p = impact_benchmark_parameters();
    p.set("test", test);
    p.set("steps_per_contact", steps);
    if (e) p.set("restitution", *e);
    p.check_applicability();
    return p;
}

/// w = omega_peak dt for dt = T_c/steps: the Hertz tangent frequency at the peak,
/// sqrt(1.5 k_H delta_max^{1/2}/m*) = sqrt(15/8) V/delta_max, times T_c = 2.943 delta_max/V.
double omega_dt(double steps) {
    return std::sqrt(15.0 / 8.0) * 2.943275 / steps;
}

} // namespace

Study impact_benchmark_normal(const StudyOptions& options) {
    Study s;
    s.title = "Chung & Ooi tests 1-3: normal impacts";
    s.question = "Do the kernel's Hertz contacts, with the material mapped from the paper's E "
                 "and nu, give the paper's elastic impacts of two spheres (test 1) and of a "
                 "sphere on a rigid plane (test 2) -- contact duration, peak overlap and force "
                 "as Hertz's impact theory -- and the input restitution (test 3), converging "
                 "in dt?";
    s.oracle = "The one-contact ODE (oracles/contact/contact_ode.hpp, CVODE rtol 1e-11) of the "
               "paper's law F = (4/3) E* sqrt(R*) delta^{3/2} (+ the viscous dashpot of zeta = "
               "sqrt(5/6)(-ln e)/sqrt(pi^2 + ln^2 e)) on m*; Hertz's impact theory (DESIGN §9, "
               "oracles/contact/restitution_closed_form.hpp hertz_impact): delta_max = (15 m* V^2 "
               "/(16 E* sqrt(R*)))^{2/5}, F_max = (4/3) E* sqrt(R*) delta_max^{3/2}, t_c = 2.943 "
               "delta_max / V; Antypov & Elliott (2011) for e.";
    s.acceptance = "The ODE equals Hertz theory to 1e-8 relative and reproduces the target e to "
                   "1e-8 (its tolerance). Kernel against the ODE: e and the duration converge at "
                   "order >= 1/2 of the expected 1 on the three finest steps (or reach 10 x the "
                   "oracle's 1e-9); at T_c/800 the duration within dt/4 (the ends interpolated "
                   "linearly inside a step) + zeta w T_c (the lagged dashpot), the peaks within "
                   "w^2/8 + zeta w relative (a peak sampled at the step levels, w = omega dt), e "
                   "within 2 zeta w + 1e-6.";
    Table t;
    t.name = "impact_benchmark_normal";
    t.columns = {"series",        "T_c/dt",      "e_error",       "duration_error [T_c]",
                 "overlap_error", "force_error", "kernel_wall_s", "oracle_wall_s"};
    const std::vector<double> resolutions = options.quick
                                                ? std::vector<double>{50, 100, 200, 400}
                                                : std::vector<double>{50, 100, 200, 400, 800};
    struct Series {
        std::string name, test;
        std::optional<double> e;
    };
    const std::vector<Series> series = {{"test 1: two spheres, e = 1", "1", std::nullopt},
                                        {"test 2: sphere on a plane, e = 1", "2", std::nullopt},
                                        {"test 3: sphere on a plane, e = 0.5", "3", 0.5}};
    std::ostringstream notes, theory_detail, band_detail;
    bool theory_ok = true, bands_ok = true;
    for (const Series& c : series) {
        const ImpactBenchmarkSetup base = impact_benchmark_setup(benchmark(c.test, 200, c.e));
        const ImpactBenchmarkMeasurement exact = run_impact_benchmark_oracle(base);
        if (!c.e) {
            const auto h = oracle::hertz_impact(base.effective_modulus, base.effective_radius,
                                                base.effective_mass, base.approach_speed);
            const double worst =
                std::max({std::abs(exact.contact_duration / h.contact_duration - 1.0),
                          std::abs(*exact.max_overlap / h.max_overlap - 1.0),
                          std::abs(*exact.max_normal_force / h.max_force - 1.0)});
            theory_ok = theory_ok && worst <= 1e-8;
            theory_detail << c.name << ": t_c = " << h.contact_duration
                          << " s, delta_max = " << h.max_overlap << " m, F_max = " << h.max_force
                          << " N; ODE worst relative difference " << worst << ". ";
        }
        std::vector<double> dt, e_err, d_err;
        for (double steps : resolutions) {
            const ImpactBenchmarkSetup setup =
                impact_benchmark_setup(benchmark(c.test, steps, c.e));
            const ImpactBenchmarkMeasurement k = run_impact_benchmark_dem(setup);
            const double T = exact.contact_duration;
            dt.push_back(1.0 / steps);
            e_err.push_back(std::abs(k.restitution - exact.restitution));
            d_err.push_back(std::abs(k.contact_duration - T) / T);
            const double o_err = std::abs(*k.max_overlap / *exact.max_overlap - 1.0);
            const double f_err = std::abs(*k.max_normal_force / *exact.max_normal_force - 1.0);
            t.add_row({c.name, steps, e_err.back(), d_err.back(), o_err, f_err, k.wall_seconds,
                       exact.wall_seconds});
            if (steps == resolutions.back()) {
                const double w = omega_dt(steps), z = setup.damping_ratio;
                const double d_bound = 0.25 / steps + z * w;
                const double p_bound = w * w / 8.0 + z * w;
                const double e_bound = 2.0 * z * w + 1e-6;
                const bool ok = d_err.back() <= d_bound && o_err <= p_bound && f_err <= p_bound &&
                                e_err.back() <= e_bound;
                bands_ok = bands_ok && ok;
                band_detail << c.name << " at T_c/" << steps << ": duration " << d_err.back()
                            << " (bound " << d_bound << "), overlap " << o_err << ", force "
                            << f_err << " (bound " << p_bound << "), e " << e_err.back()
                            << " (bound " << e_bound << "). ";
            }
        }
        // rtol 1e-11 on quantities of order 1; the Hertz law integrated to delta = 0 resolves
        // ~ 1e2 rtol (the ODE's self-tests)
        const double oracle_tolerance = 1e-9;
        s.convergence({c.name + ": e", dt, e_err, 1.0, oracle_tolerance, std::nullopt});
        s.convergence({c.name + ": duration", dt, d_err, 1.0, oracle_tolerance, std::nullopt});
        notes << c.name << ": observed orders e " << observed_order(dt, e_err) << ", duration "
              << observed_order(dt, d_err) << "; finest errors " << e_err.back() << ", "
              << d_err.back() << ". ";
    }
    s.tables.push_back(t);
    s.check("the ODE of the paper's law equals Hertz's impact theory (t_c, delta_max, F_max) "
            "to 1e-8 relative for tests 1 and 2",
            theory_ok, theory_detail.str());
    s.check("at T_c/800 the kernel's duration, peaks and e lie within their bands of the ODE",
            bands_ok, band_detail.str());

    // Test 3: the restitution sweep (Kratos's 0, 0.2, ..., 1 without 0).
    Table sweep;
    sweep.name = "impact_benchmark_test3";
    sweep.columns = {"e_target",     "e_kernel",    "e_ode",        "e_closed_form",
                     "kernel_error", "error_bound", "kernel_wall_s"};
    const double steps = 400;
    bool ode_ok = true, kernel_ok = true;
    double worst_ode = 0, worst_kernel = 0;
    for (double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
        const ImpactBenchmarkSetup setup = impact_benchmark_setup(benchmark("3", steps, e));
        const ImpactBenchmarkMeasurement k = run_impact_benchmark_dem(setup);
        const ImpactBenchmarkMeasurement o = run_impact_benchmark_oracle(setup);
        const double closed =
            oracle::antypov_elliott_restitution(std::sqrt(6.0) * setup.damping_ratio);
        const double bound = 2.0 * setup.damping_ratio * omega_dt(steps) + 1e-6;
        worst_ode = std::max({worst_ode, std::abs(o.restitution - e), std::abs(closed - e)});
        worst_kernel = std::max(worst_kernel, std::abs(k.restitution - e) / bound);
        ode_ok = ode_ok && std::abs(o.restitution - e) <= 1e-8 && std::abs(closed - e) <= 1e-12;
        kernel_ok = kernel_ok && std::abs(k.restitution - e) <= bound;
        sweep.add_row({e, k.restitution, o.restitution, closed, std::abs(k.restitution - e), bound,
                       k.wall_seconds});
    }
    s.tables.push_back(sweep);
    std::ostringstream d3, k3;
    d3 << "worst |e - target| of the ODE and the closed form " << worst_ode;
    k3 << "worst kernel error / bound " << worst_kernel << " at T_c/" << steps;
    s.check("test 3: the ODE and Antypov & Elliott's closed form return the target e (1e-8, "
            "1e-12) through the dashpot mapping zeta(e)",
            ode_ok, d3.str());
    s.check("test 3: the kernel's e lies within 2 zeta w + 1e-6 of the target (the lagged "
            "dashpot's first-order error)",
            kernel_ok, k3.str());

    Figure f;
    f.name = "impact_benchmark_normal";
    f.title = "Tests 1-3: kernel error against the contact ODE";
    f.xlabel = "T_c / dt";
    f.ylabel = "relative error of the contact duration";
    f.log_x = f.log_y = true;
    for (const Series& c : series)
        f.curves.push_back(
            {t.name, "T_c/dt", "duration_error [T_c]", c.name, "linespoints", "series", c.name});
    s.figures.push_back(f);
    Figure g;
    g.name = "impact_benchmark_test3";
    g.title = "Test 3: rebound restitution against the input";
    g.xlabel = "input e";
    g.ylabel = "rebound e";
    g.curves.push_back({sweep.name, "e_target", "e_kernel", "kernel, T_c/400", "points", "", ""});
    g.curves.push_back({sweep.name, "e_target", "e_ode", "contact ODE", "lines", "", ""});
    s.figures.push_back(g);
    s.discussion =
        notes.str() +
        "The durations and peaks of tests 1 and 2 are those of Hertz's theory with the paper's "
        "E*, R* and m*: the mapped kernel constants (G_k = G for two identical spheres, sqrt(8) G "
        "on the rigid plane) give the paper's contact. Without damping e converges faster than "
        "first order; with the dashpot of test 3 its error is the lagged dashpot's, first "
        "order.";
    return s;
}

} // namespace demefg::cases
