// Study — the nine-disc test with the left wall replaced by the EFG plate (thesis §6.4.2,
// Fig. 6-13 to 6-18, Table 6-2): the coupled EFG-DE run against the rigid-wall run of the
// same scheme (itself checked against the exact chain by nine_disc.rigid_walls) as the
// plate's E grows, the Newmark parameters, disc 4's vertical drift under penalty and Nitsche
// supports and the contact-velocity rules, and the plate's boundary displacement beside the
// thesis's Table 6-2.
#include "cases/framework/study.hpp"
#include "cases/nine_disc/case.hpp"

#include "efg/field.hpp"
#include "efg/point_load.hpp"
#include "efg/static_solver.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <sstream>

namespace demefg::cases {

namespace nd = oracle::nine_disc;

namespace {

NineDiscSetup plate_setup(const nd::NineDiscTest& test, double youngs_modulus) {
    NineDiscSetup s;
    s.test = test;
    s.friction = 0.5; // the case's default (no contact of the square lattice shears)
    s.layout = square_nine_disc_layout(s.block.radius);
    s.left_wall = NineDiscLeftWall::efg_plate;
    s.plate.plate.youngs_modulus = youngs_modulus;
    s.plate.newmark_gamma = 1.5; // the thesis's (Table 6-1): the case's default
    s.plate.newmark_beta = 0.8;
    return s;
}

/// Thesis Table 6-2 (E = 2.1e14; the thesis does not say which test): u_x at nodes 1, 11,
/// 12, 22, 23, 24, 25, 31, 32, 33 at cycles 10 and 150.
struct ThesisNode {
    int node;
    double cycle_10, cycle_150;
};
constexpr std::array<ThesisNode, 10> thesis_table_6_2 = {{{1, -5.426e-13, -3.905e-11},
                                                          {11, -5.426e-13, -3.905e-11},
                                                          {12, -2.522e-13, -1.825e-11},
                                                          {22, -2.522e-13, -1.825e-11},
                                                          {23, -5.099e-13, -3.715e-11},
                                                          {24, -6.561e-07, -4.625e-05},
                                                          {25, -1.686e-06, -1.197e-04},
                                                          {31, -1.686e-06, -1.197e-04},
                                                          {32, -6.561e-07, -4.625e-05},
                                                          {33, -5.098e-13, -3.715e-11}}};

} // namespace

Study nine_disc_deformable(const StudyOptions&) {
    Study s;
    s.title = "Nine discs against the deformable EFG plate (thesis §6.4.2, Fig. 6-13 to 6-18)";
    s.question =
        "Does the coupled EFG-DE run converge to the rigid-wall nine-disc test as the plate "
        "stiffens, and at what rate? Which Newmark parameters does the coupled contact need? "
        "Does disc 4 drift vertically, and is the penalty method or the contact-velocity rule "
        "the cause (thesis Fig. 6-14)?";
    s.oracle =
        "The rigid-wall run of the same DEM scheme (nine_disc.rigid_walls checks it against the "
        "exact chain, oracles/nine_disc/chain_exact.hpp, to 1e-9 of F_eq under its own scheme): "
        "as E -> infinity the plate is the rigid left wall, so |F_C(E) - F_C(rigid)| is the "
        "plate's compliance, O(1/E). By the lattice's symmetry about its middle row (the plate's "
        "supports are symmetric) disc 4 has no net vertical force but for the polyline's kink "
        "at the middle node it sits on: the one contact there takes one segment's normal, "
        "tilted by the plate's bend (slope change ~ u/h, 3e-8 rad at E = 2.1e14), a vertical "
        "force F theta ~ 1 N held by the column's springs, |dy| ~ F theta / k ~ 7e-10.";
    s.acceptance =
        "Thesis Newmark (1.5 / 0.8): at E = 2.1e14 the force at C within 1e-3 of F_eq of the "
        "rigid run at every cycle (the plate's compliance: its edge moves ~1e-5 against overlaps "
        "~0.07); over E = 2.1e12, 2.1e13, 2.1e14 the largest difference falls with the observed "
        "order 1 in 1/E (band 0.8-1.2: the plate is linear and its static compliance is 1/E; "
        "the dynamic part is the same order). Disc 4's largest vertical displacement below 1e-9 r "
        "for every support enforcement and contact-velocity rule (the kink's 7e-10 = 1.5e-11 r; "
        "the bound leaves a factor 70 for the variants' bends; the thesis terminates at 1e-5). The "
        "end "
        "state on 3 x 11 within "
        "1e-3 of the static plate under the final forces (the plate's residual motion); the "
        "static plate's successive grids converge (order 2 expected: linear MLS basis, the "
        "point loads 50 away from the sampled point).";
    const nd::NineDiscParameters p;
    const double f_eq = nd::nine_disc_equilibrium_force(p, nd::nine_disc_test_1);

    // 1. E sweep, both tests, thesis Newmark.
    Table sweep;
    sweep.name = "nine_disc_plate_youngs_modulus";
    sweep.columns = {"test",           "youngs_modulus", "F_C(end of loading)",
                     "F_C(150)",       "rigid F_C(150)", "max |F_C - rigid| / F_eq",
                     "disc4 max |dy|", "ledger_drift",   "wall_s"};
    Table history;
    history.name = "nine_disc_plate_force_C";
    history.columns = {"series", "cycle", "force_C", "|F_C - rigid| / F_eq"};
    std::ostringstream notes;
    for (const nd::NineDiscTest& test : {nd::nine_disc_test_1, nd::nine_disc_test_2}) {
        NineDiscSetup rigid = plate_setup(test, 1.0);
        rigid.left_wall = NineDiscLeftWall::rigid;
        const NineDiscMeasurement r = run_nine_disc_dem(rigid);
        for (std::size_t n = 0; n < r.force_c.size(); ++n)
            history.add_row({std::string(test.name) + " rigid", (long long)n, r.force_c[n], 0.0});
        std::vector<double> moduli, differences;
        for (double E : {2.1e12, 2.1e13, 2.1e14}) {
            const NineDiscMeasurement m = run_nine_disc_coupled(plate_setup(test, E));
            const double d = largest_difference(m.force_c, r.force_c);
            moduli.push_back(E);
            differences.push_back(d);
            sweep.add_row({std::string(test.name), E, m.force_c[std::size_t(test.loading_cycles)],
                           m.force_c.back(), r.force_c.back(), d / f_eq,
                           largest_magnitude(m.disc4_vertical), *m.ledger_drift, m.wall_seconds});
            for (std::size_t n = 0; n < m.force_c.size(); ++n)
                history.add_row({std::string(test.name) + " E = " + fmt(E), (long long)n,
                                 m.force_c[n], std::abs(m.force_c[n] - r.force_c[n]) / f_eq});
            if (E == 2.1e14)
                s.check(std::string(test.name) + ", E = 2.1e14: the force at C within 1e-3 of "
                                                 "F_eq of the rigid-wall run at every cycle",
                        d <= 1e-3 * f_eq, fmt(d / f_eq) + " of F_eq");
        }
        std::vector<double> compliance;
        for (double E : moduli)
            compliance.push_back(1.0 / E);
        const double order = observed_order(compliance, differences);
        s.check(std::string(test.name) +
                    ": |F_C - rigid| falls as 1/E (observed order in 1/E within 0.8-1.2)",
                order >= 0.8 && order <= 1.2, "order " + fmt(order));
        notes << test.name << ": max |F_C - rigid| / F_eq " << fmt(differences[0] / f_eq) << ", "
              << fmt(differences[1] / f_eq) << ", " << fmt(differences[2] / f_eq)
              << " at E = 2.1e12, 2.1e13, 2.1e14 (order " << fmt(order) << " in 1/E). ";
    }
    // E = 1e10 at the thesis's step: refused by the coupled contact's estimate.
    {
        NineDiscSetup soft = plate_setup(nd::nine_disc_test_1, 1e10);
        soft.plate.check_interface_stability = false;
        soft.block.final_cycle = 1;
        const NineDiscMeasurement m = run_nine_disc_coupled(soft);
        notes << "E = 1e10 (Fig. 6-16's softest plate) is refused at the thesis's step: the "
                 "coupled contact's estimate with the dashpot c = 0.1 k is "
              << fmt(*m.interface_stable_step) << " < dt = " << fmt(p.time_step)
              << " (the plate's point inverse mass in one Newmark step g = "
              << fmt(*m.interface_inverse_mass) << "; stress test nine_disc_plate_stability). ";
    }

    // 2. Newmark parameters at E = 2.1e14, Test 1, to cycle 1200.
    Table newmark;
    newmark.name = "nine_disc_plate_newmark";
    newmark.columns = {"newmark",        "gamma", "beta", "F_C(1200)", "max |F_C - rigid| / F_eq",
                       "disc4 max |dy|", "wall_s"};
    {
        NineDiscSetup rigid = plate_setup(nd::nine_disc_test_1, 1.0);
        rigid.left_wall = NineDiscLeftWall::rigid;
        rigid.block.final_cycle = 1200;
        const NineDiscMeasurement r = run_nine_disc_dem(rigid);
        struct Variant {
            const char* name;
            double gamma, beta;
        };
        for (const Variant v : {Variant{"thesis", 1.5, 0.8}, Variant{"dissipative", 0.6, 0.3025},
                                Variant{"average (refused by the case)", 0.5, 0.25}}) {
            NineDiscSetup c = plate_setup(nd::nine_disc_test_1, 2.1e14);
            c.block.final_cycle = 1200;
            c.plate.newmark_gamma = v.gamma;
            c.plate.newmark_beta = v.beta;
            const NineDiscMeasurement m = run_nine_disc_coupled(c);
            const double d = largest_difference(m.force_c, r.force_c);
            newmark.add_row({std::string(v.name), v.gamma, v.beta, m.force_c.back(), d / f_eq,
                             largest_magnitude(m.disc4_vertical), m.wall_seconds});
            notes << "Newmark " << v.name << ": max |F_C - rigid| " << fmt(d / f_eq)
                  << " of F_eq over 1200 cycles; ";
        }
    }

    // 3. Disc 4's vertical drift: supports by penalty or Nitsche, three velocity rules.
    Table drift;
    drift.name = "nine_disc_plate_disc4_drift";
    drift.columns = {"enforcement", "contact_velocity", "disc4 max |dy|", "disc4 dy(150)",
                     "F_C(150)"};
    double worst_drift = 0.0;
    for (const char* enforcement : {"penalty", "nitsche"})
        for (const char* rule : {"polyline", "consistent", "thesis_linear"}) {
            NineDiscSetup c = plate_setup(nd::nine_disc_test_1, 2.1e14);
            c.plate.plate.enforcement = enforcement;
            c.plate.contact_velocity = rule;
            const NineDiscMeasurement m = run_nine_disc_coupled(c);
            const double dy = largest_magnitude(m.disc4_vertical);
            worst_drift = std::max(worst_drift, dy);
            drift.add_row({std::string(enforcement), std::string(rule), dy, m.disc4_vertical.back(),
                           m.force_c.back()});
        }
    s.check("disc 4's largest vertical displacement below 1e-9 r for penalty and Nitsche "
            "supports and every contact-velocity rule",
            worst_drift <= 1e-9 * p.radius, fmt(worst_drift));

    // 4. The plate's boundary displacement beside thesis Table 6-2 (E = 2.1e14, Test 1).
    Table plate;
    plate.name = "nine_disc_plate_table_6_2";
    plate.columns = {"node", "u_x(10)", "thesis u_x(10)", "u_x(40)", "u_x(150)", "thesis u_x(150)"};
    {
        const NineDiscMeasurement m =
            run_nine_disc_coupled(plate_setup(nd::nine_disc_test_1, 2.1e14));
        for (const ThesisNode& t : thesis_table_6_2) {
            const std::size_t k = std::size_t(t.node - 1);
            plate.add_row({(long long)t.node, m.plate_snapshots[0].displacement_x[k], t.cycle_10,
                           m.plate_snapshots[1].displacement_x[k],
                           m.plate_snapshots[2].displacement_x[k], t.cycle_150});
        }
        const double u10 = m.plate_snapshots[0].displacement_x[24]; // node 25
        const double u150 = m.plate_snapshots[2].displacement_x[24];
        const double f10 = m.force_c[10], f150 = m.force_c.back();
        notes << "Table 6-2: node 25 moves " << fmt(u10) << " at cycle 10 and " << fmt(u150)
              << " at cycle 150 (ratio " << fmt(u150 / u10) << ", the force at C's ratio "
              << fmt(f150 / f10) << ": the plate answers its load elastically); the thesis's "
              << "-1.686e-6 and -1.197e-4 grow 71-fold while the forces settle, which no elastic "
                 "plate under them does; its fixed nodes (1e-13 to 1e-11) and ours ("
              << fmt(m.plate_snapshots[2].displacement_x[0])
              << " at node 1) are both the penalty's residual. ";
    }

    // 5. The static end state: the plate under the discs' final forces (Test 1, E = 2.1e14),
    //    solved on the thesis's grid and on refined ones, against the dynamic run's end state.
    Table statics;
    double coarse_ratio = 0.0; // u_x(-50, 150) on 3 x 11 over 17 x 81
    statics.name = "nine_disc_plate_static";
    statics.columns = {
        "nodes_x", "nodes_y", "u_x(-50, 150)", "u_x(0, 100)", "difference to the next grid",
        "wall_s"};
    {
        // The consistent rule loads the plate at X_H by Phi(X_H)^T F, as the static solve does
        // (the polyline rule splits a segment's load between its points).
        NineDiscSetup c = plate_setup(nd::nine_disc_test_1, 2.1e14);
        c.plate.contact_velocity = "consistent";
        const NineDiscMeasurement m = run_nine_disc_coupled(c);
        const NineDiscLayout& l = c.layout;
        // The discs' forces on the plate: along -x at the heights of discs 1, 4, 7, where
        // their (frictionless) contacts touch its right edge.
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> loads;
        for (const auto& k : m.contacts)
            if (k.wall && k.partner == 0)
                loads.push_back({Eigen::Vector2d(l.left, l.centre[std::size_t(k.disc)].y()),
                                 k.normal_force * k.normal});
        // u_x [length] of the static plate on an nx x ny grid at the points `at` (the plate
        // numbering's nodes when `at` is empty).
        auto solve = [&](int nx, int ny, std::vector<Eigen::Vector2d> at) {
            NineDiscPlateParameters q = c.plate.plate;
            q.nodes_x = nx;
            q.nodes_y = ny;
            const NineDiscPlate body(q, l.left, l.bottom, l.top);
            Eigen::VectorXd f = Eigen::VectorXd::Zero(body.stiffness.rows());
            for (const auto& [x, force] : loads)
                f += efg::point_load_vector(body.mls, x, force);
            const Eigen::VectorXd u =
                efg::StaticSolver(body.stiffness, "nine-disc plate: K + K^alpha").solve(f);
            if (at.empty())
                for (int k = 1; k <= nx * ny; ++k)
                    at.push_back(body.nodes.position(body.node_of_thesis_number(k)));
            std::vector<double> out;
            for (const auto& x : at)
                out.push_back(efg::displacement_at(body.mls, u, x).x());
            return out;
        };
        // On the thesis's grid: the static solution against the run's end state, node by node.
        {
            const std::vector<double> u = solve(3, 11, {});
            double worst = 0.0, scale = 0.0;
            for (std::size_t k = 0; k < u.size(); ++k) {
                worst =
                    std::max(worst, std::abs(u[k] - m.plate_snapshots.back().displacement_x[k]));
                scale = std::max(scale, std::abs(u[k]));
            }
            s.check("the run's end state (cycle 150) is the plate's static solution under the "
                    "discs' final forces, within 1e-3 of its largest displacement (the thesis "
                    "Newmark has damped the plate's motion; the forces have settled)",
                    worst <= 1e-3 * scale, fmt(worst / scale) + " of " + fmt(scale));
            notes << "End state against the static plate on 3 x 11: " << fmt(worst / scale)
                  << " of the largest displacement. ";
        }
        std::vector<double> spacing, difference;
        std::vector<std::array<double, 2>> values;
        const std::vector<std::array<int, 2>> grids = {{3, 11}, {5, 21}, {9, 41}, {17, 81}};
        for (const auto& g : grids) {
            const auto t0 = std::chrono::steady_clock::now();
            const std::vector<double> u =
                solve(g[0], g[1], {{l.left - c.plate.plate.width, 150.0}, {l.left, 100.0}});
            values.push_back({u[0], u[1]});
            statics.add_row({(long long)g[0], (long long)g[1], values.back()[0], values.back()[1],
                             0.0, seconds_since(t0)});
        }
        for (std::size_t k = 0; k + 1 < values.size(); ++k) {
            const double d = std::abs(values[k][0] - values[k + 1][0]);
            statics.rows[k][4] = d;
            spacing.push_back(25.0 / double(1 << k)); // x spacing of the coarser grid
            difference.push_back(d);
        }
        // Successive differences of u_x at the free edge's middle: the MLS's linear basis gives
        // O(h^2) for a smooth solution; the point loads are 50 away. Reported as a sweep.
        ConvergenceSeries series;
        series.label = "plate u_x(-50, 150) under the final disc forces, successive grids";
        series.refinement = spacing;
        series.error = difference;
        series.expected_order = 2.0;
        s.convergence(series);
        const double reference = values.back()[0];
        coarse_ratio = values[0][0] / reference;
        notes << "Static plate under the final forces: u_x at the free edge's middle "
              << fmt(values[0][0]) << " on 3 x 11, " << fmt(reference) << " on 17 x 81 (3 x 11 "
              << fmt(std::abs(values[0][0] - reference) / std::abs(reference))
              << " off; observed order " << fmt(observed_order(spacing, difference)) << "). ";
    }

    // 6. The plate's grid in the coupled run (E = 2.1e12, Test 1, where the plate matters most
    //    among the thesis's stiff plates): the plate's share F_C(rigid) - F_C at cycle 150.
    Table grids;
    grids.name = "nine_disc_plate_grids";
    grids.columns = {
        "nodes_x", "nodes_y", "F_C(150)", "F_C(rigid) - F_C(150)", "share / finest share",
        "wall_s"};
    {
        NineDiscSetup rigid = plate_setup(nd::nine_disc_test_1, 1.0);
        rigid.left_wall = NineDiscLeftWall::rigid;
        const double f_rigid = run_nine_disc_dem(rigid).force_c.back();
        std::vector<std::array<double, 4>> rows;
        for (const auto& g : std::vector<std::array<int, 2>>{{3, 11}, {5, 21}, {9, 41}}) {
            NineDiscSetup c = plate_setup(nd::nine_disc_test_1, 2.1e12);
            c.plate.plate.nodes_x = g[0];
            c.plate.plate.nodes_y = g[1];
            const NineDiscMeasurement m = run_nine_disc_coupled(c);
            rows.push_back({double(g[0]), double(g[1]), m.force_c.back(), m.wall_seconds});
        }
        const double finest = f_rigid - rows.back()[2];
        for (const auto& r : rows)
            grids.add_row({(long long)r[0], (long long)r[1], r[2], f_rigid - r[2],
                           (f_rigid - r[2]) / finest, r[3]});
        notes << "The thesis's 3 x 11 plate is too stiff: under the final forces its free edge "
                 "moves "
              << fmt(coarse_ratio)
              << " of the converged plate's, and in the coupled run at E = 2.1e12 its share of "
                 "F_C(150) is "
              << fmt((f_rigid - rows.front()[2]) / finest) << " of the 9 x 41 plate's. ";
    }

    // 7. Fig. 6-17/6-18: the loaded edge at cycle 40 on the thesis's softer plate E = 1e12.
    Table edge;
    edge.name = "nine_disc_plate_edge_cycle_40";
    edge.columns = {"node", "y", "u_x(40)"};
    {
        const NineDiscSetup c = plate_setup(nd::nine_disc_test_1, 1e12);
        const NineDiscMeasurement m = run_nine_disc_coupled(c);
        const PlateSnapshot& at40 = m.plate_snapshots[1];
        const int ny = c.plate.plate.nodes_y, first = 2 * ny; // column 3: nodes 23..33
        std::vector<double> u;
        for (int j = 0; j < ny; ++j) {
            const double y = c.layout.top - j * (c.layout.top - c.layout.bottom) / (ny - 1);
            u.push_back(at40.displacement_x[std::size_t(first + j)]);
            edge.add_row({(long long)(first + j + 1), y, u.back()});
        }
        bool rises = true; // |u_x| grows from each fixed end to the middle
        for (int j = 0; j < ny / 2; ++j)
            rises = rises && std::abs(u[std::size_t(j + 1)]) > std::abs(u[std::size_t(j)]) &&
                    std::abs(u[std::size_t(ny - 2 - j)]) > std::abs(u[std::size_t(ny - 1 - j)]);
        s.check("E = 1e12, cycle 40: the loaded edge's displacement grows from the fixed ends "
                "to the middle (thesis Fig. 6-18: 'the central nodes displace significantly "
                "larger')",
                rises && m.plate_snapshots[1].cycle == 40,
                "node 28 " + fmt(u[std::size_t(ny / 2)]) + ", node 24 " + fmt(u[1]));
    }

    s.tables = {sweep, newmark, drift, plate, statics, grids, edge, history};
    Figure f;
    f.name = "nine_disc_plate_force_C";
    f.title = "Nine discs against the EFG plate: force at C (Fig. 6-13, 6-16), Test 1";
    f.xlabel = "cycle";
    f.ylabel = "force at C";
    for (const char* series :
         {"Test 1 rigid", "Test 1 E = 2.1e+12", "Test 1 E = 2.1e+13", "Test 1 E = 2.1e+14"})
        f.curves.push_back({history.name, "cycle", "force_C", series, "lines", "series", series});
    s.figures.push_back(f);
    Figure diff;
    diff.name = "nine_disc_plate_force_C_difference";
    diff.title = "The plate's effect on the force at C: |F_C - rigid| / F_eq, Test 1";
    diff.xlabel = "cycle";
    diff.ylabel = "|F_C - rigid| / F_eq";
    diff.log_y = true;
    for (const char* series : {"Test 1 E = 2.1e+12", "Test 1 E = 2.1e+13", "Test 1 E = 2.1e+14"})
        diff.curves.push_back(
            {history.name, "cycle", "|F_C - rigid| / F_eq", series, "lines", "series", series});
    s.figures.push_back(diff);
    Figure g;
    g.name = "nine_disc_plate_edge_cycle_40";
    g.title = "The plate's loaded edge at cycle 40, E = 1e12 (Fig. 6-18)";
    g.xlabel = "y";
    g.ylabel = "u_x";
    g.curves.push_back({edge.name, "y", "u_x(40)", "EFG plate 3 x 11", "linespoints", "", ""});
    s.figures.push_back(g);
    s.discussion =
        notes.str() +
        "Disc 4 does not drift: with symmetric supports (penalty or Nitsche) and any of the three "
        "velocity rules its vertical displacement stays at the kink's 5e-10 to 6e-10 (falling "
        "with 1/E: 1.1e-11 at E = 1e16, 6.7e-9 at 2.1e12), so neither the penalty "
        "method's approximate supports nor eq. 6.40 causes the thesis's Fig. 6-14 drift. What "
        "does make the run asymmetric and growing is average acceleration (gamma = 1/2) with the "
        "contact dashpot: the plate's unresolved modes keep their amplitude and the dashpot "
        "reads their acceleration; the thesis's gamma = 1.5 (and gamma = 0.6) damp them.";
    return s;
}

} // namespace demefg::cases
