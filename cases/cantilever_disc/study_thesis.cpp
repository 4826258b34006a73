// Study — the disc on the EFG cantilever (thesis §6.4.1, Fig. 6-8 to 6-11) through the coupled
// method: which disc-mass convention gives the thesis's times, the tip response against the
// tip-mass cantilever (Timoshenko and Euler-Bernoulli), the EFG step's convergence and cost,
// and what the contact-velocity rule, the Newmark parameters and friction change.
#include "cases/cantilever_disc/case.hpp"
#include "cases/cantilever_efg/model.hpp"
#include "cases/framework/study.hpp"

#include "oracles/beam/timoshenko_tip_mass.hpp"

#include "efg/field.hpp"
#include "efg/point_load.hpp"
#include "efg/static_solver.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace demefg::cases {

namespace {

CantileverDiscSetup thesis_setup() {
    return cantilever_disc_setup(cantilever_disc_parameters());
}

std::string text(const std::optional<double>& v) {
    return v ? fmt(*v, "%.4g") : std::string("-");
}

/// The tip deflection of a coupled run averaged over [t0, t1] by the trapezoid rule on its
/// steps (rows n = t / dt_E): second order in dt_E, and it averages the contact's own fast
/// mode (omega_c ~ 1e4 rad/s, whose phase at 0.1 s is not resolved until dt_E ~ 1e-6 s) down
/// by about 1 / (omega_c (t1 - t0)).
double mean_deflection(const CantileverDiscMeasurement& m, double dt, double t0, double t1) {
    const auto w = m.history.column("tip_deflection");
    const long a = std::lround(t0 / dt), b = std::lround(t1 / dt);
    double sum = 0.0, weight = 0.0;
    for (long n = a; n <= b; ++n) {
        const double c = n == a || n == b ? 0.5 : 1.0;
        sum += c * w.at(std::size_t(n - 1));
        weight += c;
    }
    return sum / weight;
}

/// The EFG beam's static tip deflection at (L, 0) under P at the top corner, relative to
/// Timoshenko's P (L^3/(3EI) + L/(kappa G A)) - 1: the discretisation's share of the gap.
double static_error(const CantileverEfgParameters& b) {
    const efg_study::ClampedBeam beam(b);
    Eigen::VectorXd f = beam.model.force;
    const double load = 100.0;
    efg::add_point_load(beam.model.mls, {b.length, 0.5 * b.depth}, {0.0, -load}, f);
    const Eigen::VectorXd u = efg::StaticSolver(beam.model.stiffness).solve(f);
    const double w = -efg::displacement_at(beam.model.mls, u, {b.length, 0.0}).y();
    return w / (load * oracle::timoshenko_static_tip_flexibility(cantilever_disc_section(b))) - 1.0;
}

} // namespace

