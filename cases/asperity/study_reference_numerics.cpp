// Asperity study 6, `asperity.reference_numerics`: work-precision of the references: the
// event-driven oracle over its tolerance (its flights and slides are closed-form, so rtol sets
// only the touch tolerance 100 rtol R within which a support counts as touched and the disc
// is put onto it; the energy ledger shows what that costs), its dependence on the chattering
// threshold, and the thesis's stepped algorithm (eq. 5.4-5.38, corrected) against dt.
// Oracles: the ledger's conservation; the event-driven oracle at rtol 1e-13 and chatter speed
// 1e-6 m/s as references of themselves.
#include "cases/asperity/study_tools.hpp"
#include "cases/framework/study.hpp"

#include "oracles/asperity/event_driven.hpp"
#include "oracles/asperity/stepped.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace demefg::cases {

using namespace asperity_tools;

Study asperity_reference_numerics(const StudyOptions& options) {
    Study s;
    s.title = "Work-precision of the references: touch tolerance, chattering threshold, the "
              "thesis's stepped algorithm";
    s.question = "How accurate and how fast is the event-driven oracle over its tolerance, "
                 "how does its answer depend on the chattering threshold, and does the thesis's "
                 "fixed-step algorithm (eq. 5.4-5.38, corrected) converge to it?";
    s.oracle = "The ledger's conservation (the energy lost must equal the collision and "
               "chatter losses booked); the event-driven oracle at rtol 1e-13 (tolerance sweep) "
               "and at chatter speed 1e-6 m/s (threshold sweep) as references of themselves; "
               "the stepped algorithm against the event-driven solution.";
    s.acceptance = "rtol: flights and slides are closed-form, rtol sets only the touch "
                   "tolerance 100 rtol R; putting the disc onto a support within it moves its "
                   "potential energy by up to m g 100 rtol R unbooked, so the ledger's imbalance "
                   "falls with rtol at observed order in [0.5, 1.5]. "
                   "Chatter threshold: time_to_rest error order in [0.6, 1.5] (the neglected "
                   "Zeno tail lasts ~ threshold / g). Stepped algorithm: RMS vx error over 2 s, "
                   "order in [0.8, 2.3]: its arcs (frozen angular acceleration) and chords are "
                   "second order, the micro bounces shorter than dt that it drops are a first-"
                   "order term that vx hardly feels (they happen at nearly constant vx). The "
                   "oracle's full travel at "
                   "1.0 m/s and rtol 1e-10 is recorded with its wall time (target 50 ms).";
    const AsperitySetup setup = asperity_setup(with({}));
    oracle::AsperityInput in = asperity_oracle_input(setup);
    in.chatter_speed = 1e-5;
    in.sample_interval = 0.01;
    const double t_probe = 5.0; // [s] the x(t) probe time: 25 base discs into the travel
    auto x_at = [&](const oracle::AsperityResult& r) {
        for (const auto& smp : r.samples)
            if (std::abs(smp.time - t_probe) < 1e-9) return smp.x;
        return std::nan("");
    };

    Table tol;
    tol.name = "asperity_oracle_tolerance";
    tol.columns = {"relative_tolerance",   "x_error_at_5s [m]", "time_to_rest_error [s]",
                   "energy_balance [J/m]", "cvode_steps",       "wall_s"};
    in.relative_tolerance = 1e-13;
    const oracle::AsperityResult ref = oracle::solve_asperity_event_driven(in);
    // Looser than 1e-6 the oracle can miss the valley contact of a slide (the disc then
    // rolls back over the first base disc): the sweep starts at 1e-6.
    std::vector<double> rtols = {1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11};
    std::vector<double> rt_used, rt_err, rt_x;
    for (double rtol : rtols) {
        in.relative_tolerance = rtol;
        const auto tb = std::chrono::steady_clock::now();
        const oracle::AsperityResult r = oracle::solve_asperity_event_driven(in);
        const double wall = seconds_since(tb);
        const double ex = std::abs(x_at(r) - x_at(ref));
        const double balance = r.energy_dissipated - r.collision_loss - r.chatter_loss;
        tol.add_row({rtol, ex, std::abs(r.time_to_rest - ref.time_to_rest), balance,
                     (long long)r.solver_steps, wall});
        rt_used.push_back(rtol);
        rt_err.push_back(std::max(std::abs(balance), 1e-300));
        rt_x.push_back(ex);
    }
    // Conservation: the imbalance's reference is zero.
    s.convergence({"oracle ledger imbalance against rtol (touch tolerance 100 rtol R)",
                   rt_used,
                   rt_err,
                   1.0,
                   0.0,
                   {}});
    const double order_rtol = observed_order(rt_used, rt_err);
    s.check("oracle ledger imbalance against rtol: order in [0.5, 1.5]",
            order_rtol >= 0.5 && order_rtol <= 1.5, "order " + fmt(order_rtol, "%.3f"));

    Table chat;
    chat.name = "asperity_chatter_threshold";
    chat.columns = {"chatter_speed [m/s]",
                    "time_to_rest [s]",
                    "time_to_rest_error [s]",
                    "rest_valley",
                    "collisions",
                    "chatter_loss [J/m]",
                    "wall_s"};
    in.relative_tolerance = 1e-10;
    in.sample_interval = 0.0;
    in.chatter_speed = 1e-6; // the smallest the oracle resolves (oracles/asperity/model.hpp)
    const oracle::AsperityResult cref = oracle::solve_asperity_event_driven(in);
    std::vector<double> cs = {1e-2, 1e-3, 1e-4, 1e-5}, c_used, c_err;
    for (double c : cs) {
        in.chatter_speed = c;
        const auto tb = std::chrono::steady_clock::now();
        const oracle::AsperityResult r = oracle::solve_asperity_event_driven(in);
        const double err = std::abs(r.time_to_rest - cref.time_to_rest);
        chat.add_row({c, r.time_to_rest, err, (long long)(r.rest_valley + 1),
                      (long long)r.collisions.size(), r.chatter_loss, seconds_since(tb)});
        c_used.push_back(c);
        c_err.push_back(std::max(err, 1e-16));
    }
    // The reference's own neglected tail, ~ threshold / g at its threshold 1e-6 m/s.
    s.convergence({"oracle time_to_rest against the chatter threshold",
                   c_used,
                   c_err,
                   1.0,
                   1e-6 / setup.gravity,
                   {}});
    const double order_c = observed_order(c_used, c_err);
    s.check("time_to_rest error against the chatter threshold: order in [0.6, 1.5]",
            order_c >= 0.6 && order_c <= 1.5, "order " + fmt(order_c, "%.3f"));

    Table st;
    st.name = "asperity_stepped_convergence";
    st.columns = {"dt [s]", "rms_vx_error_2s [m/s]", "x_error_at_2s [m]", "steps", "wall_s"};
    const double window = 2.0;
    in.chatter_speed = 1e-5;
    in.sample_interval = 0.01;
    in.end_time = window;
    const oracle::AsperityResult ed = oracle::solve_asperity_event_driven(in);
    std::vector<double> sdt, serr;
    const int n_levels = options.quick ? 4 : 5;
    for (int k = 0; k < n_levels; ++k) {
        const double dt = 0.01 / double(10 << k);
        const auto tb = std::chrono::steady_clock::now();
        const oracle::AsperityResult r = oracle::solve_asperity_stepped(in, dt);
        const double wall = seconds_since(tb);
        const TrajectoryError e = trajectory_error(r.samples, ed.samples, window);
        const double xe = std::abs(r.samples.back().x - ed.samples.back().x);
        st.add_row({dt, e.rms_vx, xe, (long long)r.solver_steps, wall});
        sdt.push_back(dt);
        serr.push_back(e.rms_vx);
    }
    s.convergence({"stepped algorithm RMS vx (2 s) against dt, to the event-driven oracle",
                   sdt,
                   serr,
                   1.0,
                   0.0,
                   {}});
    const double order_st = observed_order(sdt, serr);
    s.check("stepped algorithm -> event-driven: order in [0.8, 2.3]",
            order_st >= 0.8 && order_st <= 2.3, "order " + fmt(order_st, "%.3f"));

    Table speed;
    speed.name = "asperity_oracle_speed";
    speed.columns = {"initial_velocity [m/s]",
                     "relative_tolerance",
                     "rest_valley",
                     "collisions",
                     "segments",
                     "cvode_steps",
                     "wall_s"};
    const AsperitySetup fast = asperity_setup(with({{"initial_velocity", 1.0}}));
    oracle::AsperityInput fin = asperity_oracle_input(fast);
    fin.chatter_speed = 1e-5;
    double best = 1e300;
    oracle::AsperityResult fr;
    for (int rep = 0; rep < 3; ++rep) { // best of three: the first pays for cold caches
        const auto tb = std::chrono::steady_clock::now();
        fr = oracle::solve_asperity_event_driven(fin);
        best = std::min(best, seconds_since(tb));
    }
    speed.add_row({1.0, 1e-10, (long long)(fr.rest_valley + 1), (long long)fr.collisions.size(),
                   (long long)fr.segments, (long long)fr.solver_steps, best});

    Figure wp;
    wp.name = "asperity_oracle_work_precision";
    wp.title = "The thesis's stepped algorithm: error of x(2 s) against wall time over dt (the "
               "event-driven oracle's x does not move with rtol: its table)";
    wp.xlabel = "wall time [s]";
    wp.ylabel = "|x - x_event_driven| [m]";
    wp.log_x = wp.log_y = true;
    wp.curves.push_back(
        {st.name, "wall_s", "x_error_at_2s [m]", "thesis stepped (at 2 s)", "linespoints", "", ""});
    s.figures = {wp};
    s.discussion = "Oracle full travel at 1.0 m/s, rtol 1e-10: " + fmt(best * 1e3) +
                   " ms (best of three). The event-driven oracle's x(5 s) is the same at every "
                   "rtol of the sweep (largest difference from rtol 1e-13 " +
                   fmt(*std::max_element(rt_x.begin(), rt_x.end())) +
                   " m): its flights and slides are closed-form, and rtol enters only through "
                   "the touch tolerance (the ledger's imbalance and the chattering's end). The "
                   "stepped algorithm drops every bounce shorter than dt.";
    s.tables = {std::move(tol), std::move(chat), std::move(st), std::move(speed)};
    return s;
}

} // namespace demefg::cases
