// Unit tests of the contact-model interface: the tangential sub-model alone with prescribed
// kinematics (MercuryDPM style: cyclic shear at fixed normal force, a rigidly rotating pair),
// the mixing rules from materials to pair parameters, the refusal of missing or negative
// parameters, the run-time dispatch and its allow-list, and the per-contact energy
// increments summing to the ledger.
#define BOOST_TEST_MODULE dem_contact_model
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "cases/framework/study.hpp"
#include "dem/contact_model/dispatch.hpp"
#include "dem/solver.hpp"

#include <cmath>
#include <string>

using namespace demefg;
using namespace demefg::dem;
using demefg::verification::within;

namespace {

/// Kinematics of a contact with normal n and tangential relative velocity v_t, for dt.
template <int D>
ContactKinematics<D> sheared(const Vec<D>& n, const Vec<D>& v_t, double dt, double overlap) {
    ContactKinematics<D> k;
    k.normal = n;
    k.relative_velocity = v_t;
    k.overlap = overlap;
    k.dt = dt;
    return k;
}

/// The normal part a tangential sub-model reads: F_n [N] and the normal dashpot's eta_n [N s/m].
NormalForce pressed(double normal_force, double normal_dashpot = 0.0) {
    NormalForce f;
    f.total = normal_force;
    f.damping_coefficient = normal_dashpot;
    return f;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    cyclic_shear_dissipates_the_jenkins_loop_exactly,
    *boost::unit_test::description(
        "linear_history at fixed normal force N under a triangular tangential displacement of "
        "amplitude A = 3 mu N / k_t: the force never exceeds mu N, equals it while sliding, and "
        "each steady cycle dissipates 4 mu N (A - mu N / k_t) to round-off (1e-12), for "
        "increments that do not divide the yield displacement.")) {
    using T = tangential::LinearHistory;
    const T::Pair pair{2.0e5, 0.4};
    const double normal_force = 3.0, cap = pair.friction * normal_force;
    const double yield = cap / pair.stiffness, amplitude = 3.0 * yield;
    const int per_quarter = 37; // increments of A/37: the yield point falls inside a step
    const double dt = 1e-6, du = amplitude / per_quarter, speed = du / dt;
    T::History<3> h;
    const Vec<3> n = Vec<3>::UnitZ(), t = Vec<3>::UnitX();
    double slip = 0.0, worst_excess = 0.0;
    std::vector<double> per_cycle;
    // First quarter 0 -> A, then full cycles A -> -A -> A.
    auto drive = [&](int steps, double direction) {
        for (int s = 0; s < steps; ++s) {
            const auto out =
                T::evaluate(pair, sheared<3>(n, Vec<3>(direction * speed * t), dt, 1e-5),
                            pressed(normal_force), h);
            worst_excess = std::max(worst_excess, out.force.norm() - cap);
            if (out.sliding) BOOST_TEST(within(out.force.norm(), cap, 1e-14));
            BOOST_TEST(std::abs(out.force.dot(n)) == 0.0);
            slip += out.slip_work;
        }
    };
    drive(per_quarter, +1.0);
    for (int cycle = 0; cycle < 3; ++cycle) {
        const double before = slip;
        drive(2 * per_quarter, -1.0);
        drive(2 * per_quarter, +1.0);
        per_cycle.push_back(slip - before);
    }
    BOOST_TEST(worst_excess <= 1e-15 * cap);
    const double loop = 4.0 * cap * (amplitude - yield);
    for (double w : per_cycle)
        BOOST_TEST(within(w, loop, 1e-12));
}

BOOST_AUTO_TEST_CASE(
    a_rigidly_rotating_pair_keeps_its_shear_force_rotated,
    *boost::unit_test::description(
        "a stuck contact whose normal turns with the pair (no relative motion at the contact "
        "point) keeps |F_t| to round-off and its force turns with it: in 2D after 1000 steps of "
        "1 mrad, F_t = R(1 rad) F_t(0) to 1e-12; in 3D for a turn in the plane of n and F_t.")) {
    using T = tangential::LinearHistory;
    const T::Pair pair{1.0e5, 0.5};
    const double big_normal_force = 1e3; // the cap never acts
    {
        T::History<2> h;
        h.spring = Vec<2>(2e-6, 0.0);
        Vec<2> n(0.0, 1.0);
        const auto first = T::evaluate(pair, sheared<2>(n, Vec<2>::Zero(), 1e-6, 1e-5),
                                       pressed(big_normal_force), h);
        const double angle = 1e-3;
        Eigen::Matrix2d r;
        r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
        tangential::TangentialForce<2> out = first;
        for (int s = 0; s < 1000; ++s) {
            n = r * n;
            out = T::evaluate(pair, sheared<2>(n, Vec<2>::Zero(), 1e-6, 1e-5),
                              pressed(big_normal_force), h);
        }
        Eigen::Matrix2d whole;
        whole << std::cos(1.0), -std::sin(1.0), std::sin(1.0), std::cos(1.0);
        BOOST_TEST(within(out.force.norm(), first.force.norm(), 1e-13));
        BOOST_TEST((out.force - whole * first.force).norm() <= 1e-12 * first.force.norm());
    }
    {
        T::History<3> h;
        h.spring = Vec<3>(2e-6, 0.0, 0.0);
        Vec<3> n = Vec<3>::UnitZ();
        const auto first = T::evaluate(pair, sheared<3>(n, Vec<3>::Zero(), 1e-6, 1e-5),
                                       pressed(big_normal_force), h);
        const Eigen::Matrix3d r = Eigen::AngleAxisd(1e-3, Vec<3>::UnitY()).toRotationMatrix();
        tangential::TangentialForce<3> out = first;
        for (int s = 0; s < 1000; ++s) {
            n = r * n;
            out = T::evaluate(pair, sheared<3>(n, Vec<3>::Zero(), 1e-6, 1e-5),
                              pressed(big_normal_force), h);
        }
        const Eigen::Matrix3d whole = Eigen::AngleAxisd(1.0, Vec<3>::UnitY()).toRotationMatrix();
        BOOST_TEST(within(out.force.norm(), first.force.norm(), 1e-13));
        BOOST_TEST((out.force - whole * first.force).norm() <= 1e-12 * first.force.norm());
    }
}

BOOST_AUTO_TEST_CASE(
    the_tangential_dashpot_adds_minus_xgammat_eta_n_v_t,
    *boost::unit_test::description(
        "below the cap, linear_history with xgammat gives F = -k_t (u + v_t dt) - xgammat eta_n "
        "v_t and mindlin/force F = S - k_M delta^{1/2} v_t dt - xgammat eta_n v_t (v_t the "
        "tangential part of the relative velocity), to round-off (1e-14), and reports eta_t = "
        "xgammat eta_n for the stability check; xgammat = 0 gives the dashpot-free force.")) {
    const double eta_n = 3.0, ratio = 0.7, dt = 1e-6, overlap = 4e-5;
    const Vec<3> n = Vec<3>::UnitZ();
    const Vec<3> velocity(0.2, -0.1, 0.05); // its normal part 0.05 is not tangential
    const Vec<3> v_t(0.2, -0.1, 0.0);
    const NormalForce normal = pressed(1e3, eta_n); // the cap far away
    {
        using T = tangential::LinearHistory;
        T::History<3> h;
        const Vec<3> u0(1e-6, 2e-6, 0.0);
        h.spring = u0;
        const T::Pair pair{2e5, 0.5, ratio};
        const auto out = T::evaluate(pair, sheared<3>(n, velocity, dt, overlap), normal, h);
        const Vec<3> expected = -pair.stiffness * (u0 + dt * v_t) - ratio * eta_n * v_t;
        BOOST_TEST((out.force - expected).norm() <= 1e-14 * expected.norm());
        BOOST_TEST(within(out.damping_coefficient, ratio * eta_n, 1e-15));
        BOOST_TEST(!out.sliding);
        BOOST_TEST((h.spring - (u0 + dt * v_t)).norm() <= 1e-15 * u0.norm());
        T::History<3> free;
        free.spring = u0;
        const T::Pair no_dashpot{2e5, 0.5, 0.0};
        const auto plain =
            T::evaluate(no_dashpot, sheared<3>(n, velocity, dt, overlap), normal, free);
        BOOST_TEST((plain.force + no_dashpot.stiffness * (u0 + dt * v_t)).norm() <=
                   1e-14 * plain.force.norm());
        BOOST_TEST(plain.damping_coefficient == 0.0);
    }
    {
        using T = tangential::MindlinForce;
        T::History<3> h;
        const Vec<3> s0(-0.02, 0.01, 0.0);
        h.spring_force = s0;
        const T::Pair pair{3e7, 0.5, ratio};
        const auto out = T::evaluate(pair, sheared<3>(n, velocity, dt, overlap), normal, h);
        const double k_t = pair.stiffness_coefficient * std::sqrt(overlap);
        const Vec<3> expected = s0 - k_t * dt * v_t - ratio * eta_n * v_t;
        BOOST_TEST((out.force - expected).norm() <= 1e-14 * expected.norm());
        BOOST_TEST(within(out.stiffness, k_t, 1e-15));
        BOOST_TEST(within(out.strain_energy, 0.5 * h.spring_force.squaredNorm() / k_t, 1e-15));
    }
}

BOOST_AUTO_TEST_CASE(
    on_the_cap_the_spring_keeps_what_the_dashpot_does_not_carry,
    *boost::unit_test::description(
        "LAMMPS's cap with the tangential dashpot: a trial -k_t u - eta_t v_t beyond mu N is "
        "scaled onto the cap along itself (|F| = mu N to 1e-15) and the spring reset so that "
        "-k_t u - eta_t v_t is the capped force again (1e-14); on a zero cap (N = 0) the force "
        "vanishes and the spring holds u = -eta_t v_t / k_t; the same for mindlin/force with "
        "the force as history.")) {
    const double eta_n = 2.0, ratio = 0.5, eta = ratio * eta_n, dt = 1e-6, overlap = 4e-5;
    const Vec<2> n = Vec<2>::UnitY();
    const Vec<2> v_t(0.3, 0.0);
    {
        using T = tangential::LinearHistory;
        const T::Pair pair{1e5, 0.4, ratio};
        const double normal_force = 1.0, cap = pair.friction * normal_force;
        T::History<2> h;
        h.spring = Vec<2>(3e-6, 0.0); // stretched along the motion: -k u = -0.3 N
        const Vec<2> trial = -pair.stiffness * (h.spring + dt * v_t) - eta * v_t;
        BOOST_REQUIRE(trial.norm() > cap);
        const auto out =
            T::evaluate(pair, sheared<2>(n, v_t, dt, overlap), pressed(normal_force, eta_n), h);
        BOOST_TEST(out.sliding);
        BOOST_TEST(within(out.force.norm(), cap, 1e-15));
        BOOST_TEST((out.force - trial * (cap / trial.norm())).norm() <= 1e-15 * cap);
        BOOST_TEST((-pair.stiffness * h.spring - eta * v_t - out.force).norm() <= 1e-14 * cap);
        BOOST_TEST(within(out.strain_energy, 0.5 * pair.stiffness * h.spring.squaredNorm(), 1e-14));
        BOOST_TEST(out.slip_work > 0.0);
        T::History<2> unloaded;
        const auto zero =
            T::evaluate(pair, sheared<2>(n, v_t, dt, overlap), pressed(0.0, eta_n), unloaded);
        BOOST_TEST(zero.force.norm() == 0.0);
        BOOST_TEST((unloaded.spring + eta * v_t / pair.stiffness).norm() <=
                   1e-15 * eta * v_t.norm() / pair.stiffness);
    }
    {
        using T = tangential::MindlinForce;
        const T::Pair pair{3e7, 0.4, ratio};
        const double normal_force = 1.0, cap = pair.friction * normal_force;
        T::History<2> h;
        h.spring_force = Vec<2>(-0.35, 0.0);
        const double k_t = pair.stiffness_coefficient * std::sqrt(overlap);
        const Vec<2> trial = h.spring_force - k_t * dt * v_t - eta * v_t;
        BOOST_REQUIRE(trial.norm() > cap);
        const auto out =
            T::evaluate(pair, sheared<2>(n, v_t, dt, overlap), pressed(normal_force, eta_n), h);
        BOOST_TEST(out.sliding);
        BOOST_TEST(within(out.force.norm(), cap, 1e-15));
        BOOST_TEST((h.spring_force - eta * v_t - out.force).norm() <= 1e-14 * cap);
    }
}

BOOST_AUTO_TEST_CASE(
    mindlin_force_at_fixed_overlap_dissipates_the_jenkins_loop,
    *boost::unit_test::description(
        "mindlin/force at fixed overlap (k_t = k_M delta^{1/2} constant) under a triangular "
        "tangential displacement of amplitude A = 3 mu N / k_t: |F| <= mu N, = mu N while "
        "sliding, and each steady cycle dissipates 4 mu N (A - mu N / k_t) to round-off (1e-12) "
        "for increments that do not divide the yield displacement; the peak force after the "
        "reversal falls at k_t per unit displacement.")) {
    using T = tangential::MindlinForce;
    const T::Pair pair{3e7, 0.4};
    const double overlap = 2.5e-5, k_t = pair.stiffness_coefficient * std::sqrt(overlap);
    const double normal_force = 3.0, cap = pair.friction * normal_force;
    const double yield = cap / k_t, amplitude = 3.0 * yield;
    const int per_quarter = 41;
    const double dt = 1e-6, du = amplitude / per_quarter, speed = du / dt;
    T::History<3> h;
    const Vec<3> n = Vec<3>::UnitZ(), t = Vec<3>::UnitX();
    double slip = 0.0, worst_excess = 0.0;
    std::vector<double> per_cycle;
    tangential::TangentialForce<3> out;
    auto drive = [&](int steps, double direction) {
        for (int s = 0; s < steps; ++s) {
            out = T::evaluate(pair, sheared<3>(n, Vec<3>(direction * speed * t), dt, overlap),
                              pressed(normal_force), h);
            worst_excess = std::max(worst_excess, out.force.norm() - cap);
            if (out.sliding) BOOST_TEST(within(out.force.norm(), cap, 1e-14));
            slip += out.slip_work;
        }
    };
    drive(per_quarter, +1.0);
    BOOST_TEST(within(out.force.x(), -cap, 1e-14)); // at +A the force holds the cap against it
    drive(1, -1.0);                                 // the first step back is elastic
    BOOST_TEST(within(out.force.x(), -cap + k_t * du, 1e-12));
    drive(2 * per_quarter - 1, -1.0);
    drive(2 * per_quarter, +1.0);
    for (int cycle = 0; cycle < 3; ++cycle) {
        const double before = slip;
        drive(2 * per_quarter, -1.0);
        drive(2 * per_quarter, +1.0);
        per_cycle.push_back(slip - before);
    }
    BOOST_TEST(worst_excess <= 1e-15 * cap);
    const double loop = 4.0 * cap * (amplitude - yield);
    for (double w : per_cycle)
        BOOST_TEST(within(w, loop, 1e-12));
}

BOOST_AUTO_TEST_CASE(
    mindlin_force_keeps_its_force_when_the_overlap_changes,
    *boost::unit_test::description(
        "the incremental force law, no cap: sheared by v dt per step while sqrt(delta) rises "
        "linearly over n steps, S = -k_M v dt sqrt(delta_0) (n + (n + 1)/2) (the sum of the "
        "steps' k_t, to 1e-13); unloaded to a smaller overlap without shear, S is kept (no "
        "rescale: mindlin/force, not mindlin_rescale/force) and its energy S^2/(2 k_t) grows; "
        "sheared back, S falls at the new k_t and vanishes after S / k_t(delta), not after "
        "S / k_t(delta_max)")) {
    using T = tangential::MindlinForce;
    const T::Pair pair{3e7, 0.5};
    const Vec<3> n = Vec<3>::UnitZ(), t = Vec<3>::UnitX();
    const double root0 = std::sqrt(1e-5), dt = 1e-6, v = 0.01;
    const int steps = 50;
    T::History<3> h;
    tangential::TangentialForce<3> out;
    for (int i = 1; i <= steps; ++i) {
        const double root = root0 * (1.0 + double(i) / steps);
        out = T::evaluate(pair, sheared<3>(n, Vec<3>(v * t), dt, root * root), pressed(1e3), h);
    }
    const double loaded =
        -pair.stiffness_coefficient * v * dt * root0 * (steps + 0.5 * (steps + 1));
    BOOST_TEST(within(out.force.x(), loaded, 1e-13));
    const double stored = out.force.x(), energy_loaded = out.strain_energy;
    const double small_overlap = 1e-5; // unload from (2 root0)^2 = 4e-5
    out = T::evaluate(pair, sheared<3>(n, Vec<3>::Zero(), dt, small_overlap), pressed(1e3), h);
    BOOST_TEST(out.force.x() == stored);
    BOOST_TEST(within(out.strain_energy, 2.0 * energy_loaded, 1e-13)); // k_t halved
    const double k_small = pair.stiffness_coefficient * std::sqrt(small_overlap);
    const double back = -stored / k_small; // the displacement that unloads S at k_t(delta)
    const int back_steps = 40;
    for (int i = 0; i < back_steps; ++i)
        out = T::evaluate(pair,
                          sheared<3>(n, Vec<3>(-back / (back_steps * dt) * t), dt, small_overlap),
                          pressed(1e3), h);
    BOOST_TEST(std::abs(out.force.x()) <= 1e-13 * std::abs(stored));
}

BOOST_AUTO_TEST_CASE(
    a_rigidly_rotating_mindlin_pair_keeps_its_force_rotated,
    *boost::unit_test::description(
        "mindlin/force, stuck, the normal turning with the pair (no relative motion at the "
        "contact point) over 1000 steps of 1 mrad: |F_t| kept to 1e-13 and F_t = R(1 rad) "
        "F_t(0) to 1e-12, in 3D (a turn in the plane of n and F_t) and 2D")) {
    using T = tangential::MindlinForce;
    const T::Pair pair{3e7, 0.5};
    const double overlap = 2e-5;
    {
        T::History<3> h;
        h.spring_force = Vec<3>(0.2, 0.0, 0.0);
        Vec<3> n = Vec<3>::UnitZ();
        const auto first =
            T::evaluate(pair, sheared<3>(n, Vec<3>::Zero(), 1e-6, overlap), pressed(1e3), h);
        const Eigen::Matrix3d r = Eigen::AngleAxisd(1e-3, Vec<3>::UnitY()).toRotationMatrix();
        tangential::TangentialForce<3> out = first;
        for (int s = 0; s < 1000; ++s) {
            n = r * n;
            out = T::evaluate(pair, sheared<3>(n, Vec<3>::Zero(), 1e-6, overlap), pressed(1e3), h);
        }
        const Eigen::Matrix3d whole = Eigen::AngleAxisd(1.0, Vec<3>::UnitY()).toRotationMatrix();
        BOOST_TEST(within(out.force.norm(), first.force.norm(), 1e-13));
        BOOST_TEST((out.force - whole * first.force).norm() <= 1e-12 * first.force.norm());
    }
    {
        T::History<2> h;
        h.spring_force = Vec<2>(0.2, 0.0);
        Vec<2> n(0.0, 1.0);
        const auto first =
            T::evaluate(pair, sheared<2>(n, Vec<2>::Zero(), 1e-6, overlap), pressed(1e3), h);
        Eigen::Matrix2d r, whole;
        r << std::cos(1e-3), -std::sin(1e-3), std::sin(1e-3), std::cos(1e-3);
        whole << std::cos(1.0), -std::sin(1.0), std::sin(1.0), std::cos(1.0);
        tangential::TangentialForce<2> out = first;
        for (int s = 0; s < 1000; ++s) {
            n = r * n;
            out = T::evaluate(pair, sheared<2>(n, Vec<2>::Zero(), 1e-6, overlap), pressed(1e3), h);
        }
        BOOST_TEST(within(out.force.norm(), first.force.norm(), 1e-13));
        BOOST_TEST((out.force - whole * first.force).norm() <= 1e-12 * first.force.norm());
    }
}

BOOST_AUTO_TEST_CASE(
    mindlin_stiffness_is_pfc_hertz_mindlin_shear_stiffness,
    *boost::unit_test::description(
        "mindlin/force's k_t = k_M delta^{1/2} for two bodies of the same G, nu equals PFC's "
        "Hertz-Mindlin k_s = 2 (3 G^2 (1 - nu) R~)^{1/3} / (2 - nu) F_n^{1/3} at the Hertz "
        "F_n(delta), and Mindlin's 8 G* sqrt(R* delta) with 1/G* = (2 - nu)/G + (2 - nu)/G, R* = "
        "R1 R2/(R1 + R2) (1e-14); against a rigid wall it is the body's own PFC value, "
        "1/sqrt(8) of Mindlin's rigid-wall 8 G/(2 - nu) sqrt(R delta); k_t/(dF_n/d delta) = "
        "2 (1 - nu)/(2 - nu); xgammat is the mean and a negative one is refused naming it.")) {
    Material glass, wall;
    glass.shear_modulus = 2.5e10;
    glass.poisson_ratio = 0.25;
    glass.friction = wall.friction = 0.3;
    glass.tangential_damping = 0.4;
    wall.tangential_damping = 0.6;
    const double r1 = 2e-3, r2 = 5e-3, overlap = 3e-6, g = 2.5e10, nu = 0.25;
    const tangential::MindlinForce mindlin{};
    const normal::Hertz hertz{};
    const MaterialPair two{glass, glass, r1, r2, 1.0, 1.0};
    const auto p = mindlin.prepare(two);
    const double k_t = tangential::MindlinForce::stiffness(p, overlap);
    const double r_pfc = 2.0 * r1 * r2 / (r1 + r2);
    const double f_n = normal::Hertz::force(hertz.prepare(two), overlap);
    const double k_s =
        2.0 * std::cbrt(3.0 * g * g * (1.0 - nu) * r_pfc) / (2.0 - nu) * std::cbrt(f_n);
    BOOST_TEST(within(k_t, k_s, 1e-14));
    const double g_star = 1.0 / ((2.0 - nu) / g + (2.0 - nu) / g);
    const double r_star = r1 * r2 / (r1 + r2);
    BOOST_TEST(within(k_t, 8.0 * g_star * std::sqrt(r_star * overlap), 1e-14));
    BOOST_TEST(within(k_t / normal::Hertz::tangent_stiffness(hertz.prepare(two), overlap),
                      2.0 * (1.0 - nu) / (2.0 - nu), 1e-14));
    BOOST_TEST(within(p.dashpot_ratio, 0.4, 1e-15));
    const MaterialPair on_wall{glass, wall, r1, rigid, 1.0, rigid};
    const auto w = mindlin.prepare(on_wall);
    const double k_wall = tangential::MindlinForce::stiffness(w, overlap);
    BOOST_TEST(
        within(k_wall, 8.0 * g / (2.0 - nu) * std::sqrt(r1 * overlap) / std::sqrt(8.0), 1e-14));
    BOOST_TEST(within(w.dashpot_ratio, 0.5, 1e-15));
    Material negative = glass;
    negative.tangential_damping = -0.1;
    try {
        mindlin.prepare(MaterialPair{negative, negative, r1, r2, 1.0, 1.0});
        BOOST_FAIL("a negative tangential_damping was accepted");
    } catch (const MaterialError& e) {
        BOOST_TEST(std::string(e.what()).find("mindlin/force: tangential_damping = -0.1") !=
                   std::string::npos);
    }
    BOOST_CHECK_THROW(
        tangential::LinearHistory{}.prepare(MaterialPair{negative, negative, r1, r2, 1.0, 1.0}),
        MaterialError);
}

BOOST_AUTO_TEST_CASE(
    the_frictional_allow_list_holds_mindlin_with_hertz_only,
    *boost::unit_test::description(
        "FrictionalModels dispatches hertz/<damping>/mindlin/force and hooke or "
        "hertz/<damping>/linear_history, and refuses hooke with mindlin/force, naming it.")) {
    ContactModelSpec spec;
    spec.normal = "hertz";
    spec.damping = "mass_velocity";
    spec.tangential = "mindlin/force";
    BOOST_TEST(with_contact_model<FrictionalModels>(spec, [](const auto& m) { return m.name(); }) ==
               "hertz/mass_velocity/mindlin/force/none");
    spec.normal = "hooke";
    spec.tangential = "linear_history";
    BOOST_TEST(with_contact_model<FrictionalModels>(
        spec, [](const auto& m) { return std::decay_t<decltype(m)>::frictional; }));
    spec.tangential = "mindlin/force";
    BOOST_CHECK_EXCEPTION(with_contact_model<FrictionalModels>(spec, [](const auto&) {}),
                          std::invalid_argument, [](const std::invalid_argument& e) {
                              return std::string(e.what()).find(
                                         "hooke/mass_velocity/mindlin/force/none is not "
                                         "compiled in") != std::string::npos;
                          });
}

BOOST_AUTO_TEST_CASE(
    pair_parameters_follow_the_mixing_rules,
    *boost::unit_test::description(
        "pair parameters from two materials: series normal and shear stiffness (a rigid wall "
        "leaves the particle's), mu = min, damping ratio the mean, k_H from the mean G and nu "
        "and R~ (the wall: the particle's own), m_c with a fixed partner = the moving mass.")) {
    using M = ContactModel<normal::Hooke, damping::Viscous, tangential::LinearHistory>;
    Material a, b, wall;
    a.normal_stiffness = 3e5;
    b.normal_stiffness = 6e5;
    a.shear_stiffness = 1e5;
    b.shear_stiffness = 1e5;
    a.friction = 0.5;
    b.friction = 0.3;
    a.damping_ratio = 0.2;
    b.damping_ratio = 0.4;
    wall.damping_ratio = 0.2;
    const M model{};
    const auto ab = model.prepare(MaterialPair{a, b, 1e-3, 2e-3, 2.0, 2.0});
    BOOST_TEST(within(ab.normal.stiffness, 2e5, 1e-15));
    BOOST_TEST(within(ab.tangential.stiffness, 5e4, 1e-15));
    BOOST_TEST(ab.tangential.friction == 0.3);
    BOOST_TEST(within(ab.damping.damping_ratio, 0.3, 1e-15));
    BOOST_TEST(ab.effective_mass == 1.0);
    const auto aw = model.prepare(MaterialPair{a, wall, 1e-3, rigid, 2.0, rigid});
    BOOST_TEST(aw.normal.stiffness == 3e5);
    BOOST_TEST(aw.effective_mass == 2.0);
    BOOST_TEST(aw.damping.damping_ratio == 0.2);

    Material g1, g2;
    g1.shear_modulus = 2e9;
    g1.poisson_ratio = 0.2;
    g2.shear_modulus = 4e9;
    g2.poisson_ratio = 0.3;
    const normal::Hertz hertz{};
    const double r1 = 1e-3, r2 = 3e-3;
    BOOST_TEST(within(hertz.prepare(MaterialPair{g1, g2, r1, r2, 1, 1}).hertz_stiffness,
                      hertz_stiffness_pfc(3e9, 0.25, 2 * r1 * r2 / (r1 + r2)), 1e-14));
    BOOST_TEST(within(hertz.prepare(MaterialPair{g1, wall, r1, rigid, 1, rigid}).hertz_stiffness,
                      hertz_stiffness_pfc(2e9, 0.2, r1), 1e-14));
}

BOOST_AUTO_TEST_CASE(
    a_missing_or_negative_pair_parameter_is_refused_naming_it,
    *boost::unit_test::description(
        "the solver refuses, before the first step, a scene whose materials leave a parameter "
        "the model reads unset or out of range (two rigid bodies for hooke, a negative friction, "
        "a negative damping ratio, a material index that does not exist), naming the sub-model "
        "or the material, the parameter and the value; a negative value on one material is "
        "refused even where the pair's mean would be in range.")) {
    using M = ContactModel<normal::Hooke, damping::Viscous, tangential::LinearHistory>;
    auto scene_with = [](Material m) {
        Scene<2> s;
        s.materials = {m};
        s.particles.add(Vec<2>(0, 0), Vec<2>::Zero(), 0.01, 1.0);
        s.particles.add(Vec<2>(0.05, 0), Vec<2>::Zero(), 0.01, 1.0);
        return s;
    };
    Material good;
    good.normal_stiffness = 1e5;
    good.shear_stiffness = 1e5;
    good.friction = 0.5;
    SolverOptions o;
    o.dt = 1e-5;
    auto message = [&](Material m) -> std::string {
        auto s = scene_with(m);
        try {
            Solver<2, M> solver(s, M{}, o);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "";
    };
    BOOST_TEST(message(good).empty());
    Material no_stiffness = good;
    no_stiffness.normal_stiffness = rigid;
    BOOST_TEST(message(no_stiffness).find("hooke: normal_stiffness = inf") != std::string::npos);
    Material negative_friction = good;
    negative_friction.friction = -0.1;
    BOOST_TEST(message(negative_friction).find("material 0: friction = -0.1 is outside [0, inf)") !=
               std::string::npos);
    Material negative_damping = good;
    negative_damping.damping_ratio = -0.2;
    BOOST_TEST(message(negative_damping).find("material 0: damping_ratio = -0.2") !=
               std::string::npos);
    auto s = scene_with(good);
    s.particles.material[1] = 3;
    BOOST_CHECK_THROW((Solver<2, M>(s, M{}, o)), std::invalid_argument);
    // A negative value is refused on its own material, before the mean of the pair (here
    // (-0.1 + 0.3)/2 = 0.1, a valid ratio) could hide it.
    auto mixed = scene_with(good);
    Material positive = good;
    positive.damping_ratio = 0.3;
    negative_damping.damping_ratio = -0.1;
    mixed.materials = {positive, negative_damping};
    mixed.particles.material[1] = 1;
    std::string mixed_message;
    try {
        Solver<2, M> solver(mixed, M{}, o);
    } catch (const std::invalid_argument& e) {
        mixed_message = e.what();
    }
    BOOST_TEST(mixed_message.find("material 1: damping_ratio = -0.1 is outside [0, inf)") !=
               std::string::npos);
}

BOOST_AUTO_TEST_CASE(
    dispatch_compiles_each_allowed_model_and_refuses_the_rest,
    *boost::unit_test::description(
        "with_contact_model maps run-time names to the compiled model (its sub-models and "
        "scene-wide options set) and refuses a combination outside the allow-list, naming it "
        "and listing the allowed ones.")) {
    ContactModelSpec spec;
    spec.normal = "hertz";
    spec.damping = "viscous";
    spec.tension = TensionPolicy::no_tension;
    spec.dashpot_stiffness = damping::DashpotStiffness::secant;
    const std::string name = with_contact_model<FrictionlessModels>(spec, [](const auto& m) {
        BOOST_TEST((m.tension == TensionPolicy::no_tension));
        return m.name();
    });
    BOOST_TEST(name == "hertz/viscous/none/none/no_tension");
    spec.tangential = "linear_history";
    try {
        with_contact_model<FrictionlessModels>(spec, [](const auto&) {});
        BOOST_FAIL("a model outside the allow-list was accepted");
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        BOOST_TEST(what.find("hertz/viscous/linear_history/none") != std::string::npos);
        BOOST_TEST(what.find("allowed: hooke/none/none/none") != std::string::npos);
    }
    BOOST_TEST(with_contact_model<DampingVariants<tangential::LinearHistory>>(
        spec, [](const auto& m) { return std::decay_t<decltype(m)>::frictional; }));
}

BOOST_AUTO_TEST_CASE(
    contact_energy_increments_sum_to_the_ledger,
    *boost::unit_test::description(
        "in a damped 2D pile of discs falling on a floor (contacts opening and closing), at "
        "every step the per-contact dashpot increments of the open and the ended contacts sum "
        "to the ledger's dashpot increment (to 1e-14 of the total), and the totals balance.")) {
    Scene<2> scene;
    Material grain, floor;
    grain.normal_stiffness = floor.normal_stiffness = 2e5;
    grain.damping_ratio = floor.damping_ratio = 0.3;
    scene.materials = {grain, floor};
    scene.gravity = Vec<2>(0, -9.81);
    for (int i = 0; i < 12; ++i)
        scene.particles.add(Vec<2>(0.021 * (i % 4) + 0.001 * (i / 4), 0.011 + 0.0205 * (i / 4)),
                            Vec<2>(0.0, -0.2 * (i % 3)), 0.01, 0.3);
    scene.add_plane(Vec<2>::Zero(), Vec<2>::UnitY(), Vec<2>::Zero(), 1);
    SolverOptions o;
    o.dt = 0.02 * std::sqrt(0.3 / 2e5);
    Solver<2, ContactModel<normal::Hooke, damping::Viscous>> solver(scene, {}, o);
    double before = 0.0, worst = 0.0;
    long ended = 0;
    for (int n = 0; n < 20000; ++n) {
        solver.step();
        double sum = 0.0;
        for (const auto& w : solver.contact_work())
            sum += w.dashpot;
        for (const auto& w : solver.ended_work())
            sum += w.dashpot;
        ended += long(solver.ended_contacts().size());
        worst = std::max(worst, std::abs(solver.energy().dashpot - before - sum));
        before = solver.energy().dashpot;
    }
    BOOST_TEST(ended > 0);
    BOOST_TEST(solver.energy().dashpot > 0.0);
    BOOST_TEST(worst <= 1e-14 * solver.energy().dashpot);
}

namespace {

/// Worst |E_total(t) - E_total(t_1)| over an oblique damped stick-slip impact, relative to
/// the incident kinetic energy, at dt = T_c / steps.
template <int D> double frictional_ledger_drift(double steps, double tangential_damping = 0.0) {
    using M = ContactModel<normal::Hooke, damping::Viscous, tangential::LinearHistory>;
    const double r = 5e-3, m = particle_mass<D>(2600.0, r),
                 k = 1e5 * m / particle_mass<3>(2600.0, r);
    const double speed = 2.5, dt = M_PI * std::sqrt(m / k) / steps;
    Scene<D> scene;
    Material body, wall;
    body.normal_stiffness = k;
    body.shear_stiffness = 2.0 / 7.0 * k;
    body.friction = wall.friction = 0.3;
    body.damping_ratio = wall.damping_ratio = 0.2;
    body.tangential_damping = wall.tangential_damping = tangential_damping;
    scene.materials = {body, wall};
    const Vec<D> up = Vec<D>::Unit(D - 1), along = Vec<D>::Unit(0);
    scene.particles.add((r + 3.5 * dt * speed) * up, 0.5 * speed * along - speed * up, r, m);
    scene.add_plane(Vec<D>::Zero(), up, Vec<D>::Zero(), 1);
    SolverOptions o;
    o.dt = dt;
    Solver<D, M> solver(scene, M{}, o);
    solver.step();
    const double e0 = solver.energy().total(), k0 = 0.5 * m * 1.25 * speed * speed;
    double worst = 0.0;
    bool touched = false;
    for (long n = 0; n < long(20 * steps); ++n) {
        solver.step();
        worst = std::max(worst, std::abs(solver.energy().total() - e0));
        touched = touched || !solver.contacts().empty();
        if (touched && solver.contacts().empty()) break;
    }
    BOOST_TEST(solver.energy().slip > 0.0);
    BOOST_TEST(solver.energy().rotational > 0.0);
    return worst / k0;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    the_frictional_ledger_balances_to_second_order_in_dt,
    *boost::unit_test::description(
        "an oblique damped impact that sticks, slips and sticks again (hooke + viscous + "
        "linear_history, spin): translational and rotational kinetic, normal and shear strain, "
        "dashpot and slip sum to a constant up to a drift that falls at observed order 2 (band "
        "[1.8, 2.3]) over dt = T_c/50 ... T_c/800, in 3D and 2D; at T_c/800 below 1e-5 of the "
        "incident energy.")) {
    for (int dimension : {3, 2}) {
        std::vector<double> dt, drift;
        for (double steps : {50.0, 100.0, 200.0, 400.0, 800.0}) {
            dt.push_back(1.0 / steps);
            drift.push_back(dimension == 3 ? frictional_ledger_drift<3>(steps)
                                           : frictional_ledger_drift<2>(steps));
        }
        const double order = cases::observed_order(dt, drift);
        BOOST_TEST_MESSAGE(dimension << "D ledger drift " << drift.front() << " ... "
                                     << drift.back() << ", observed order " << order);
        BOOST_TEST(order >= 1.8);
        BOOST_TEST(order <= 2.3);
        BOOST_TEST(drift.back() <= 1e-5);
    }
}

BOOST_AUTO_TEST_CASE(
    the_ledger_books_the_tangential_dashpot_under_slip,
    *boost::unit_test::description(
        "the same impact with the tangential dashpot (xgammat 0.5): the ledger term slip holds "
        "the dashpot's dissipation too, so the total still drifts only at observed order 2 "
        "(band [1.8, 2.3]) over dt = T_c/50 ... T_c/800 in 3D, below 1e-5 at T_c/800.")) {
    std::vector<double> dt, drift;
    for (double steps : {50.0, 100.0, 200.0, 400.0, 800.0}) {
        dt.push_back(1.0 / steps);
        drift.push_back(frictional_ledger_drift<3>(steps, 0.5));
    }
    const double order = cases::observed_order(dt, drift);
    BOOST_TEST_MESSAGE("3D ledger drift with the tangential dashpot "
                       << drift.front() << " ... " << drift.back() << ", observed order " << order);
    BOOST_TEST(order >= 1.8);
    BOOST_TEST(order <= 2.3);
    BOOST_TEST(drift.back() <= 1e-5);
}

BOOST_AUTO_TEST_CASE(
    local_damping_shrinks_each_half_swing_by_its_closed_form,
    *boost::unit_test::description(
        "PFC local damping alpha_l on a sphere oscillating on its static overlap under gravity: "
        "the unbalanced force is (1 - alpha_l) k x while it drives the motion and (1 + alpha_l) "
        "k x while it opposes it, so each half swing's amplitude shrinks by sqrt((1 - alpha_l)/(1 "
        "+ alpha_l)) (energy at the turning points); at dt = T/2000 the lagged sign of v moves "
        "each ratio only near the turning points, where v and the displacement of a step are "
        "small: "
        "O((omega dt)^2) = 1e-5, asserted within 1e-4 (measured 2e-6); the ledger "
        "books the loss as body damping (balance to round-off of m g r).")) {
    const double r = 0.005, m = 1.36e-3, k = 1e5, g = 9.81, alpha = 0.2;
    const double static_overlap = m * g / k, amplitude = 0.5 * static_overlap;
    Scene<3> scene;
    Material body, wall;
    body.normal_stiffness = k;
    scene.materials = {body, wall};
    scene.gravity = Vec<3>(0, 0, -g);
    scene.particles.add(Vec<3>(0, 0, r - static_overlap - amplitude), Vec<3>::Zero(), r, m);
    scene.add_plane(Vec<3>::Zero(), Vec<3>::UnitZ(), Vec<3>::Zero(), 1);
    SolverOptions o;
    o.dt = 2 * M_PI * std::sqrt(m / k) / 2000;
    o.local_damping = alpha;
    Solver<3, ContactModel<normal::Hooke, damping::None>> solver(scene, {}, o);
    solver.step();
    const double e0 = solver.energy().total();
    std::vector<double> extremes;
    double before = 0, now = 0;
    for (int n = 0; n < 8000 && extremes.size() < 5; ++n) {
        solver.step();
        const double x = r - scene.particles.position[0].z() - static_overlap; // deviation
        if (n > 1 && (now - before) * (x - now) < 0.0) extremes.push_back(std::abs(now));
        before = now;
        now = x;
    }
    BOOST_REQUIRE(extremes.size() >= 4u);
    const double ratio = std::sqrt((1 - alpha) / (1 + alpha));
    for (std::size_t i = 1; i < extremes.size(); ++i) {
        BOOST_TEST_MESSAGE("half swing " << i << ": ratio " << extremes[i] / extremes[i - 1]
                                         << " (closed form " << ratio << ")");
        BOOST_TEST(within(extremes[i] / extremes[i - 1], ratio, 1e-4));
    }
    const double oscillation_energy = 0.5 * k * amplitude * amplitude;
    BOOST_TEST(solver.energy().body_damping > 0.5 * oscillation_energy);
    // The ledger's terms are of the size of the potential m g r: its balance to the round-off
    // of 8000 steps of them.
    BOOST_TEST(std::abs(solver.energy().total() - e0) <= 1e-9 * m * g * r);
}
