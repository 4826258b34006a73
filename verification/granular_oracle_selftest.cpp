// Self-tests of the granular oracles (oracles/granular, label unit): each result against a
// check that does not reuse its formula -- conservation laws and Kelvin's impulse-energy
// theorem for the impact map, its continuity and limits, the textbook scalar forms, and GSL ODE
// integrations (gsl_odeiv2, BDF with the analytic Jacobian) of the rigid-body equations with a
// regularised Coulomb law for the incline and the rolling-resistance stop.
//
// Error model, |error| <= rel |expected| + abs_floor throughout:
// - closed forms and conservation laws: rel 1e-13 of the largest term involved (a few dozen
//   floating-point operations on numbers of that size, ~1e-15, with a margin of 100);
// - ODE integrations: Coulomb's law is regularised as F = mu N clamp(u/eps, -1, 1) with the
//   slip speed eps = 1e-9 m/s, exact once |u| >= eps. While rolling the slip settles at
//   |u| = (F/(mu N)) eps <= eps; while the slip grows through (0, eps) at the start the
//   friction is short of its Coulomb value, which leaves a speed error dv = O(eps) and a
//   distance error O(eps t); the spin omega = (v - u)/R then errs by <= (eps + dv)/R.
//   Floors: speed 2 eps, distance 2 eps t_end, spin 3 eps/R. The measured errors scale with eps
//   (checked at eps = 1e-7, 1e-9, 1e-11 with rtol 1e-12), so they are the regularisation's; at
//   eps = 1e-9 they are speed <= 0.7 eps, distance <= 0.7 eps t_end, spin <= 1.4 eps/R (the
//   incline at its no-slip limit, where the slip settles at eps). What the integrator adds
//   (BDF, rtol 1e-12; the motions are polynomials of degree <= 2 in t) is <= 2e-10 relative at
//   eps = 1e-11, hence rel 1e-9.
#define BOOST_TEST_MODULE granular_oracle_selftest
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "oracles/granular/dumbbell_impact.hpp"
#include "oracles/granular/incline_release.hpp"
#include "oracles/granular/inertia_factor.hpp"
#include "oracles/granular/maw_parameters.hpp"
#include "oracles/granular/rigid_impact.hpp"
#include "oracles/granular/rolling_resistance.hpp"

#include <Eigen/Geometry>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace demefg::oracle {
// Boost.Test prints the values of failed comparisons.
std::ostream& operator<<(std::ostream& out, ImpactRegime regime) {
    return out << (regime == ImpactRegime::sliding ? "sliding" : "sticking");
}
std::ostream& operator<<(std::ostream& out, InclineRegime regime) {
    return out << (regime == InclineRegime::sliding ? "sliding" : "rolling");
}
} // namespace demefg::oracle

namespace {

using namespace demefg::oracle;
using demefg::verification::Comparison;
using demefg::verification::rejects;
using demefg::verification::within;
using Vec = Eigen::Vector3d;

constexpr double pi = std::numbers::pi;
constexpr double sphere_kappa = inertia_factor(ParticleShape::solid_sphere);
constexpr double disc_kappa = inertia_factor(ParticleShape::disc);

// Tolerances (see the header comment).
constexpr double closed_form_rel = 1e-13;
constexpr double ode_rel = 1e-9;
constexpr double ode_rtol = 1e-12;        // gsl_odeiv2 relative tolerance
constexpr double ode_atol = 1e-14;        // gsl_odeiv2 absolute tolerance [state units]
constexpr double coulomb_slip_eps = 1e-9; // regularisation slip speed [m/s]
constexpr int random_impacts = 2000;      // per sweep

// A glass bead of the thesis drop test (§4.2.2): r = 5 mm, 2600 kg/m^3.
constexpr double bead_radius = 5e-3;                                                        // [m]
const double bead_mass = 2600.0 * 4.0 / 3.0 * pi * bead_radius * bead_radius * bead_radius; // [kg]
constexpr double gravity = 9.81; // [m/s^2]

std::string at(const char* name, double value) {
    std::ostringstream s;
    s << name << " = " << value;
    return s.str();
}

// ---- impacts --------------------------------------------------------------------------------

/// A bead in the x-z plane above the wall z = 0: centre velocity (vx, 0, vz), spin omega_y.
ImpactParticle planar_bead(double kappa, double vx, double vz, double omega_y) {
    ImpactParticle p;
    p.mass = bead_mass;
    p.radius = bead_radius;
    p.inertia_factor = kappa;
    p.velocity = Vec(vx, 0.0, vz);
    p.spin = Vec(0.0, omega_y, 0.0);
    return p;
}

const Vec wall_up(0.0, 0.0, 1.0);

double moment_of_inertia(const ImpactParticle& p) {
    return p.inertia_factor * p.mass * p.radius * p.radius;
}

double kinetic_energy(const ImpactParticle& p, const Vec& v, const Vec& w) {
    return 0.5 * p.mass * v.squaredNorm() + 0.5 * moment_of_inertia(p) * w.squaredNorm();
}

/// Velocity of the material point at `offset` from the centre.
Vec point_velocity(const Vec& v, const Vec& w, const Vec& offset) {
    return v + w.cross(offset);
}

/// Speed scale |v| + R |omega| of a body, for round-off floors.
double speed_scale(const ImpactParticle& p) {
    return p.velocity.norm() + p.radius * p.spin.norm();
}

class RandomImpacts {
  public:
    explicit RandomImpacts(unsigned seed) : engine_(seed) {}

    double uniform(double lo, double hi) {
        return std::uniform_real_distribution<>(lo, hi)(engine_);
    }

    Vec unit_vector() {
        std::normal_distribution<> normal;
        Vec v(normal(engine_), normal(engine_), normal(engine_));
        return v.normalized();
    }

    /// A body with random size, inertia factor, velocity and spin (any direction).
    ImpactParticle particle() {
        ImpactParticle p;
        p.radius = uniform(1e-3, 2e-2);
        p.inertia_factor = uniform(0.2, 1.0);
        p.mass = 2600.0 * 4.0 / 3.0 * pi * std::pow(p.radius, 3) * uniform(0.5, 2.0);
        p.velocity = uniform(0.0, 3.0) * unit_vector();
        p.spin = uniform(0.0, 3.0) / p.radius * unit_vector();
        return p;
    }

    /// A law with mu spread so that both regimes occur.
    ImpactLaw law() {
        ImpactLaw law;
        law.restitution = uniform(0.0, 1.0);
        law.friction = std::pow(10.0, uniform(-2.0, 0.5));
        return law;
    }

  private:
    std::mt19937_64 engine_;
};

/// Makes `p` approach a wall with normal n at normal speed in [0.1, 3] m/s.
void approach_wall(ImpactParticle& p, const Vec& n, RandomImpacts& random) {
    const double vn = random.uniform(0.1, 3.0);
    p.velocity = p.velocity - p.velocity.dot(n) * n - vn * n;
}

// ---- ODE integration ------------------------------------------------------------------------

/// Owner of a gsl_odeiv2 driver (BDF, analytic Jacobian); every call's status is checked and a
/// failure throws naming the GSL function.
class OdeDriver {
  public:
    OdeDriver(gsl_odeiv2_system* system, double initial_step) {
        gsl_set_error_handler_off();
        driver_ = gsl_odeiv2_driver_alloc_y_new(system, gsl_odeiv2_step_msbdf, initial_step,
                                                ode_atol, ode_rtol);
        if (driver_ == nullptr) throw std::runtime_error("gsl_odeiv2_driver_alloc_y_new failed");
    }
    ~OdeDriver() { gsl_odeiv2_driver_free(driver_); }
    OdeDriver(const OdeDriver&) = delete;
    OdeDriver& operator=(const OdeDriver&) = delete;