Study cantilever_disc_thesis(const StudyOptions&) {
    Study s;
    s.title = "A disc on the free end of an EFG cantilever (thesis §6.4.1, Fig. 6-8 to 6-11)";
    s.question =
        "Does the coupled EFG-DE method give the tip response of a cantilever carrying the "
        "released disc, and which disc mass (PFC2D's unit thickness or the beam's 0.025 m) gives "
        "the thesis's times (force = weight at about 0.05 s, peak at about 0.1 s, falling off at "
        "0.1431 s)? What do the EFG step, the contact-velocity rule, the Newmark parameters and "
        "friction change?";
    s.oracle = "The cantilever with the disc as a tip mass under its suddenly applied weight, by "
               "modal superposition: Timoshenko beam (shear deformation, rotary inertia; "
               "oracles/beam/timoshenko_tip_mass) and Euler-Bernoulli "
               "(oracles/beam/cantilever_tip_mass). Contact force m (g - w''(L, t)).";
    s.acceptance =
        "Max tip deflection within the error budget of the Timoshenko oracle: the EFG beam's "
        "own static error on this grid (measured here, point load at the corner) plus the "
        "contact spring's share of the flexibility k_beam / k_n, plus 1 % for what the oracle "
        "leaves out (the load on the top face, not the axis; the disc's rotary inertia); the "
        "time of max deflection within 2 % of the oracle's (the contact spring lengthens the "
        "period by (1/2) k_beam / k_n = 0.5 %, the EFG stiffness error by half the static "
        "error). Coupled energy drift below 1e-3 m g w_max (the stability criterion; the scheme "
        "conserves energy to O(dt^2)). The unit-thickness disc within 10 % of the thesis's "
        "'about 0.05 s' and 'about 0.1 s', the 0.025 m disc not. The EFG step sweep (one DEM "
        "substep each) converges at the second order of the Hughes-Liu scheme with average "
        "acceleration (its tail at least half of it).";
    const CantileverDiscSetup base = thesis_setup();
    const oracle::BeamSection section = cantilever_disc_section(base.beam);
    const double flex = oracle::timoshenko_static_tip_flexibility(section);
    const double contact_share = 1.0 / (base.normal_stiffness * flex);

    // 1. The disc-mass conventions.
    Table conventions;
    conventions.name = "cantilever_disc_conventions";
    conventions.columns = {"disc_thickness_m",
                           "disc_mass_kg",
                           "time_force_equals_weight",
                           "time_of_peak",
                           "time_of_max_deflection",
                           "centroid_past_end_time",
                           "fall_off_time",
                           "separation_time",
                           "timoshenko_time_force_equals_weight",
                           "timoshenko_time_of_max_deflection",
                           "tip_deflection_max",
                           "timoshenko_tip_deflection_max",
                           "wall_s"};
    CantileverDiscMeasurement unit_run;
    CantileverDiscOracle unit_oracle;
    for (double thickness : {1.0, 0.025}) {
        CantileverDiscSetup c = base;
        c.disc_thickness = thickness;
        const CantileverDiscMeasurement m = run_cantilever_disc(c);
        const CantileverDiscOracle o = cantilever_disc_oracle(c);
        conventions.add_row(
            {thickness, c.disc_mass(), text(m.time_force_equals_weight), m.time_of_peak,
             m.time_of_max_deflection, text(m.centroid_past_end_time), text(m.fall_off_time),
             text(m.separation_time), o.time_force_equals_weight, o.time_of_max_deflection,
             m.tip_deflection_max, o.tip_deflection_max, m.wall_seconds});
        const bool near = m.time_force_equals_weight &&
                          std::abs(*m.time_force_equals_weight / 0.05 - 1.0) <= 0.1 &&
                          std::abs(m.time_of_max_deflection / 0.1 - 1.0) <= 0.1;
        std::ostringstream d;
        d << "force = weight at " << text(m.time_force_equals_weight) << " s, max deflection at "
          << fmt(m.time_of_max_deflection, "%.4g") << " s";
        if (thickness == 1.0) {
            unit_run = m;
            unit_oracle = o;
            s.check("the unit-thickness disc (PFC2D) gives the thesis's times within 10 %", near,
                    d.str());
        } else {
            s.check("the disc of the beam's thickness does not", !near, d.str());
        }
    }
    s.tables.push_back(conventions);

    // 2. The thesis run against the oracles.
    const double e_static = static_error(base.beam);
    const CantileverDiscOracle eb = cantilever_disc_oracle(base, 12, BeamTheory::euler_bernoulli);
    {
        const double ratio = unit_run.tip_deflection_max / unit_oracle.tip_deflection_max - 1.0;
        const double budget = std::abs(e_static) + contact_share + 0.01;
        std::ostringstream d;
        d << "coupled / Timoshenko - 1 = " << fmt(ratio) << "; budget " << fmt(budget)
          << " (EFG static " << fmt(e_static) << ", contact " << fmt(contact_share)
          << "); Euler-Bernoulli / Timoshenko - 1 = "
          << fmt(eb.tip_deflection_max / unit_oracle.tip_deflection_max - 1.0);
        s.check("max tip deflection within the budget of the Timoshenko tip-mass oracle",
                std::abs(ratio) <= budget, d.str());
        const double time_ratio =
            unit_run.time_of_max_deflection / unit_oracle.time_of_max_deflection - 1.0;
        std::ostringstream t;
        t << "coupled " << fmt(unit_run.time_of_max_deflection, "%.4g") << " s, Timoshenko "
          << fmt(unit_oracle.time_of_max_deflection, "%.4g") << " s, Euler-Bernoulli "
          << fmt(eb.time_of_max_deflection, "%.4g") << " s";
        s.check("time of max deflection within 2 % of the Timoshenko oracle's",
                std::abs(time_ratio) <= 0.02, t.str());
        std::ostringstream e;
        e << fmt(unit_run.energy_drift) << " of m g w_max; interface energy error "
          << fmt(unit_run.interface_energy_error) << " J";
        s.check("coupled energy drift below 1e-3 m g w_max (average acceleration, frictionless)",
                std::abs(unit_run.energy_drift) < 1e-3, e.str());
    }
    Table history;
    history.name = "cantilever_disc_response";
    history.columns = {"time",
                       "tip_deflection",
                       "end_deflection",
                       "disc_drop",
                       "contact_force",
                       "timoshenko_tip_deflection",
                       "timoshenko_force",
                       "euler_bernoulli_tip_deflection"};
    {
        const auto& h = unit_run.history;
        const auto t = h.column("time"), tip = h.column("tip_deflection"),
                   end = h.column("end_deflection"), drop = h.column("disc_drop"),
                   force = h.column("contact_force");
        const auto ow = unit_oracle.history.column("tip_deflection"),
                   of = unit_oracle.history.column("contact_force"),
                   ew = eb.history.column("tip_deflection");
        for (std::size_t n = 0; n < t.size(); n += 5)
            history.add_row({t[n], tip[n], end[n], drop[n], force[n], ow[n], of[n], ew[n]});
    }
    s.tables.push_back(history);
    s.tables.push_back(unit_run.stress);
    s.tables.push_back(unit_run.deflection_line);

    // 3. Variants: contact velocity, Newmark parameters, friction.
    Table variants;
    variants.name = "cantilever_disc_variants";
    variants.columns = {"contact_velocity",
                        "newmark",
                        "friction",
                        "tip_deflection_max",
                        "time_of_max_deflection",
                        "peak_contact_force",
                        "energy_drift",
                        "interface_energy_error_J",
                        "algorithmic_loss_J",
                        "wall_s"};
    for (const char* rule : {"consistent", "thesis_linear", "polyline"})
        for (bool thesis_newmark : {false, true})
            for (double friction : {0.0, 0.5}) {
                CantileverDiscSetup c = base;
                c.contact_velocity = rule;
                c.friction = friction;
                if (thesis_newmark) {
                    c.newmark_gamma = 1.5;
                    c.newmark_beta = 0.8;
                }
                const CantileverDiscMeasurement m = run_cantilever_disc(c);
                variants.add_row(
                    {std::string(rule), std::string(thesis_newmark ? "1.5 / 0.8" : "1/2 / 1/4"),
                     friction, m.tip_deflection_max, m.time_of_max_deflection, m.peak_contact_force,
                     m.energy_drift, m.interface_energy_error, m.algorithmic_loss, m.wall_seconds});
                if (!thesis_newmark) {
                    std::ostringstream d;
                    d << fmt(m.energy_drift) << " of m g w_max";
                    s.check(std::string(rule) + ", friction " + fmt(friction) +
                                ": energy drift below 1e-3 m g w_max",
                            std::abs(m.energy_drift) < 1e-3, d.str());
                }
            }
    // A start 2 cm inside the end: the disc on the top segment's interior (a disc-segment
    // contact, where the rules' load points differ), not on the corner.
    for (const char* rule : {"consistent", "thesis_linear", "polyline"}) {
        CantileverDiscSetup c = base;
        c.contact_velocity = rule;
        c.start_inset = 0.02;
        const CantileverDiscMeasurement m = run_cantilever_disc(c);
        variants.add_row({std::string(rule) + ", start 0.02 m inside", std::string("1/2 / 1/4"),
                          0.0, m.tip_deflection_max, m.time_of_max_deflection, m.peak_contact_force,
                          m.energy_drift, m.interface_energy_error, m.algorithmic_loss,
                          m.wall_seconds});
        std::ostringstream d;
        d << fmt(m.energy_drift) << " of m g w_max";
        s.check(std::string(rule) +
                    ", the disc started on the top segment 0.02 m inside the end: energy drift "
                    "below 1e-3 m g w_max",
                std::abs(m.energy_drift) < 1e-3, d.str());
    }
    s.tables.push_back(variants);

    // 4. The EFG step: convergence of the tip deflection's mean over [0.098, 0.1] s and cost
    // (one DEM substep per EFG step).
    Table sweep;
    sweep.name = "cantilever_disc_time_step";
    sweep.columns = {"efg_time_step", "mean_tip_deflection_0.098_0.1s", "difference_to_finest",
                     "energy_drift", "wall_s"};
    const std::vector<double> steps = {2e-4, 1e-4, 5e-5, 2.5e-5, 1.25e-5, 3.125e-6};
    std::vector<double> w, wall, drift;
    for (double dt : steps) {
        CantileverDiscSetup c = base;
        c.efg_time_step = dt;
        c.substeps = 1;
        c.end_time = 0.1;
        const CantileverDiscMeasurement m = run_cantilever_disc(c);
        w.push_back(mean_deflection(m, dt, 0.098, 0.1));
        drift.push_back(m.energy_drift);
        wall.push_back(m.wall_seconds);
    }
    ConvergenceSeries series;
    series.label = "mean w(L) over [0.098, 0.1] s against the EFG step (difference to dt_E = "
                   "3.125e-6 s)";
    series.expected_order = 2.0;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const double difference = std::abs(w[k] - w.back());
        sweep.add_row({steps[k], w[k], difference, drift[k], wall[k]});
        if (k + 1 < steps.size()) {
            series.refinement.push_back(steps[k]);
            series.error.push_back(difference);
        }
    }
    s.convergence(series);
    s.tables.push_back(sweep);

    // 4b. Substeps at the EFG step 1e-4 s: the DEM's step shrinks, the body's does not. The
    // difference to the finest EFG step's mean deflection against the cost (work-precision).
    Table substeps;
    substeps.name = "cantilever_disc_substeps";
    substeps.columns = {"substeps", "mean_tip_deflection_0.098_0.1s", "difference_to_finest",
                        "energy_drift", "wall_s"};
    double spread = 0.0, one = 0.0;
    for (int m : {1, 2, 5, 10, 20, 50}) {
        CantileverDiscSetup c = base;
        c.efg_time_step = 1e-4;
        c.substeps = m;
        c.end_time = 0.1;
        const CantileverDiscMeasurement r = run_cantilever_disc(c);
        const double mean = mean_deflection(r, c.efg_time_step, 0.098, 0.1);
        const double difference = std::abs(mean - w.back());
        if (m == 1) one = difference;
        spread = std::max(spread, std::abs(difference - one));
        substeps.add_row({(long long)m, mean, difference, r.energy_drift, r.wall_seconds});
    }
    s.tables.push_back(substeps);
    Figure work;
    work.name = "cantilever_disc_work_precision";
    work.title = "cantilever-disc: error of the mean tip deflection against wall time";
    work.xlabel = "wall time [s]";
    work.ylabel = "|mean w(L) - finest| [m]";
    work.log_x = work.log_y = true;
    work.curves.push_back({sweep.name, "wall_s", "difference_to_finest",
                           "EFG step 2e-4 ... 1.25e-5 s, 1 substep", "linespoints", "", ""});
    work.curves.push_back({substeps.name, "wall_s", "difference_to_finest",
                           "substeps 1 ... 50 at 1e-4 s", "linespoints", "", ""});
    s.figures.push_back(work);

    // 5. Node grids: the EFG beam's share of the gap to Timoshenko, and the cost.
    Table grids;
    grids.name = "cantilever_disc_grids";
    grids.columns = {"nodes_x",
                     "nodes_y",
                     "efg_time_step",
                     "static_error_vs_timoshenko",
                     "tip_deflection_max",
                     "vs_timoshenko",
                     "wall_s"};
    for (auto [nx, ny] : {std::pair{20, 4}, std::pair{40, 8}, std::pair{80, 16}}) {
        CantileverDiscSetup c = base;
        c.beam.nodes_x = nx;
        c.beam.nodes_y = ny;
        // The corner's inverse mass grows with the grid: the EFG step follows the stable step
        // (halved per refinement, with one DEM substep per EFG step).
        c.efg_time_step = 1e-4 * 20.0 / nx;
        c.substeps = 1;
        const CantileverDiscMeasurement m = run_cantilever_disc(c);
        grids.add_row({(long long)nx, (long long)ny, c.efg_time_step, static_error(c.beam),
                       m.tip_deflection_max,
                       m.tip_deflection_max / unit_oracle.tip_deflection_max - 1.0,
                       m.wall_seconds});
    }
    s.tables.push_back(grids);

    Figure f8;
    f8.name = "cantilever_disc_fig_6_8";
    f8.title = "Beam end and disc centroid displacement (thesis Fig. 6-8)";
    f8.xlabel = "time [s]";
    f8.ylabel = "downward displacement [m]";
    for (auto [y, title] :
         {std::pair{"tip_deflection", "beam end (L, 0), coupled"},
          std::pair{"end_deflection", "beam corner (L, D/2), coupled"},
          std::pair{"disc_drop", "disc centroid, coupled"},
          std::pair{"timoshenko_tip_deflection", "Timoshenko tip mass"},
          std::pair{"euler_bernoulli_tip_deflection", "Euler-Bernoulli tip mass"}})
        f8.curves.push_back({"cantilever_disc_response", "time", y, title, "lines", "", ""});
    s.figures.push_back(f8);
    Figure f11;
    f11.name = "cantilever_disc_fig_6_11";
    f11.title = "Disc-beam contact force (thesis Fig. 6-11)";
    f11.xlabel = "time [s]";
    f11.ylabel = "contact force [N]";
    f11.curves.push_back(
        {"cantilever_disc_response", "time", "contact_force", "coupled", "lines", "", ""});
    f11.curves.push_back({"cantilever_disc_response", "time", "timoshenko_force",
                          "Timoshenko tip mass", "lines", "", ""});
    s.figures.push_back(f11);
    Figure f9;
    f9.name = "cantilever_disc_fig_6_9";
    f9.title = "sigma_xx through the depth when the force reaches the weight (thesis Fig. 6-9)";
    f9.xlabel = "sigma_xx [Pa]";
    f9.ylabel = "y [m]";
    for (const char* x : {"0.3", "0.5"}) {
        f9.curves.push_back({"cantilever_disc_stress", "sigma_xx", "y",
                             std::string("EFG, x = ") + x, "linespoints", "x", x});
        f9.curves.push_back({"cantilever_disc_stress", "euler_bernoulli_sigma_xx", "y",
                             std::string("eq. 6.63, x = ") + x, "lines", "x", x});
    }
    s.figures.push_back(f9);
    Figure f10;
    f10.name = "cantilever_disc_fig_6_10";
    f10.title = "Deflection line when the force reaches the weight (thesis Fig. 6-10)";
    f10.xlabel = "x [m]";
    f10.ylabel = "downward deflection [m]";
    f10.curves.push_back({"cantilever_disc_deflection_line", "x", "deflection", "EFG, coupled",
                          "linespoints", "", ""});
    f10.curves.push_back({"cantilever_disc_deflection_line", "x", "euler_bernoulli_deflection",
                          "eq. 6.64 under the contact force", "lines", "", ""});
    s.figures.push_back(f10);

    std::ostringstream d;
    d << "The unit-thickness disc (7.85 kg, PFC2D's convention) reaches its weight at "
      << text(unit_run.time_force_equals_weight) << " s and the beam its largest deflection at "
      << fmt(unit_run.time_of_max_deflection, "%.4g")
      << " s, the thesis's 'about 0.05' and 'about 0.1 s'; the 0.025 m disc (0.196 kg) does "
         "both about four times sooner. The thesis's fall-off at 0.1431 s: the centroid passes "
         "the beam's (deformed) end at "
      << text(unit_run.centroid_past_end_time)
      << " s here, frictionless; the disc stays on the corner to 0.15 s. Against the tip-mass "
         "oracles the max tip deflection is "
      << fmt(unit_run.tip_deflection_max / unit_oracle.tip_deflection_max - 1.0)
      << " off Timoshenko's and " << fmt(unit_run.tip_deflection_max / eb.tip_deflection_max - 1.0)
      << " off Euler-Bernoulli's; Euler-Bernoulli reaches the weight "
      << fmt(1.0 - eb.time_force_equals_weight / unit_oracle.time_force_equals_weight)
      << " earlier than Timoshenko: the beam's shear flexibility (L/D = 5) is the gap, and "
         "the EFG beam's own static error on the 20 x 4 grid is "
      << fmt(e_static)
      << ". The contact force carries the higher modes' ripple in both the "
         "coupled run and the oracle (a rigid contact on an undamped beam): "
         "the peak force and its time are ripple, the deflection is not. "
         "The thesis's Newmark (1.5 / 0.8) damps the ripple (algorithmic loss in the variants "
         "table). Substeps at Dt_E = 1e-4 s move the mean deflection's error by at most "
      << fmt(spread) << " m from the single substep's " << fmt(one)
      << " m while the cost grows with them: the body's step, not the disc's, sets the error "
         "(the work-precision figure), so one substep is the efficient choice here.";
    s.discussion = d.str();
    return s;
}

} // namespace demefg::cases
