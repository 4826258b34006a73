// Self-tests of the asperity references (label unit): events against closed-form kinematics
// (free fall, sliding on a circle, lift-off where the normal force vanishes), the energy
// bookkeeping, the limits e = 1 (never rests) and e = 0 (no rebound), and the closed-form
// flight events (the earliest crossing of a polynomial gap).
#define BOOST_TEST_MODULE asperity_oracle_selftest
#include <boost/test/unit_test.hpp>

#include "oracles/asperity/event_driven.hpp"
#include "oracles/asperity/polynomial_crossing.hpp"
#include "oracles/asperity/stepped.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace demefg::oracle;

namespace {

constexpr double g = 9.81;

// The thesis set-up: r = 0.3 m on base discs r_b = 0.05 m edge to edge, start on top of the
// first one at v0.
AsperityInput thesis_input(double v0, double e) {
    AsperityInput in;
    in.surface = even_asperity_surface(40, 0.05, 0.0);
    in.radius = 0.3;
    in.mass = 2000.0 * M_PI * 0.09;
    in.gravity = g;
    in.start_x = in.surface.centre_x.front();
    in.start_y = 0.35;
    in.start_vx = v0;
    in.restitution = e;
    in.chatter_speed = 1e-5;
    return in;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    vertical_drop_hits_at_the_free_fall_time_and_speed,
    *boost::unit_test::description(
        "a disc dropped from rest onto the top of a base disc hits it at t = sqrt(2h/g) with speed "
        "sqrt(2gh) and leaves with e times that (free fall and the collision map).")) {
    AsperityInput in = thesis_input(0.0, 0.6);
    const double h = 0.02;
    in.start_y = 0.35 + h;
    const double t_hit = std::sqrt(2.0 * h / g), v_hit = std::sqrt(2.0 * g * h);
    in.end_time = 1.5 * t_hit;
    const AsperityResult r = solve_asperity_event_driven(in);
    BOOST_REQUIRE(!r.collisions.empty());
    const AsperityCollision& c = r.collisions.front();
    BOOST_TEST(c.base == 0);
    BOOST_TEST(std::abs(c.time - t_hit) <= 1e-9 * t_hit);
    BOOST_TEST(std::abs(c.normal_speed_before - v_hit) <= 1e-8 * v_hit);
    BOOST_TEST(std::abs(c.normal_speed_after - 0.6 * v_hit) <= 1e-8 * v_hit);
    BOOST_TEST(std::abs(c.contact_angle - M_PI / 2) <= 1e-9);
    // The thesis's stepped algorithm resolves the same event inside a step.
    const AsperityResult st = solve_asperity_stepped(in, 1e-4);
    BOOST_REQUIRE(!st.collisions.empty());
    BOOST_TEST(std::abs(st.collisions.front().normal_speed_before - v_hit) <= 1e-3 * v_hit);
}

BOOST_AUTO_TEST_CASE(sliding_disc_lifts_off_where_the_normal_force_vanishes,
                     *boost::unit_test::description(
                         "a small disc sliding off a lone large base disc lifts off where the "
                         "normal force vanishes, sin(gamma) = (v0^2 + 2 g R)/(3 g R), and lands on "
                         "the substrate where the parabola from there meets y = r.")) {
    AsperityInput in;
    in.surface = even_asperity_surface(3, 0.3, 5.0); // centres 2.1 m apart: a lone disc
    in.radius = 0.05;
    in.gravity = g;
    const double R = 0.35, v0 = 0.2;
    in.start_x = in.surface.centre_x.front();
    in.start_y = R;
    in.start_vx = v0;
    in.restitution = 0.5;
    in.end_time = 2.0;
    const AsperityResult r = solve_asperity_event_driven(in);
    BOOST_REQUIRE(!r.collisions.empty());
    const double s = (v0 * v0 + 2.0 * g * R) / (3.0 * g * R), c = std::sqrt(1.0 - s * s);
    const double v = std::sqrt(g * R * s);
    const double xl = in.start_x + R * c, yl = R * s, vx = v * s, vy = -v * c;
    // y(t) = yl + vy t - g t^2/2 = r
    const double t = (vy + std::sqrt(vy * vy + 2.0 * g * (yl - in.radius))) / g;
    const double x_land = xl + vx * t, v_land = -(vy - g * t);
    const AsperityCollision& hit = r.collisions.front();
    BOOST_TEST(hit.base == -1);
    BOOST_TEST(std::abs(hit.x - x_land) <= 1e-7);
    BOOST_TEST(std::abs(hit.normal_speed_before - v_land) <= 1e-7 * v_land);
    BOOST_TEST(r.lift_offs >= 1);
}

BOOST_AUTO_TEST_CASE(
    dissipated_energy_is_the_sum_of_the_collision_losses,
    *boost::unit_test::description("the energy lost in collisions, chatter ends and the rest adds "
                                   "up to E_m(0) - E_m(rest), to the integration tolerance.")) {
    const AsperityInput in = thesis_input(0.5, 0.128);
    const AsperityResult r = solve_asperity_event_driven(in);
    const double sum = r.collision_loss + r.chatter_loss;
    BOOST_TEST(std::abs(r.energy_dissipated - sum) <= 1e-5 * r.initial_energy);
    BOOST_TEST(r.rest_valley >= 0);
}

BOOST_AUTO_TEST_CASE(elastic_disc_travels_past_the_last_base_disc,
                     *boost::unit_test::description(
                         "an elastic disc (e = 1) never comes to rest: it leaves the surface, and "
                         "the solver says so instead of returning a rest position.")) {
    AsperityInput in = thesis_input(0.5, 1.0);
    in.surface = even_asperity_surface(8, 0.05, 0.0);
    BOOST_CHECK_THROW(solve_asperity_event_driven(in), AsperityPastEnd);
    BOOST_CHECK_THROW(solve_asperity_stepped(in, 1e-4), AsperityPastEnd);
}

BOOST_AUTO_TEST_CASE(
    plastic_collisions_have_no_rebound,
    *boost::unit_test::description(
        "with e = 0 no collision has a rebound, and the disc still rests in a valley.")) {
    const AsperityResult r = solve_asperity_event_driven(thesis_input(0.5, 0.0));
    for (const auto& c : r.collisions)
        BOOST_TEST(c.normal_speed_after == 0.0);
    BOOST_TEST(r.rest_valley >= 0);
}

BOOST_AUTO_TEST_CASE(
    a_pocket_too_wide_to_rest_in_traps_the_disc_on_the_substrate,
    *boost::unit_test::description(
        "the pocket geometry: free play of r = 0.3 m between base discs r_b = 0.05 m at "
        "spacing (2 + 11.9) r_b is 0.695 - 2 sqrt(0.35^2 - 0.3^2) m, escape height r + r_b; "
        "the disc dropped into such a pocket is trapped on the substrate (valley 0) with "
        "less mechanical energy than the escape height needs; at gap_ratio 5 (free play < 0) "
        "it rests in a valley instead.")) {
    using namespace demefg::oracle::asperity_detail;
    AsperityInput in = thesis_input(0.5, 0.128);
    in.surface = even_asperity_surface(40, 0.05, 11.9);
    const double free_play = 0.695 - 2.0 * std::sqrt(0.35 * 0.35 - 0.3 * 0.3);
    BOOST_TEST(std::abs(pocket_free_play(in.surface, 0, 0.3) - free_play) < 1e-15);
    BOOST_TEST(pocket_escape_height(in.surface, 0, 0.3) == 0.35);
    const AsperityResult r = solve_asperity_event_driven(in);
    BOOST_TEST(r.trapped);
    BOOST_TEST(r.rest_valley == 0);
    BOOST_TEST(std::abs(r.rest_y - 0.3) < 1e-9); // on the substrate
    const double mechanical = r.samples.back().kinetic + in.mass * g * r.rest_y;
    BOOST_TEST(mechanical < in.mass * g * 0.35);

    in.surface = even_asperity_surface(40, 0.05, 5.0);
    BOOST_TEST(pocket_free_play(in.surface, 0, 0.3) < 0.0);
    const AsperityResult rest = solve_asperity_event_driven(in);
    BOOST_TEST(!rest.trapped);
    BOOST_TEST(rest.rest_valley >= 0);
}

BOOST_AUTO_TEST_CASE(
    first_crossing_finds_the_earliest_root_in_its_direction,
    *boost::unit_test::description(
        "p = (t-1)(t-2)(t-3)(t-4) = t^4 - 10 t^3 + 35 t^2 - 50 t + 24 falls through zero at t = 1 "
        "and 3 and rises at 2 and 4: the earliest downward crossing is 1, upward 2, either 1; a "
        "horizon short of a root gives none.")) {
    using namespace demefg::oracle::asperity_detail;
    const Quartic p{24.0, -50.0, 35.0, -10.0, 1.0};
    // Brent to 1e-14 relative: a simple root of a well-scaled quartic within a few ulp of that
    BOOST_TEST(first_crossing(p, -1, 10.0).value() == 1.0, boost::test_tools::tolerance(1e-13));
    BOOST_TEST(first_crossing(p, +1, 10.0).value() == 2.0, boost::test_tools::tolerance(1e-13));
    BOOST_TEST(first_crossing(p, 0, 10.0).value() == 1.0, boost::test_tools::tolerance(1e-13));
    BOOST_TEST(!first_crossing(p, -1, 0.5).has_value());
    BOOST_TEST(first_crossing(p, -1, 2.5).value() == 1.0, boost::test_tools::tolerance(1e-13));
    BOOST_CHECK_THROW(first_crossing(p, -1, 0.0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(
    first_crossing_finds_a_graze_a_sampled_search_would_step_over,
    *boost::unit_test::description(
        "p = (t-1)^2 - 1e-12 is below zero only on 1 -+ 1e-6, a window 2e-6 long in a horizon of "
        "10: the cut at the critical point t = 1 brackets it, so the downward root 1 - 1e-6 is "
        "found; p = (t-1)^2 + 1e-12 never crosses.")) {
    using namespace demefg::oracle::asperity_detail;
    const Quartic dip{1.0 - 1e-12, -2.0, 1.0, 0.0, 0.0};
    // near the roots p is a difference of terms of size 1, evaluated to ~2 ulp = 4.4e-16, and
    // |p'| = 2e-6 there: the roots are determined to ~4.4e-16 / 2e-6 = 2.2e-10 (a window of
    // 2e-6 is still resolved to 1e-4 of its length)
    BOOST_TEST(first_crossing(dip, -1, 10.0).value() == 1.0 - 1e-6,
               boost::test_tools::tolerance(2.2e-10));
    BOOST_TEST(first_crossing(dip, +1, 10.0).value() == 1.0 + 1e-6,
               boost::test_tools::tolerance(2.2e-10));
    const Quartic clear{1.0 + 1e-12, -2.0, 1.0, 0.0, 0.0};
    BOOST_TEST(!first_crossing(clear, 0, 10.0).has_value());
}

BOOST_AUTO_TEST_CASE(
    first_crossing_ignores_a_zero_at_the_start,
    *boost::unit_test::description(
        "as CVODE's root finding: p = -t + t^2 is zero at t = 0 and falls: no downward root "
        "there; it rises through zero at t = 1 (upward root 1) and never falls through it "
        "again.")) {
    using namespace demefg::oracle::asperity_detail;
    const Quartic p{0.0, -1.0, 1.0, 0.0, 0.0};
    BOOST_TEST(!first_crossing(p, -1, 10.0).has_value());
    BOOST_TEST(first_crossing(p, +1, 10.0).value() == 1.0, boost::test_tools::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(
    a_slide_that_turns_back_follows_the_pendulum_equation,
    *boost::unit_test::description(
        "a disc on the side of a base disc moving up it too slowly to reach the top turns back "
        "(one reversal) and slides down until it meets the next disc: its sampled angle follows "
        "R g'' = -g cos g integrated independently (GSL rk8pd, 1e-13) to 1e-9 rad, through the "
        "turn, where the closed form's time integral is singular.")) {
    AsperityInput in = thesis_input(0.0, 0.5);
    in.surface = even_asperity_surface(20, 0.05, 1.0); // edge gaps r_b: the valley angle 1.355
    const int j = 5;
    const double R = in.radius + 0.05, xj = in.surface.centre_x[j];
    const double g0 = 1.40, w0 = 0.5; // [rad], [rad/s]: a = w0^2 + k sin g0 < k, turns back
    in.start_x = xj + R * std::cos(g0);
    in.start_y = R * std::sin(g0);
    in.start_vx = -R * w0 * std::sin(g0);
    in.start_vy = R * w0 * std::cos(g0);
    in.sample_interval = 1e-3;
    in.end_time = 0.25; // [s]: the turn is at ~0.07 s, disc 6 (angle 1.355) at ~0.2 s
    const AsperityResult r = solve_asperity_event_driven(in);
    BOOST_TEST(r.reversals == 1);
    // The reference: the pendulum on the circle, y = (g, g').
    struct Pendulum {
        double g_over_R;
    } p{g / R};
    gsl_odeiv2_system sys{[](double, const double y[], double f[], void* q) -> int {
                              f[0] = y[1];
                              f[1] = -static_cast<Pendulum*>(q)->g_over_R * std::cos(y[0]);
                              return GSL_SUCCESS;
                          },
                          nullptr, 2, &p};
    std::unique_ptr<gsl_odeiv2_driver, decltype(&gsl_odeiv2_driver_free)> driver(
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-13, 1e-13),
        &gsl_odeiv2_driver_free);
    double t = 0.0, y[2] = {g0, w0}, worst = 0.0;
    int compared = 0;
    for (const AsperitySample& s : r.samples) {
        // from the first sliding sample (the one at t = 0 precedes the start's contact
        // resolution) until it meets disc 6
        if (s.mode != AsperityMode::sliding || s.base != j) {
            if (compared > 0) break;
            continue;
        }
        BOOST_REQUIRE(gsl_odeiv2_driver_apply(driver.get(), &t, s.time, y) == GSL_SUCCESS);
        worst = std::max(worst, std::abs(std::atan2(s.y, s.x - xj) - y[0]));
        ++compared;
    }
    BOOST_TEST(compared > 150); // through the turn and most of the way back
    // rk8pd at 1e-13 and the closed form's quadrature at 1e-13 over ~0.2 s: 1e-9 rad leaves
    // three orders for the reference's accumulated error
    BOOST_TEST(worst < 1e-9);
}