    /// Integrates y from t to t_end (t becomes t_end).
    void advance(double& t, double t_end, double* y) {
        check("gsl_odeiv2_driver_apply", gsl_odeiv2_driver_apply(driver_, &t, t_end, y), t);
    }
    /// Forgets the step history, for a restart from a state that was not the last one.
    void reset() { check("gsl_odeiv2_driver_reset", gsl_odeiv2_driver_reset(driver_), 0.0); }

  private:
    static void check(const char* function, int status, double t) {
        if (status != GSL_SUCCESS) {
            throw std::runtime_error(std::string(function) + ": " + gsl_strerror(status) +
                                     " at t = " + std::to_string(t));
        }
    }
    gsl_odeiv2_driver* driver_ = nullptr;
};

/// Coulomb's law regularised below the slip speed eps: F/(mu N) = clamp(u/eps, -1, 1), and its
/// derivative with respect to u.
double coulomb_ratio(double slip) {
    return std::clamp(slip / coulomb_slip_eps, -1.0, 1.0);
}
double coulomb_ratio_slope(double slip) {
    return std::abs(slip) < coulomb_slip_eps ? 1.0 / coulomb_slip_eps : 0.0;
}

// A body on a plane: state y = (x, v, omega), slip u = v - R omega. The plane pushes with N per
// unit mass `normal_acceleration`, gravity drives it with `drive_acceleration` along +x, friction
// F = -mu N coulomb_ratio(u) acts at the contact point a distance R below the centre, and a
// constant torque per unit mass `torque_per_mass` opposes the spin:
//   dv/dt = drive - mu N coulomb_ratio(u),
//   I/m domega/dt = R mu N coulomb_ratio(u) - torque_per_mass.
struct PlaneBody {
    double inertia_factor;
    double radius;
    double friction;
    double normal_acceleration; // N/m [m/s^2]
    double drive_acceleration;  // [m/s^2]
    double torque_per_mass;     // M/m [m^2/s^2]
};

int plane_body_rhs(double, const double y[], double dydt[], void* params) {
    const auto& b = *static_cast<const PlaneBody*>(params);
    const double friction_per_mass =
        b.friction * b.normal_acceleration * coulomb_ratio(y[1] - b.radius * y[2]);
    const double inertia_per_mass = b.inertia_factor * b.radius * b.radius;
    dydt[0] = y[1];
    dydt[1] = b.drive_acceleration - friction_per_mass;
    dydt[2] = (b.radius * friction_per_mass - b.torque_per_mass) / inertia_per_mass;
    return GSL_SUCCESS;
}

int plane_body_jacobian(double, const double y[], double* dfdy, double dfdt[], void* params) {
    const auto& b = *static_cast<const PlaneBody*>(params);
    const double c =
        b.friction * b.normal_acceleration * coulomb_ratio_slope(y[1] - b.radius * y[2]);
    const double inertia_per_mass = b.inertia_factor * b.radius * b.radius;
    // Row-major d(dx/dt, dv/dt, domega/dt)/d(x, v, omega), with du/dv = 1 and du/domega = -R.
    const double rows[3][3] = {
        {0.0, 1.0, 0.0},
        {0.0, -c, c * b.radius},
        {0.0, b.radius * c / inertia_per_mass, -b.radius * b.radius * c / inertia_per_mass}};
    std::copy(&rows[0][0], &rows[0][0] + 9, dfdy);
    std::fill(dfdt, dfdt + 3, 0.0);
    return GSL_SUCCESS;
}

constexpr double ode_initial_step = 1e-13; // [s], below the slip relaxation time

/// Compares the closed-form incline state with the integrated one at a few times.
void check_incline_against_ode(const InclineRelease& release) {
    PlaneBody body{release.inertia_factor,
                   release.radius,
                   release.friction,
                   release.gravity * std::cos(release.incline_angle),
                   release.gravity * std::sin(release.incline_angle),
                   0.0};
    gsl_odeiv2_system system{plane_body_rhs, plane_body_jacobian, 3, &body};
    OdeDriver driver(&system, ode_initial_step);
    double t = 0.0;
    std::array<double, 3> y{0.0, 0.0, 0.0};
    constexpr std::array<double, 4> output_times = {0.05, 0.2, 0.5, 1.0}; // [s]
    Comparison distance("incline distance", ode_rel, 2.0 * coulomb_slip_eps * output_times.back());
    Comparison velocity("incline velocity", ode_rel, 2.0 * coulomb_slip_eps);
    Comparison spin("incline spin", ode_rel, 3.0 * coulomb_slip_eps / release.radius);
    for (const double t_out : output_times) {
        driver.advance(t, t_out, y.data());
        const InclineState exact = incline_state(release, t_out);
        const std::string where = at("t", t_out);
        distance.check(y[0], exact.distance, where);
        velocity.check(y[1], exact.velocity, where);
        spin.check(y[2], exact.spin, where);
        BOOST_TEST(std::abs((y[1] - release.radius * y[2]) - exact.slip) <=
                       ode_rel * exact.velocity + 2.0 * coulomb_slip_eps,
                   "slip at " << where);
    }
}

InclineRelease bead_on_incline(double kappa, double angle, double friction) {
    InclineRelease r;
    r.inertia_factor = kappa;
    r.radius = bead_radius;
    r.incline_angle = angle;
    r.friction = friction;
    r.gravity = gravity;
    return r;
}

/// The rolling-resistance run integrated to the end of the plastic phase (omega = 0), located
/// by bisection on the step where omega changes sign: returns (t_stop, x_stop) and checks the
/// closed-form state on the way.
std::array<double, 2> integrate_rolling_to_rest(const RollingResistanceRun& run) {
    PlaneBody body{
        run.inertia_factor, run.radius, run.friction,
        run.gravity,        0.0,        run.rolling_friction * run.rolling_radius * run.gravity};
    gsl_odeiv2_system system{plane_body_rhs, plane_body_jacobian, 3, &body};
    OdeDriver driver(&system, ode_initial_step);
    constexpr double output_step = 0.01; // [s]
    Comparison velocity("rolling velocity", ode_rel, 2.0 * coulomb_slip_eps);
    Comparison spin("rolling spin", ode_rel, 3.0 * coulomb_slip_eps / run.radius);
    double t = 0.0;
    std::array<double, 3> y{0.0, run.initial_speed, run.initial_speed / run.radius};
    constexpr double give_up_time = 100.0; // [s]
    while (t < give_up_time) {
        const double t_before = t;
        const std::array<double, 3> y_before = y;
        driver.advance(t, t + output_step, y.data());
        if (y[2] > 0.0) {
            const RollingState exact = rolling_resistance_state(run, t);
            velocity.check(y[1], exact.velocity, at("t", t));
            spin.check(y[2], exact.spin, at("t", t));
            continue;
        }
        double lo = t_before, hi = t;
        std::array<double, 3> y_lo = y_before;
        while (hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi) {
            const double mid = 0.5 * (lo + hi);
            std::array<double, 3> y_mid = y_lo;
            double t_mid = lo;
            driver.reset();
            driver.advance(t_mid, mid, y_mid.data());
            if (y_mid[2] > 0.0) {
                lo = mid;
                y_lo = y_mid;
            } else {
                hi = mid;
            }
        }
        return {lo, y_lo[0]};
    }
    throw std::runtime_error("the spin did not reach zero within " + std::to_string(give_up_time) +
                             " s");
}

RollingResistanceRun bead_rolling(double kappa, double rolling_radius, double mu_r) {
    RollingResistanceRun run;
    run.inertia_factor = kappa;
    run.radius = bead_radius;
    run.rolling_radius = rolling_radius;
    run.rolling_friction = mu_r;
    run.friction = 0.5;
    run.initial_speed = 0.3;
    run.gravity = gravity;
    return run;
}

} // namespace

// =============================================================================================
BOOST_AUTO_TEST_SUITE(rigid_impact)

BOOST_AUTO_TEST_CASE(
    wall_sliding_gives_the_scalar_coulomb_changes,
    *boost::unit_test::description(
        "sliding throughout, a sphere (disc) on a wall changes v_x by -mu(1+e)v_n and omega_y by "
        "+(5/2) (2) mu(1+e)v_n/R against the slip, v_z' = -e v_z, and the centre's tangential "
        "restitution is 1 - mu(1+e)/tan(theta) without spin (Chung & Ooi test 4).")) {
    const double e = 0.8, mu = 0.1, vn = 1.2;
    for (const double kappa : {sphere_kappa, disc_kappa}) {
        for (const double direction : {1.0, -1.0}) {
            const double vx = direction * 2.0, omega = direction * 30.0; // u = vx - R omega
            const ImpactParticle p = planar_bead(kappa, vx, -vn, omega);
            const WallImpact r = wall_impact(p, wall_up, {e, mu});
            BOOST_TEST(r.regime == ImpactRegime::sliding);
            const double dv = mu * (1.0 + e) * vn, floor = closed_form_rel * speed_scale(p);
            BOOST_TEST(within(r.velocity.x(), vx - direction * dv, closed_form_rel, floor));
            BOOST_TEST(within(r.spin.y(), omega + direction * dv / (kappa * bead_radius),
                              closed_form_rel, floor / bead_radius));
            BOOST_TEST(within(r.velocity.z(), e * vn, closed_form_rel, floor));
            BOOST_TEST(std::abs(r.velocity.y()) <= floor);
            BOOST_TEST(std::abs(r.spin.x()) + std::abs(r.spin.z()) <= floor / bead_radius);
        }
        const double theta = 70.0 * pi / 180.0; // far in the sliding range tan > 3.5 mu (1+e)
        const ImpactParticle p =
            planar_bead(kappa, 3.0 * std::sin(theta), -3.0 * std::cos(theta), 0.0);
        const WallImpact r = wall_impact(p, wall_up, {e, mu});
        BOOST_REQUIRE(r.centre_tangential_restitution.has_value());
        BOOST_TEST(within(*r.centre_tangential_restitution, 1.0 - mu * (1.0 + e) / std::tan(theta),
                          closed_form_rel));
        BOOST_TEST(within(r.incident_angle, theta, closed_form_rel));
    }
}

BOOST_AUTO_TEST_CASE(
    wall_sticking_rolls_at_separation,
    *boost::unit_test::description(
        "when the slip halts, a sphere leaves with v_x' = (5/7) v_x + (2/7) R omega_y and a disc "
        "with (2/3) v_x + (1/3) R omega_y, rolling (omega_y' = v_x'/R), v_z' = -e v_z; a "
        "non-spinning sphere keeps e_t = 5/7 of its tangential velocity.")) {
    const double e = 0.5, mu = 0.4, vn = 0.2, R = bead_radius;
    const std::array<std::array<double, 2>, 2> weights = {
        {{5.0 / 7.0, 2.0 / 7.0}, {2.0 / 3.0, 1.0 / 3.0}}};
    for (int shape = 0; shape < 2; ++shape) {
        const double kappa = shape == 0 ? sphere_kappa : disc_kappa;
        for (const double omega : {-20.0, 0.0, 15.0}) {
            const double vx = 0.1;
            const ImpactParticle p = planar_bead(kappa, vx, -vn, omega);
            const WallImpact r = wall_impact(p, wall_up, {e, mu});
            const std::string where = at("omega_y", omega);
            BOOST_TEST(r.regime == ImpactRegime::sticking, where);
            const double expected = weights[shape][0] * vx + weights[shape][1] * R * omega;
            const double floor = closed_form_rel * speed_scale(p);
            BOOST_TEST(within(r.velocity.x(), expected, closed_form_rel, floor), where);
            BOOST_TEST(within(r.spin.y() * R, expected, closed_form_rel, floor), where);
            BOOST_TEST(within(r.velocity.z(), e * vn, closed_form_rel, floor), where);
            if (omega == 0.0 && shape == 0) {
                BOOST_REQUIRE(r.centre_tangential_restitution.has_value());
                BOOST_TEST(within(*r.centre_tangential_restitution, 5.0 / 7.0, closed_form_rel));
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(
    wall_impact_conserves_angular_momentum_about_the_contact_point,
    *boost::unit_test::description(
        "every impulse acts at the contact point, so I omega + m R n x v is conserved in both "
        "regimes, for random 3D impacts (any normal, spin, e, mu, kappa); sticking impacts leave "
        "no slip.")) {
    RandomImpacts random(20110643);
    int sliding = 0, sticking = 0;
    for (int i = 0; i < random_impacts; ++i) {
        const Vec n = random.unit_vector();
        ImpactParticle p = random.particle();
        approach_wall(p, n, random);
        const ImpactLaw law = random.law();
        const WallImpact r = wall_impact(p, n, law);
        const double I = moment_of_inertia(p);
        const Vec before = I * p.spin + p.mass * p.radius * n.cross(p.velocity);
        const Vec after = I * r.spin + p.mass * p.radius * n.cross(r.velocity);
        const double scale = I * p.spin.norm() + p.mass * p.radius * p.velocity.norm();
        BOOST_TEST((after - before).norm() <= closed_form_rel * scale, "impact " << i);
        if (r.regime == ImpactRegime::sticking) {
            ++sticking;
            const Vec g = point_velocity(r.velocity, r.spin, -p.radius * n);
            BOOST_TEST((g - g.dot(n) * n).norm() <= closed_form_rel * speed_scale(p),
                       "impact " << i);
        } else {
            ++sliding;
        }
    }
    BOOST_TEST_MESSAGE("sliding " << sliding << ", sticking " << sticking);
    BOOST_TEST(sliding > random_impacts / 10);
    BOOST_TEST(sticking > random_impacts / 10);
}

BOOST_AUTO_TEST_CASE(
    pair_impact_conserves_linear_and_angular_momentum,
    *boost::unit_test::description(
        "two bodies of unequal mass, radius and inertia conserve m1 v1 + m2 v2 and the angular "
        "momentum about a fixed point, in both regimes, for random 3D impacts.")) {
    RandomImpacts random(6430656);
    int sliding = 0, sticking = 0;
    for (int i = 0; i < random_impacts; ++i) {
        const Vec n = random.unit_vector();
        ImpactParticle a = random.particle(), b = random.particle();
        const double vn = random.uniform(0.1, 3.0);
        const double closing = (a.velocity - b.velocity).dot(n);
        a.velocity -= (closing + vn) * n; // relative normal velocity -vn
        const ImpactLaw law = random.law();
        const PairImpact r = pair_impact(a, b, n, law);
        (r.regime == ImpactRegime::sliding ? sliding : sticking) += 1;
        const Vec p_before = a.mass * a.velocity + b.mass * b.velocity;
        const Vec p_after = a.mass * r.first_velocity + b.mass * r.second_velocity;
        const double p_scale = a.mass * a.velocity.norm() + b.mass * b.velocity.norm();
        BOOST_TEST((p_after - p_before).norm() <= closed_form_rel * p_scale, "impact " << i);
        // Second centre at the origin, first at (R1 + R2) n.
        const Vec c1 = (a.radius + b.radius) * n;
        const double Ia = moment_of_inertia(a), Ib = moment_of_inertia(b);
        const Vec L_before = Ia * a.spin + a.mass * c1.cross(a.velocity) + Ib * b.spin;
        const Vec L_after =
            Ia * r.first_spin + a.mass * c1.cross(r.first_velocity) + Ib * r.second_spin;
        const double L_scale = Ia * a.spin.norm() + Ib * b.spin.norm() + c1.norm() * p_scale;
        BOOST_TEST((L_after - L_before).norm() <= closed_form_rel * L_scale, "impact " << i);
    }
    BOOST_TEST_MESSAGE("sliding " << sliding << ", sticking " << sticking);
    BOOST_TEST(sliding > random_impacts / 10);
    BOOST_TEST(sticking > random_impacts / 10);
}

BOOST_AUTO_TEST_CASE(
    kinetic_energy_never_increases_and_equals_the_impulse_work,
    *boost::unit_test::description(
        "for e <= 1 and mu >= 0 the kinetic energy never increases, and its change equals "
        "Kelvin's impulse work J.(g + g')/2 of the contact impulse on the contact-point "
        "velocities; with e = 1 and mu = 0 it is conserved.")) {
    RandomImpacts random(1976101);
    Comparison conserved("elastic frictionless energy", closed_form_rel, 0.0);
    for (int i = 0; i < random_impacts; ++i) {
        const Vec n = random.unit_vector();
        ImpactParticle a = random.particle(), b = random.particle();
        const double vn = random.uniform(0.1, 3.0);
        a.velocity -= ((a.velocity - b.velocity).dot(n) + vn) * n;
        ImpactLaw law = random.law();
        if (i % 10 == 0) law = {1.0, 0.0};
        const PairImpact r = pair_impact(a, b, n, law);
        const double before =
            kinetic_energy(a, a.velocity, a.spin) + kinetic_energy(b, b.velocity, b.spin);
        const double after = kinetic_energy(a, r.first_velocity, r.first_spin) +
                             kinetic_energy(b, r.second_velocity, r.second_spin);
        BOOST_TEST(after <= before * (1.0 + closed_form_rel), "impact " << i);
        const Vec g = point_velocity(a.velocity, a.spin, -a.radius * n) -
                      point_velocity(b.velocity, b.spin, b.radius * n);
        const Vec g_after = point_velocity(r.first_velocity, r.first_spin, -a.radius * n) -
                            point_velocity(r.second_velocity, r.second_spin, b.radius * n);
        const Vec impulse = r.normal_impulse * n + r.tangential_impulse;
        const double work = 0.5 * impulse.dot(g + g_after);
        BOOST_TEST(std::abs((after - before) - work) <= closed_form_rel * before, "impact " << i);
        if (law.restitution == 1.0 && law.friction == 0.0)
            conserved.check(after, before, at("impact", i));
    }
}

BOOST_AUTO_TEST_CASE(
    impact_map_is_continuous_across_the_regime_boundary,
    *boost::unit_test::description(
        "where the slip ends exactly at separation (Psi_1 = Psi_c) the sliding and the sticking "
        "formulas give the same velocities and spins to round-off, for a sphere and a disc on a "
        "wall and two unequal spheres; just inside and outside the boundary the map differs by "
        "no more than the offset.")) {
    const double e = 0.7, mu = 0.3, vn = 1.5, omega = 40.0;
    for (const double kappa : {sphere_kappa, disc_kappa}) {
        const double u = wall_slip_mobility_ratio(kappa) * mu * (1.0 + e) * vn; // boundary slip
        const ImpactParticle p = planar_bead(kappa, u + bead_radius * omega, -vn, omega);
        const WallImpact slide = wall_impact_in_regime(p, wall_up, {e, mu}, ImpactRegime::sliding);
        const WallImpact stick = wall_impact_in_regime(p, wall_up, {e, mu}, ImpactRegime::sticking);
        const double floor = closed_form_rel * speed_scale(p);
        BOOST_TEST((slide.velocity - stick.velocity).norm() <= floor);
        BOOST_TEST((slide.spin - stick.spin).norm() * bead_radius <= floor);
        BOOST_TEST(std::abs(slide.measures.rebound_slip) <= floor);
        BOOST_REQUIRE(slide.measures.incidence.has_value());
        BOOST_TEST(
            within(*slide.measures.incidence, slide.measures.critical_incidence, closed_form_rel));
        constexpr double offset = 1e-9;
        const WallImpact inside =
            wall_impact(planar_bead(kappa, (1.0 - offset) * u + bead_radius * omega, -vn, omega),
                        wall_up, {e, mu});
        const WallImpact outside =
            wall_impact(planar_bead(kappa, (1.0 + offset) * u + bead_radius * omega, -vn, omega),
                        wall_up, {e, mu});
        BOOST_TEST(inside.regime == ImpactRegime::sticking);
        BOOST_TEST(outside.regime == ImpactRegime::sliding);
        BOOST_TEST((inside.velocity - outside.velocity).norm() <= 4.0 * offset * u + floor);
    }
    ImpactParticle a = planar_bead(sphere_kappa, 0.0, 0.0, omega);
    ImpactParticle b = a;
    b.radius = 3.0 * bead_radius;
    b.mass = 27.0 * bead_mass;
    b.spin = Vec(0.0, -10.0, 0.0);
    const double lambda = pair_slip_mobility_ratio(a, b);
    const double u = lambda * mu * (1.0 + e) * vn;
    // n = +z from b to a; slip u = v1x - v2x - R1 omega1y - R2 omega2y, here with v2 = 0.
    a.velocity = Vec(u + a.radius * a.spin.y() + b.radius * b.spin.y(), 0.0, -vn);
    const PairImpact slide = pair_impact_in_regime(a, b, wall_up, {e, mu}, ImpactRegime::sliding);
    const PairImpact stick = pair_impact_in_regime(a, b, wall_up, {e, mu}, ImpactRegime::sticking);
    const double floor = closed_form_rel * (speed_scale(a) + speed_scale(b));
    BOOST_TEST((slide.first_velocity - stick.first_velocity).norm() <= floor);
    BOOST_TEST((slide.second_velocity - stick.second_velocity).norm() <= floor);
    BOOST_TEST((slide.first_spin - stick.first_spin).norm() * a.radius <= floor);
    BOOST_TEST((slide.second_spin - stick.second_spin).norm() * b.radius <= floor);
}

BOOST_AUTO_TEST_CASE(
    regime_boundary_is_at_twice_the_slip_mobility_ratio,
    *boost::unit_test::description(
        "the slip survives the impact iff Psi_1 = 2|u|/(mu(1+e)v_n) > Psi_c = 2 m*/m_t*: 7 for a "
        "solid sphere on a wall (tan(theta_c) = (7/2) mu (1+e) without spin), 6 for a disc, 7 for "
        "any two solid spheres; Maw et al.'s chi is 1.2558 for a disc at nu = 0.28 and their rigid "
        "boundary 4 chi is Psi_c in their variables.")) {
    BOOST_TEST(within(wall_slip_mobility_ratio(sphere_kappa), 3.5, closed_form_rel));
    BOOST_TEST(within(wall_slip_mobility_ratio(disc_kappa), 3.0, closed_form_rel));
    const double e = 0.9, mu = 0.092; // Chung & Ooi test 4: alumina, mu = 0.092
    const double theta_c = std::atan(3.5 * mu * (1.0 + e));
    for (const double side : {-1.0, 1.0}) {
        const double theta = theta_c * (1.0 + side * 1e-9);
        const WallImpact r = wall_impact(
            planar_bead(sphere_kappa, 3.9 * std::sin(theta), -3.9 * std::cos(theta), 0.0), wall_up,
            {e, mu});
        BOOST_TEST((r.regime == (side > 0 ? ImpactRegime::sliding : ImpactRegime::sticking)),
                   at("theta / theta_c - 1", side * 1e-9));
        BOOST_TEST(within(r.measures.critical_incidence, 7.0, closed_form_rel));
    }
    // Two solid spheres of different sizes and densities: lambda = 1 + 1/kappa whatever m, R.
    ImpactParticle a = planar_bead(sphere_kappa, 0.0, -1.0, 0.0);
    ImpactParticle b = a;
    b.radius = 2.5 * bead_radius;
    b.mass = 4.0 * bead_mass;
    b.velocity = Vec::Zero();
    BOOST_TEST(within(pair_slip_mobility_ratio(a, b), 3.5, closed_form_rel));
    const double u_c = 3.5 * mu * (1.0 + e) * 1.0;
    for (const double side : {-1.0, 1.0}) {
        a.velocity.x() = u_c * (1.0 + side * 1e-9);
        const PairImpact r = pair_impact(a, b, wall_up, {e, mu});
        BOOST_TEST((r.regime == (side > 0 ? ImpactRegime::sliding : ImpactRegime::sticking)));
    }
    // A sphere against a disc-like body: lambda = 1 + m*(1/(k1 m1) + 1/(k2 m2)).
    b.inertia_factor = disc_kappa;
    const double m_star = a.mass * b.mass / (a.mass + b.mass);
    BOOST_TEST(within(pair_slip_mobility_ratio(a, b),
                      1.0 + m_star * (1.0 / (sphere_kappa * a.mass) + 1.0 / (disc_kappa * b.mass)),
                      closed_form_rel));
    BOOST_TEST(std::abs(maw_body_parameter(disc_kappa, 0.28) - 1.2558) <= 5e-5);
    for (const double nu : {0.0, 0.28, 0.5}) {
        BOOST_TEST(
            within(maw_incidence_parameter(2.0 * wall_slip_mobility_ratio(sphere_kappa), 1.0, nu),
                   4.0 * maw_body_parameter(sphere_kappa, nu), closed_form_rel));
    }
}

BOOST_AUTO_TEST_CASE(
    frictionless_impact_leaves_tangential_velocity_and_spin_unchanged,
    *boost::unit_test::description(
        "with mu = 0 the tangential centre velocity and the spin come out unchanged and the "
        "normal velocity reverses by e, for random wall and pair impacts.")) {
    RandomImpacts random(0);
    for (int i = 0; i < random_impacts / 4; ++i) {
        const Vec n = random.unit_vector();
        ImpactParticle p = random.particle();
        approach_wall(p, n, random);
        const double e = random.uniform(0.0, 1.0);
        const WallImpact r = wall_impact(p, n, {e, 0.0});
        const double floor = closed_form_rel * speed_scale(p);
        const Vec vt = p.velocity - p.velocity.dot(n) * n;
        BOOST_TEST((r.velocity - r.velocity.dot(n) * n - vt).norm() <= floor, "impact " << i);
        BOOST_TEST((r.spin - p.spin).norm() * p.radius <= floor, "impact " << i);
        BOOST_TEST(within(r.velocity.dot(n), -e * p.velocity.dot(n), closed_form_rel, floor));
        BOOST_TEST(!r.measures.incidence.has_value());
        ImpactParticle q = random.particle();
        q.velocity = p.velocity + random.uniform(0.1, 1.0) * n; // (v1 - v2).n < 0: approaching
        const PairImpact pr = pair_impact(p, q, n, {e, 0.0});
        const double pair_floor = closed_form_rel * (speed_scale(p) + speed_scale(q));
        BOOST_TEST((pr.first_spin - p.spin).norm() * p.radius <= pair_floor, "impact " << i);
        BOOST_TEST((pr.second_spin - q.spin).norm() * q.radius <= pair_floor, "impact " << i);
    }
}

BOOST_AUTO_TEST_CASE(
    unbounded_friction_always_sticks,
    *boost::unit_test::description(
        "as mu grows without bound every impact sticks and leaves the contact points without "
        "slip (mu = 1e12, random wall and pair impacts).")) {
    RandomImpacts random(77);
    for (int i = 0; i < random_impacts / 4; ++i) {
        const Vec n = random.unit_vector();
        ImpactParticle p = random.particle();
        approach_wall(p, n, random);
        const WallImpact r = wall_impact(p, n, {random.uniform(0.0, 1.0), 1e12});
        BOOST_TEST(r.regime == ImpactRegime::sticking);
        const Vec g = point_velocity(r.velocity, r.spin, -p.radius * n);
        BOOST_TEST((g - g.dot(n) * n).norm() <= closed_form_rel * speed_scale(p), "impact " << i);
        BOOST_REQUIRE(r.measures.rebound.has_value());
        BOOST_TEST(std::abs(*r.measures.rebound) <= closed_form_rel);
    }
}

BOOST_AUTO_TEST_CASE(
    contact_measures_follow_from_the_rebound_velocities,
    *boost::unit_test::description(
        "Psi_2 = Psi_1 - Psi_c and beta = -1 + Psi_c/Psi_1 when sliding, Psi_2 = beta = 0 when "
        "sticking, and the local angles are atan(|u|/v_n), atan(u'/(e v_n)) (Chung & Ooi tests "
        "6 and 8 measures).")) {
    const double e = 0.5, mu = 0.4, vn = 0.2; // Chung & Ooi test 6: e = 0.5, mu = 0.4, 0.2 m/s
    for (const double tan_theta : {0.5, 1.5, 4.0, 8.0}) {
        const double omega = -tan_theta * vn / bead_radius; // pure spin: u = -R omega
        const WallImpact r =
            wall_impact(planar_bead(sphere_kappa, 0.0, -vn, omega), wall_up, {e, mu});
        const ImpactMeasures& m = r.measures;
        const std::string where = at("tan(theta)", tan_theta);
        BOOST_REQUIRE(m.incidence.has_value());
        BOOST_REQUIRE(m.rebound.has_value());
        BOOST_REQUIRE(m.contact_tangential_restitution.has_value());
        BOOST_TEST(within(*m.incidence, 2.0 * tan_theta / (mu * (1.0 + e)), closed_form_rel),
                   where);
        BOOST_TEST(within(m.local_incident_angle, std::atan(tan_theta), closed_form_rel), where);
        const bool slides = tan_theta > 3.5 * mu * (1.0 + e);
        BOOST_TEST((r.regime == (slides ? ImpactRegime::sliding : ImpactRegime::sticking)), where);
        const double psi2 = slides ? *m.incidence - 7.0 : 0.0;
        const double beta = slides ? -1.0 + 7.0 / *m.incidence : 0.0;
        BOOST_TEST(within(*m.rebound, psi2, closed_form_rel, closed_form_rel), where);
        BOOST_TEST(
            within(*m.contact_tangential_restitution, beta, closed_form_rel, closed_form_rel),
            where);
        BOOST_TEST(within(m.local_rebound_angle, std::atan2(m.rebound_slip, e * vn),
                          closed_form_rel, closed_form_rel),
                   where);
        BOOST_TEST(!r.centre_tangential_restitution.has_value());
    }
}

BOOST_AUTO_TEST_CASE(
    identical_spheres_spinning_in_opposite_senses_exchange_no_tangential_impulse,
    *boost::unit_test::description(
        "Chung & Ooi test 7 set-up: two identical spheres approaching head on with opposite spins "
        "have contact points moving together, so spins and tangential velocities are unchanged "
        "and the normal velocities reverse by e.")) {
    const double e = 0.5, mu = 0.4;
    for (const double omega : {0.5, 5.0, 25.0}) {
        ImpactParticle a = planar_bead(sphere_kappa, 0.0, -0.2, omega);
        ImpactParticle b = planar_bead(sphere_kappa, 0.0, 0.2, -omega);
        const PairImpact r = pair_impact(a, b, wall_up, {e, mu}); // a above b
        const double floor = closed_form_rel * speed_scale(a);
        BOOST_TEST(r.tangential_impulse.norm() <= closed_form_rel * r.normal_impulse);
        BOOST_TEST((r.first_spin - a.spin).norm() * bead_radius <= floor);
        BOOST_TEST((r.second_spin - b.spin).norm() * bead_radius <= floor);
        BOOST_TEST(within(r.first_velocity.z(), 0.2 * e, closed_form_rel, floor));
        BOOST_TEST(within(r.second_velocity.z(), -0.2 * e, closed_form_rel, floor));
        BOOST_TEST(std::abs(r.first_velocity.x()) + std::abs(r.second_velocity.x()) <= floor);
    }
}

BOOST_AUTO_TEST_SUITE_END()

// =============================================================================================
BOOST_AUTO_TEST_SUITE(incline)

BOOST_AUTO_TEST_CASE(
    rolling_release_matches_the_integrated_rigid_body_equations,
    *boost::unit_test::description(
        "below the no-slip limit a released sphere (disc) rolls with a = (5/7) g sin(theta) "
        "((2/3) g sin(theta)): position, velocity and spin agree with a GSL BDF integration of "
        "m dv/dt = m g sin - F, I domega/dt = R F with regularised Coulomb friction.")) {
    const InclineRelease sphere = bead_on_incline(sphere_kappa, 20.0 * pi / 180.0, 0.3);
    BOOST_TEST(incline_motion(sphere).regime == InclineRegime::rolling);
    BOOST_TEST(within(incline_motion(sphere).acceleration,
                      5.0 / 7.0 * gravity * std::sin(sphere.incline_angle), closed_form_rel));
    check_incline_against_ode(sphere);
    const InclineRelease disc = bead_on_incline(disc_kappa, 25.0 * pi / 180.0, 0.2);
    BOOST_TEST(incline_motion(disc).regime == InclineRegime::rolling);
    BOOST_TEST(within(incline_motion(disc).acceleration,
                      2.0 / 3.0 * gravity * std::sin(disc.incline_angle), closed_form_rel));
    check_incline_against_ode(disc);
}

BOOST_AUTO_TEST_CASE(
    sliding_release_matches_the_integrated_rigid_body_equations,
    *boost::unit_test::description(
        "beyond the no-slip limit the body slides with a = g (sin - mu cos) and spins up at "
        "mu g cos(theta) m R / I, in agreement with the GSL integration; the slip grows.")) {
    for (const auto& release : {bead_on_incline(sphere_kappa, 60.0 * pi / 180.0, 0.2),
                                bead_on_incline(disc_kappa, 50.0 * pi / 180.0, 0.3)}) {
        const InclineMotion motion = incline_motion(release);
        BOOST_TEST(motion.regime == InclineRegime::sliding);
        BOOST_TEST(incline_state(release, 0.5).slip > 0.0);
        check_incline_against_ode(release);
    }
}

BOOST_AUTO_TEST_CASE(
    no_slip_limit_is_where_the_friction_demand_reaches_mu,
    *boost::unit_test::description(
        "the body rolls iff tan(theta) <= (7/2) mu (sphere) or 3 mu (disc); at that angle the "
        "rolling and sliding accelerations coincide, the rolling friction demand equals mu, and "
        "the GSL integration agrees with the oracle there too.")) {
    const double mu = 0.25;
    for (const double kappa : {sphere_kappa, disc_kappa}) {
        const double tan_limit = kappa == sphere_kappa ? 3.5 * mu : 3.0 * mu;
        const double theta_c = incline_rolling_limit_angle(kappa, mu);
        BOOST_TEST(within(std::tan(theta_c), tan_limit, closed_form_rel));
        const InclineMotion below =
            incline_motion(bead_on_incline(kappa, theta_c * (1.0 - 1e-9), mu));
        const InclineMotion above =
            incline_motion(bead_on_incline(kappa, theta_c * (1.0 + 1e-9), mu));
        BOOST_TEST(below.regime == InclineRegime::rolling);
        BOOST_TEST(above.regime == InclineRegime::sliding);
        BOOST_TEST(below.friction_ratio <= mu);
        const double sin_c = std::sin(theta_c), cos_c = std::cos(theta_c);
        BOOST_TEST(within(gravity * sin_c / (1.0 + kappa), gravity * (sin_c - mu * cos_c), 1e-14));
        BOOST_TEST(within(below.acceleration, above.acceleration, 1e-8));
        check_incline_against_ode(bead_on_incline(kappa, theta_c, mu));
    }
}

BOOST_AUTO_TEST_CASE(
    frictionless_or_level_planes_give_the_trivial_motions,
    *boost::unit_test::description("mu = 0 slides at g sin(theta) without spin-up; on a level "
                                   "plane the body stays at rest.")) {
    const InclineMotion frictionless = incline_motion(bead_on_incline(sphere_kappa, 0.3, 0.0));
    BOOST_TEST(frictionless.regime == InclineRegime::sliding);
    BOOST_TEST(within(frictionless.acceleration, gravity * std::sin(0.3), closed_form_rel));
    BOOST_TEST(frictionless.angular_acceleration == 0.0);
    const InclineState level = incline_state(bead_on_incline(disc_kappa, 0.0, 0.5), 2.0);
    BOOST_TEST(level.distance == 0.0);
    BOOST_TEST(level.velocity == 0.0);
    BOOST_TEST(level.spin == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()

// =============================================================================================
BOOST_AUTO_TEST_SUITE(rolling_resistance)

BOOST_AUTO_TEST_CASE(
    plastic_rolling_stop_matches_the_integrated_rolling_equations,
    *boost::unit_test::description(
        "under the fully mobilised torque mu_r R_r m g a rolling sphere (disc) decelerates at "
        "(5/7) ((2/3)) mu_r g R_r/R; the stop time and distance agree with a GSL integration of "
        "the rigid-body equations with that torque and regularised Coulomb friction, stopped "
        "where the spin reaches zero.")) {
    for (const auto& run :
         {bead_rolling(sphere_kappa, bead_radius, 0.1), bead_rolling(disc_kappa, bead_radius, 0.05),
          bead_rolling(sphere_kappa, 0.5 * bead_radius, 0.3)}) {
        const RollingResistanceStop stop = rolling_resistance_stop(run);
        const std::array<double, 2> integrated = integrate_rolling_to_rest(run);
        const std::string where =
            at("kappa", run.inertia_factor) + ", " + at("mu_r", run.rolling_friction);
        BOOST_TEST_MESSAGE(where << ": stop time relative error "
                                 << std::abs(integrated[0] - stop.stop_time) / stop.stop_time
                                 << ", stop distance relative error "
                                 << std::abs(integrated[1] - stop.stop_distance) /
                                        stop.stop_distance);
        // The integrated spin reaches zero when v = |u| <= eps, i.e. eps/|a| early.
        BOOST_TEST(within(integrated[0], stop.stop_time, ode_rel,
                          2.0 * coulomb_slip_eps / stop.deceleration),
                   where << ": stop time " << integrated[0] << " vs " << stop.stop_time);
        BOOST_TEST(
            within(integrated[1], stop.stop_distance, ode_rel, coulomb_slip_eps * stop.stop_time),
            where << ": stop distance " << integrated[1] << " vs " << stop.stop_distance);
        const double expected_a = run.rolling_friction * gravity * run.rolling_radius / run.radius /
                                  (1.0 + run.inertia_factor);
        BOOST_TEST(within(stop.deceleration, expected_a, closed_form_rel), where);
    }
}

BOOST_AUTO_TEST_CASE(
    stop_distance_spends_the_kinetic_energy_on_the_rolling_torque,
    *boost::unit_test::description(
        "friction does no work while rolling, so the torque's work mu_r R_r m g s/R equals the "
        "initial kinetic energy (1/2)(1 + kappa) m v0^2.")) {
    for (const double kappa : {sphere_kappa, disc_kappa}) {
        for (const double mu_r : {0.01, 0.1, 0.4}) {
            RollingResistanceRun run = bead_rolling(kappa, 0.8 * bead_radius, mu_r);
            const RollingResistanceStop stop = rolling_resistance_stop(run);
            const double torque_work_per_mass =
                mu_r * run.rolling_radius * gravity * stop.stop_distance / run.radius;
            const double kinetic_per_mass =
                0.5 * (1.0 + kappa) * run.initial_speed * run.initial_speed;
            BOOST_TEST(within(torque_work_per_mass, kinetic_per_mass, closed_form_rel),
                       at("kappa", kappa) << ", " << at("mu_r", mu_r));
            const RollingState rest = rolling_resistance_state(run, 2.0 * stop.stop_time);
            BOOST_TEST(rest.velocity == 0.0);
            BOOST_TEST(rest.distance == stop.stop_distance);
        }
    }
}

BOOST_AUTO_TEST_CASE(without_rolling_resistance_the_body_never_stops,
                     *boost::unit_test::description(
                         "mu_r = 0 gives no deceleration and an infinite stop distance.")) {
    const RollingResistanceStop stop =
        rolling_resistance_stop(bead_rolling(sphere_kappa, bead_radius, 0.0));
    BOOST_TEST(stop.deceleration == 0.0);
    BOOST_TEST(std::isinf(stop.stop_distance));
    BOOST_TEST(
        within(rolling_resistance_state(bead_rolling(sphere_kappa, bead_radius, 0.0), 2.0).distance,
               0.6, closed_form_rel));
}

BOOST_AUTO_TEST_SUITE_END()

// =============================================================================================
BOOST_AUTO_TEST_SUITE(bad_input)

BOOST_AUTO_TEST_CASE(
    impact_oracle_refuses_non_physical_input,
    *boost::unit_test::description(
        "negative mu, e outside [0, 1], non-positive mass or radius, kappa outside (0, 1], a zero "
        "or non-finite normal, non-finite velocities and separating bodies are refused with "
        "std::invalid_argument naming the argument, its value and the allowed range.")) {
    const ImpactParticle p = planar_bead(sphere_kappa, 1.0, -1.0, 0.0);
    rejects([&] { wall_impact(p, wall_up, {0.5, -0.1}); }, {"friction", "-0.1", "[0, inf)"});
    rejects([&] { wall_impact(p, wall_up, {1.5, 0.1}); }, {"restitution", "1.5", "[0, 1]"});
    rejects([&] { wall_impact(p, wall_up, {-0.2, 0.1}); }, {"restitution", "-0.2", "[0, 1]"});
    ImpactParticle bad = p;
    bad.radius = 0.0;
    rejects([&] { wall_impact(bad, wall_up, {0.5, 0.1}); }, {"radius", "0", "(0, inf)"});
    bad = p;
    bad.mass = -1.0;
    rejects([&] { wall_impact(bad, wall_up, {0.5, 0.1}); }, {"mass", "-1", "(0, inf)"});
    bad = p;
    bad.inertia_factor = 1.5;
    rejects([&] { wall_impact(bad, wall_up, {0.5, 0.1}); }, {"inertia_factor", "1.5", "(0, 1]"});
    bad = p;
    bad.velocity.x() = std::numeric_limits<double>::quiet_NaN();
    rejects([&] { wall_impact(bad, wall_up, {0.5, 0.1}); }, {"velocity.x", "nan"});
    rejects(
        [&] {
            wall_impact(p, Vec::Zero(), {0.5, 0.1});
        },
        {"wall_normal length", "0", "(0, inf)"});
    rejects(
        [&] {
            wall_impact(planar_bead(sphere_kappa, 1.0, 0.5, 0.0), wall_up, {0.5, 0.1});
        },
        {"normal approach speed", "-0.5", "(0, inf)"});
    bad = p;
    bad.radius = -2.0;
    rejects([&] { pair_impact(bad, p, wall_up, {0.5, 0.1}); }, {"first.radius", "-2", "(0, inf)"});
    rejects([&] { pair_impact(p, bad, wall_up, {0.5, 0.1}); }, {"second.radius", "-2", "(0, inf)"});
    rejects(
        [&] {
            wall_impact_in_regime(p, wall_up, {2.0, 0.1}, ImpactRegime::sliding);
        },
        {"restitution", "2", "[0, 1]"});
    rejects([] { wall_slip_mobility_ratio(0.0); }, {"inertia_factor", "0", "(0, 1]"});
    rejects([] { maw_body_parameter(0.4, 0.6); }, {"poisson_ratio", "0.6", "(-1, 0.5]"});
    rejects([] { maw_incidence_parameter(-1.0, 0.5, 0.3); },
            {"incidence_parameter", "-1", "[0, inf)"});
}

BOOST_AUTO_TEST_CASE(
    incline_oracle_refuses_non_physical_input,
    *boost::unit_test::description(
        "theta outside [0, pi/2), negative mu, non-positive radius or gravity, kappa outside "
        "(0, 1] and negative times are refused with std::invalid_argument naming the argument, "
        "its value and the allowed range.")) {
    rejects([] { incline_motion(bead_on_incline(sphere_kappa, pi / 2, 0.3)); },
            {"incline_angle", "1.5707963267948966", "[0, pi/2)"});
    rejects([] { incline_motion(bead_on_incline(sphere_kappa, -0.1, 0.3)); },
            {"incline_angle", "-0.1"});
    rejects([] { incline_motion(bead_on_incline(sphere_kappa, 0.3, -0.3)); },
            {"friction", "-0.3", "[0, inf)"});
    rejects([] { incline_motion(bead_on_incline(0.0, 0.3, 0.3)); },
            {"inertia_factor", "0", "(0, 1]"});
    InclineRelease bad = bead_on_incline(disc_kappa, 0.3, 0.3);
    bad.radius = -1e-3;
    rejects([&] { incline_motion(bad); }, {"radius", "-0.001", "(0, inf)"});
    bad = bead_on_incline(disc_kappa, 0.3, 0.3);
    bad.gravity = 0.0;
    rejects([&] { incline_motion(bad); }, {"gravity", "0", "(0, inf)"});
    rejects([] { incline_state(bead_on_incline(disc_kappa, 0.3, 0.3), -1.0); },
            {"time", "-1", "[0, inf)"});
    rejects([] { incline_rolling_limit_angle(0.4, -1.0); }, {"friction", "-1", "[0, inf)"});
}

BOOST_AUTO_TEST_CASE(
    rolling_resistance_oracle_refuses_non_physical_input,
    *boost::unit_test::description(
        "negative mu_r, mu_r beyond the no-slip limit mu (1 + kappa) R/R_r, non-positive radii, "
        "speed or gravity and negative times are refused with std::invalid_argument naming the "
        "argument, its value and the allowed range.")) {
    using RR = RollingResistanceRun;
    const RR good = bead_rolling(sphere_kappa, bead_radius, 0.1);
    RR bad = good;
    bad.rolling_friction = -0.1;
    rejects([&] { rolling_resistance_stop(bad); }, {"rolling_friction", "-0.1", "[0, 0.7]"});
    bad.rolling_friction = 0.8; // mu (1 + kappa) = 0.7
    rejects([&] { rolling_resistance_stop(bad); }, {"rolling_friction", "0.8", "without slip"});
    bad = good;
    bad.rolling_radius = 0.0;
    rejects([&] { rolling_resistance_stop(bad); }, {"rolling_radius", "0", "(0, inf)"});
    bad = good;
    bad.radius = -1.0;
    rejects([&] { rolling_resistance_stop(bad); }, {"radius", "-1", "(0, inf)"});
    bad = good;
    bad.initial_speed = 0.0;
    rejects([&] { rolling_resistance_stop(bad); }, {"initial_speed", "0", "(0, inf)"});
    bad = good;
    bad.friction = -0.5;
    rejects([&] { rolling_resistance_stop(bad); }, {"friction", "-0.5", "[0, inf)"});
    rejects([&] { rolling_resistance_state(good, -0.5); }, {"time", "-0.5", "[0, inf)"});
}

BOOST_AUTO_TEST_SUITE_END()

// Dumbbell impact (oracles/granular/dumbbell_impact.hpp): a tilted, spinning, translating
// dumbbell of overlapping discs on the plane y = 0. The conservation laws follow from the
// impulse acting at the contact point along the normal; closed forms hold to round-off (a few
// operations on O(1) numbers: 1e-14 relative).
namespace {

Dumbbell tilted_dumbbell() {
    Dumbbell b;
    b.mass = 2.3;
    b.inertia = 0.07;
    b.disc_radius = 0.1;
    b.half_distance = 0.06; // overlapping members
    b.angle = -0.6;         // disc 1 lower
    b.velocity = Eigen::Vector2d(0.4, -1.1);
    b.angular_velocity = 2.5;
    return b;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

} // namespace

BOOST_AUTO_TEST_CASE(
    dumbbell_impact_conserves_tangential_momentum_and_angular_momentum_about_the_contact,
    *boost::unit_test::description(
        "for any restitution the dumbbell's momentum along the plane and its angular momentum "
        "about the contact point are unchanged by the impact, the contact point leaves at "
        "e times its approach speed, and e = 1 conserves the kinetic energy.")) {
    const Eigen::Vector2d n(0.0, 1.0);
    for (const double e : {0.0, 0.3, 0.8, 1.0}) {
        const Dumbbell b = tilted_dumbbell();
        const DumbbellImpact r = dumbbell_impact(b, n, e);
        BOOST_TEST(r.touching_disc == 1);
        BOOST_TEST(r.other_disc_gap > 0.0);
        BOOST_TEST(r.impulse > 0.0);
        BOOST_TEST(within(r.velocity.x(), b.velocity.x(), 1e-14));
        const Eigen::Vector2d from_contact = -r.contact_arm; // X - P
        const double before =
            b.inertia * b.angular_velocity + b.mass * cross2(from_contact, b.velocity);
        const double after =
            b.inertia * r.angular_velocity + b.mass * cross2(from_contact, r.velocity);
        BOOST_TEST(within(after, before, 1e-14, 1e-14 * b.mass * b.velocity.norm() * 0.1));
        const auto point_normal_velocity = [&](const Eigen::Vector2d& v, double w) {
            return (v + w * Eigen::Vector2d(-r.contact_arm.y(), r.contact_arm.x())).dot(n);
        };
        BOOST_TEST(within(point_normal_velocity(r.velocity, r.angular_velocity), e * r.normal_speed,
                          1e-14, 1e-14 * r.normal_speed));
        BOOST_TEST(
            within(point_normal_velocity(b.velocity, b.angular_velocity), -r.normal_speed, 1e-14));
        const double k0 =
            dumbbell_kinetic_energy(b.mass, b.inertia, b.velocity, b.angular_velocity);
        const double k1 =
            dumbbell_kinetic_energy(b.mass, b.inertia, r.velocity, r.angular_velocity);
        if (e == 1.0)
            BOOST_TEST(within(k1, k0, 1e-14));
        else
            BOOST_TEST(k1 < k0);
    }
}

BOOST_AUTO_TEST_CASE(
    dumbbell_impact_reduces_to_a_disc_when_the_lever_arm_vanishes,
    *boost::unit_test::description(
        "with the axis along the normal (or d = 0) the impulse passes through the centre of mass: "
        "the spin is unchanged and v_n' = -e v_n, J = (1 + e) m v_n, as for a disc; an "
        "impact with the contact point receding is refused.")) {
    Dumbbell b = tilted_dumbbell();
    b.angle = -std::numbers::pi / 2; // disc 1 straight below
    const double e = 0.6;
    const DumbbellImpact r = dumbbell_impact(b, Eigen::Vector2d(0.0, 2.0), e);
    BOOST_TEST(within(r.angular_velocity, b.angular_velocity, 1e-14));
    BOOST_TEST(within(r.impulse, (1.0 + e) * b.mass * 1.1, 1e-14));
    BOOST_TEST(within(r.velocity.y(), e * 1.1, 1e-14));
    BOOST_TEST(within(r.other_disc_gap, 2.0 * b.half_distance, 1e-14));
    b.velocity.y() = 1.1;
    b.angular_velocity = 0.0;
    rejects([&] { dumbbell_impact(b, Eigen::Vector2d(0.0, 1.0), e); },
            {"approach speed", "(0, inf)"});
}
