// Self-tests of the independent oracle library (demefg_oracles): every oracle against its
// limits, its inverse and the other oracles, before any kernel is compared with it.
//
// Tolerances follow one error model: |error| <= rel |expected| + abs_floor. Closed forms
// are compared at a few ulps (rel ~ 1e-14); the CVODE contact ODE, run at rtol = 1e-12 with
// atol = 1e-2 rtol x (peak overlap, V), is compared at rel 1e-9 for smooth right-hand sides
// (linear law: measured ~ 3e-11) and rel 1e-8 for the Hertz law integrated in t
// (OdeEndVariable::time) to its end at delta = 0, whose right-hand side is not smooth there
// (delta^{1/4}, delta^{3/2}), so CVODE's local error control yields a global error ~ 1e3 rtol
// (measured < 1e-9). The smooth variable (OdeEndVariable::smooth, the default) integrates only
// smooth right-hand sides -- polynomials in s = (delta/delta_0)^{1/4} by Taylor steps whose
// truncation stays below atol, the Hertz law away from delta = 0 by CVODE in t -- so it is
// held to the smooth bound, rel 1e-9 (measured < 1e-11).
#define BOOST_TEST_MODULE oracle_selftest
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "oracles/common/cvode_session.hpp"
#include "oracles/contact/contact_ode.hpp"
#include "oracles/contact/hertz_series.hpp"
#include "oracles/contact/inverse_restitution.hpp"
#include "oracles/contact/restitution_closed_form.hpp"
#include "oracles/integrators/central_difference_stability.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_sf_gamma.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace demefg::oracle;
using demefg::verification::Comparison;

constexpr double pi = std::numbers::pi;

// One contact of the thesis drop test (§4.2.2): a glass sphere dropped on a rigid base.
constexpr double sphere_radius = 5e-3;                                                   // [m]
constexpr double sphere_density = 2600.0;                                                // [kg/m^3]
constexpr double drop_height = 0.340;                                                    // [m]
constexpr double gravity_acceleration = 9.81;                                            // [m/s^2]
constexpr double linear_stiffness = 1e5;                                                 // k [N/m]
constexpr double hertz_shear_modulus = 3e7;                                              // G [Pa]
constexpr double hertz_poisson_ratio = 0.5;                                              // nu
const double sphere_mass = sphere_density * 4.0 / 3.0 * pi * std::pow(sphere_radius, 3); // [kg]
const double drop_speed = std::sqrt(2.0 * gravity_acceleration * drop_height);           // [m/s]
// against a wall the PFC radius is the ball radius
const double hertz_stiffness =
    pfc_hertz_stiffness(hertz_shear_modulus, hertz_poisson_ratio, sphere_radius); // [N/m^1.5]

// ODE tolerances (see the header comment).
constexpr double ode_rtol = 1e-12;
constexpr double smooth_ode_rel = 1e-9;
constexpr double hertz_ode_rel = 1e-8;
constexpr double ode_abs_floor = 1e-12; // relative to V-sized quantities, ~ 100 atol
constexpr double closed_form_rel = 1e-14;

std::string at(const char* name, double value) {
    std::ostringstream s;
    s << name << " = " << value;
    return s.str();
}

ContactOdeInput linear_contact(double zeta, OdeTension tension) {
    ContactOdeInput input;
    input.spring = OdeSpring::linear;
    input.stiffness = linear_stiffness;
    input.dashpot = OdeDashpot::viscous;
    input.damping = zeta;
    input.tension = tension;
    input.mass = sphere_mass;
    input.impact_speed = drop_speed;
    input.relative_tolerance = ode_rtol;
    return input;
}

ContactOdeInput hertz_contact(double zeta, OdeDashpotStiffness dashpot_stiffness,
                              OdeTension tension) {
    ContactOdeInput input = linear_contact(zeta, tension);
    input.spring = OdeSpring::hertz;
    input.stiffness = hertz_stiffness;
    input.dashpot_stiffness = dashpot_stiffness;
    return input;
}

double linear_natural_frequency() {
    return std::sqrt(linear_stiffness / sphere_mass);
}

/// Tsuji alpha of the viscous Hertz dashpot 2 zeta sqrt(m k_d): k_d = (3/2) k_H delta^{1/2}
/// (tangent) gives alpha = sqrt(6) zeta, k_d = k_H delta^{1/2} (secant) alpha = 2 zeta.
double tsuji_alpha(double zeta, OdeDashpotStiffness dashpot_stiffness) {
    return dashpot_stiffness == OdeDashpotStiffness::tangent ? std::sqrt(6.0) * zeta : 2.0 * zeta;
}

const char* name(OdeDashpotStiffness dashpot_stiffness) {
    return dashpot_stiffness == OdeDashpotStiffness::tangent ? "tangent" : "secant";
}

const char* name(OdeTension tension) {
    return tension == OdeTension::full ? "full" : "no_tension";
}

/// The two variables of integration of the Hertz law, each with the bound of its error model
/// (see the header comment): rel 1e-8 in t, 1e-9 in the smooth variable.
struct HertzVariable {
    OdeEndVariable variable;
    const char* name;
    double rel;
};
constexpr HertzVariable hertz_variables[] = {{OdeEndVariable::time, "time", hertz_ode_rel},
                                             {OdeEndVariable::smooth, "smooth", smooth_ode_rel}};

ContactOdeInput in_variable(ContactOdeInput input, OdeEndVariable variable) {
    input.end_variable = variable;
    return input;
}

/// The contact's result, or nullopt when the body rests in contact (BodyAtRest).
std::optional<ContactOdeResult> rebound(const ContactOdeInput& input) {
    try {
        return solve_contact_ode(input);
    } catch (const BodyAtRest&) {
        return std::nullopt;
    }
}

} // namespace

BOOST_AUTO_TEST_SUITE(closed_forms)

BOOST_AUTO_TEST_CASE(
    elastic_linear_restitution_is_one,
    *boost::unit_test::description("without damping every restitution law returns e = 1.")) {
    BOOST_TEST(kawaguchi_restitution(0.0) == 1.0);
    BOOST_TEST(linear_no_tension_restitution(0.0) == 1.0);
    BOOST_TEST(antypov_elliott_restitution(0.0) == 1.0);
    BOOST_TEST(kawaguchi_damping_ratio(1.0) == 0.0);
}

BOOST_AUTO_TEST_CASE(kawaguchi_and_its_inverse_round_trip,
                     *boost::unit_test::description(
                         "kawaguchi_damping_ratio inverts kawaguchi_restitution to round-off.")) {
    Comparison zeta_round_trip("zeta -> e -> zeta", 1e-14, 1e-16);
    for (double zeta = 0.0; zeta < 0.99; zeta += 0.01) {
        zeta_round_trip.check(kawaguchi_damping_ratio(kawaguchi_restitution(zeta)), zeta,
                              at("zeta", zeta));
    }
    Comparison e_round_trip("e -> zeta -> e", 1e-13, 0.0);
    for (double e : {1e-6, 1e-3, 0.1, 0.49, 0.7, std::sqrt(0.49), 0.9, 0.999}) {
        e_round_trip.check(kawaguchi_restitution(kawaguchi_damping_ratio(e)), e, at("e", e));
    }
    Comparison alpha_round_trip("Antypov-Elliott e -> alpha -> e", 1e-13, 0.0);
    for (double e : {1e-3, 0.1, 0.5, 0.9, 0.999}) {
        alpha_round_trip.check(antypov_elliott_restitution(antypov_elliott_alpha(e)), e,
                               at("e", e));
    }
}

BOOST_AUTO_TEST_CASE(restitution_decreases_monotonically_with_damping,
                     *boost::unit_test::description(
                         "e decreases strictly with the damping ratio on every branch.")) {
    double previous = kawaguchi_restitution(0.0);
    for (double zeta = 0.01; zeta < 0.995; zeta += 0.01) {
        const double e = kawaguchi_restitution(zeta);
        BOOST_TEST(e < previous, "Kawaguchi not decreasing at zeta = " << zeta);
        previous = e;
    }
    previous = linear_no_tension_restitution(0.0);
    for (double zeta = 0.01; zeta < 10.0; zeta += 0.01) {
        const double e = linear_no_tension_restitution(zeta);
        BOOST_TEST(e < previous, "no_tension not decreasing at zeta = " << zeta);
        previous = e;
    }
}

BOOST_AUTO_TEST_CASE(
    no_tension_restitution_is_continuous_across_critical_damping,
    *boost::unit_test::description(
        "the no_tension law is continuous across zeta = 1 (e(1) = e^-2, t_c = 2/omega0) and agrees "
        "with the closed forms on either side of the series window.")) {
    const double omega = linear_natural_frequency();
    BOOST_TEST(std::abs(linear_no_tension_restitution(1.0) - std::exp(-2.0)) <= 1e-16);
    BOOST_TEST(std::abs(linear_no_tension_contact_duration(1.0, omega) * omega - 2.0) <= 4e-16);
    // de/dzeta at zeta = 1: e = exp(-2 zeta h), h(1) = 1, h'(1) = -1/3, so -4/3 e^-2
    const double slope = -4.0 / 3.0 * std::exp(-2.0);
    Comparison linearised("e(1 + d) - e(1) - e'(1) d", 0.0, 0.0);
    for (double d : {1e-9, 1e-7, 1e-5, 1e-4, 9.99e-4, 1.001e-3, 1e-2}) {
        for (double sign : {-1.0, 1.0}) {
            const double zeta = 1.0 + sign * d;
            const double change = linear_no_tension_restitution(zeta) - std::exp(-2.0);
            // second-order remainder: |e''| d^2 with |e''(1)| < 1, plus round-off
            const double bound = d * d + 1e-15;
            BOOST_CHECK_MESSAGE(std::abs(change - slope * sign * d) <= bound,
                                "zeta = " << std::setprecision(17) << zeta << ": change " << change
                                          << " vs " << slope * sign * d);
        }
    }
    // the closed forms just outside the series window (|1 - zeta| = 1e-3) against the
    // series just inside: the function is smooth, so they differ by ~ slope * 2e-9
    for (double sign : {-1.0, 1.0}) {
        const double inside = linear_no_tension_restitution(1.0 + sign * (1e-3 - 1e-9));
        const double outside = linear_no_tension_restitution(1.0 + sign * (1e-3 + 1e-9));
        BOOST_TEST(std::abs(outside - inside) <= std::abs(slope) * 2.1e-9 + 1e-15);
    }
}

BOOST_AUTO_TEST_CASE(
    no_tension_law_matches_schwager_poeschel_arctan_form,
    *boost::unit_test::description(
        "the no_tension law equals the arctan form of Schwager & Poeschel (2007) quoted in "
        "DESIGN.md §9 on both sides of zeta = 1/sqrt(2), with e = exp(-beta t_c).")) {
    const double omega0 = linear_natural_frequency();
    Comparison duration("t_c vs arctan form", 1e-13, 0.0);
    Comparison restitution("e vs exp(-beta t_c)", 1e-13, 0.0);
    for (double zeta : {0.05, 0.3, 0.6, 0.7, 0.72, 0.8, 0.95, 0.999}) {
        const double beta = zeta * omega0;
        const double omega = std::sqrt(omega0 * omega0 - beta * beta);
        const double t_c =
            zeta < 1.0 / std::sqrt(2.0)
                ? (pi - std::atan(2.0 * beta * omega / (omega * omega - beta * beta))) / omega
                : std::atan(2.0 * beta * omega / (beta * beta - omega * omega)) / omega;
        duration.check(linear_no_tension_contact_duration(zeta, omega0), t_c, at("zeta", zeta));
        restitution.check(linear_no_tension_restitution(zeta), std::exp(-beta * t_c),
                          at("zeta", zeta));
    }
}

BOOST_AUTO_TEST_CASE(hertz_contact_time_constant_is_2_9432,
                     *boost::unit_test::description(
                         "t_c V / delta_max = 2 int_0^1 dx / sqrt(1 - x^{5/2}) is 2.9432 (Johnson "
                         "1985) to 4 decimals and 2 sqrt(pi) Gamma(7/5) / Gamma(9/10) exactly, and "
                         "t_c = 2.8683 (m*^2 / (R* E*^2 V))^{1/5} (DESIGN.md §9).")) {
    const double modulus = 1e9;
    const double radius = sphere_radius;
    const HertzImpact impact = hertz_impact(modulus, radius, sphere_mass, drop_speed);
    const double factor = impact.contact_duration * drop_speed / impact.max_overlap;
    BOOST_TEST_MESSAGE("Hertz contact-time factor by quadrature: " << std::setprecision(15)
                                                                   << factor);
    // the quoted 2.9432 is truncated (the value is 2.943275...), so it agrees to 1e-4
    BOOST_TEST(std::abs(factor - 2.9432) <= 1e-4);
    // int_0^1 (1 - x^p)^{-1/2} dx = Gamma(1 + 1/p) Gamma(1/2) / Gamma(1/p + 1/2), p = 5/2
    const double exact = 2.0 * std::sqrt(pi) * gsl_sf_gamma(1.4) / gsl_sf_gamma(0.9);
    BOOST_TEST(std::abs(factor - exact) <= 1e-12 * exact);
    const double scale =
        std::pow(sphere_mass * sphere_mass / (radius * modulus * modulus * drop_speed), 0.2);
    BOOST_TEST(std::abs(impact.contact_duration / scale - 2.8683) <= 0.5e-4);
}

BOOST_AUTO_TEST_CASE(
    hertz_impact_balances_energy_and_force,
    *boost::unit_test::description(
        "the Hertz impact result balances the energy, m V^2/2 = (8/15) E* sqrt(R*) "
        "delta_max^{5/2}, and its peak force is the Hertz law at the peak overlap.")) {
    const double modulus = 2.5e8;
    const HertzImpact impact = hertz_impact(modulus, sphere_radius, sphere_mass, drop_speed);
    const double stiffness = 4.0 / 3.0 * modulus * std::sqrt(sphere_radius);
    const double kinetic = 0.5 * sphere_mass * drop_speed * drop_speed;
    const double elastic = 0.4 * stiffness * std::pow(impact.max_overlap, 2.5);
    BOOST_TEST(std::abs(elastic - kinetic) <= closed_form_rel * kinetic);
    const double force = stiffness * std::pow(impact.max_overlap, 1.5);
    BOOST_TEST(std::abs(impact.max_force - force) <= closed_form_rel * force);
}

BOOST_AUTO_TEST_CASE(
    pfc_hertz_stiffness_equals_hertz_law_for_like_spheres,
    *boost::unit_test::description("k_H (PFC) = (4/3) E* sqrt(R*) for two like spheres, E* = E / "
                                   "(2 (1 - nu^2)), R* = R/2, E = 2 G (1 + nu).")) {
    Comparison stiffness("k_H", closed_form_rel, 0.0);
    for (double nu : {-0.5, 0.0, 0.25, 0.3, 0.5}) {
        for (double shear : {3e7, 3e10}) {
            const double young = 2.0 * shear * (1.0 + nu);
            const double modulus = young / (2.0 * (1.0 - nu * nu));
            const double radius = sphere_radius;
            const double pfc_radius = 2.0 * radius * radius / (radius + radius);
            stiffness.check(pfc_hertz_stiffness(shear, nu, pfc_radius),
                            4.0 / 3.0 * modulus * std::sqrt(radius / 2.0), at("nu", nu));
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(contact_ode)

BOOST_AUTO_TEST_CASE(
    ode_linear_full_reproduces_kawaguchi,
    *boost::unit_test::description(
        "the ODE (g = 0, linear, full) reproduces Kawaguchi's e, the duration pi/omega_d, and the "
        "peaks: delta_max = (V/omega0) exp(-zeta psi/sqrt(1-zeta^2)) at omega_d t = psi = "
        "acos(zeta); F_max = m V omega0 exp(-zeta (3 psi - pi)/sqrt(1-zeta^2)) for zeta < 1/2 "
        "(where d^3 delta/dt^3 = 0), else the touch force 2 zeta m omega0 V.")) {
    const double omega0 = linear_natural_frequency();
    Comparison restitution("linear full e", smooth_ode_rel, ode_abs_floor);
    Comparison duration("linear full t_c", smooth_ode_rel, 0.0);
    Comparison overlap("linear full delta_max", smooth_ode_rel, 0.0);
    Comparison force("linear full F_max", smooth_ode_rel, 0.0);
    for (double zeta : {0.0, 0.05, 0.2, 0.5, 0.8, 0.95}) {
        const ContactOdeResult r = solve_contact_ode(linear_contact(zeta, OdeTension::full));
        restitution.check(r.restitution_coefficient, kawaguchi_restitution(zeta), at("zeta", zeta));
        duration.check(r.contact_duration, linear_full_contact_duration(zeta, omega0),
                       at("zeta", zeta));
        const double psi = std::acos(zeta);
        const double root = std::sqrt(1.0 - zeta * zeta);
        overlap.check(r.max_overlap, drop_speed / omega0 * std::exp(-zeta * psi / root),
                      at("zeta", zeta));
        const double peak_force = zeta < 0.5 ? sphere_mass * drop_speed * omega0 *
                                                   std::exp(-zeta * (3.0 * psi - pi) / root)
                                             : 2.0 * zeta * sphere_mass * omega0 * drop_speed;
        force.check(r.max_normal_force, peak_force, at("zeta", zeta));
        BOOST_TEST(r.end_overlap == 0.0);
    }
}

BOOST_AUTO_TEST_CASE(
    ode_linear_no_tension_reproduces_closed_form,
    *boost::unit_test::description(
        "the ODE (g = 0, linear, no_tension) reproduces linear_no_tension_restitution and its "
        "duration on the under-, critically and over-damped branches.")) {
    const double omega0 = linear_natural_frequency();
    Comparison restitution("linear no_tension e", smooth_ode_rel, ode_abs_floor);
    Comparison duration("linear no_tension t_c", smooth_ode_rel, 0.0);
    for (double zeta : {0.1, 0.5, 0.7, 0.71, 0.9, 1.0, 1.5, 3.0}) {
        const ContactOdeResult r = solve_contact_ode(linear_contact(zeta, OdeTension::no_tension));
        restitution.check(r.restitution_coefficient, linear_no_tension_restitution(zeta),
                          at("zeta", zeta));
        duration.check(r.contact_duration, linear_no_tension_contact_duration(zeta, omega0),
                       at("zeta", zeta));
        BOOST_TEST(r.end_overlap > 0.0);
    }
}

BOOST_AUTO_TEST_CASE(
    ode_stiffness_proportional_linear_dashpot_is_viscous,
    *boost::unit_test::description("a linear stiffness-proportional dashpot beta k is the viscous "
                                   "one with zeta = beta omega0 / 2.")) {
    const double omega0 = linear_natural_frequency();
    Comparison restitution("linear beta-dashpot e", smooth_ode_rel, ode_abs_floor);
    for (double zeta : {0.1, 0.4}) {
        ContactOdeInput input = linear_contact(0.0, OdeTension::full);
        input.dashpot = OdeDashpot::stiffness_proportional;
        input.damping = 2.0 * zeta / omega0;
        restitution.check(solve_contact_ode(input).restitution_coefficient,
                          kawaguchi_restitution(zeta), at("zeta", zeta));
    }
}

BOOST_AUTO_TEST_CASE(
    ode_hertz_viscous_full_matches_antypov_elliott,
    *boost::unit_test::description(
        "Hertz + viscous dashpot ending at delta = 0 matches Antypov & Elliott (2011) with alpha = "
        "sqrt(6) zeta (tangent) and alpha = 2 zeta (secant), in the time variable to rel 1e-8 and "
        "in the smooth variable to rel 1e-9.")) {
    for (const HertzVariable& variable : hertz_variables) {
        Comparison restitution(std::string("Hertz viscous full e, ") + variable.name, variable.rel,
                               ode_abs_floor);
        for (auto stiffness : {OdeDashpotStiffness::tangent, OdeDashpotStiffness::secant}) {
            for (double zeta : {0.05, 0.2, 0.4, 0.6, 0.8}) {
                const ContactOdeResult r = solve_contact_ode(in_variable(
                    hertz_contact(zeta, stiffness, OdeTension::full), variable.variable));
                restitution.check(r.restitution_coefficient,
                                  antypov_elliott_restitution(tsuji_alpha(zeta, stiffness)),
                                  at("zeta", zeta) + " " + name(stiffness));
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(
    ode_hertz_viscous_no_tension_matches_phase_plane_mapping,
    *boost::unit_test::description(
        "Hertz + viscous dashpot with no_tension matches the linear no_tension law at zeta_eff = "
        "alpha / sqrt(5). Derivation: delta = A x^{4/5} maps the phase-plane equation v dv/d delta "
        "= -(alpha sqrt(k/m) delta^{1/4} v + (k/m) delta^{3/2}) onto the linear oscillator's, v "
        "dv/dx = -(2 zeta_eff w v + w^2 x), with zeta_eff = alpha/sqrt(5) (the substitution behind "
        "Antypov & Elliott 2011), and F = 0 onto the linear F = 0; in both variables of "
        "integration, whose right-hand side is smooth up to this end (F = 0 at delta > 0).")) {
    for (const HertzVariable& variable : hertz_variables) {
        Comparison restitution(std::string("Hertz viscous no_tension e, ") + variable.name,
                               smooth_ode_rel, ode_abs_floor);
        for (auto stiffness : {OdeDashpotStiffness::tangent, OdeDashpotStiffness::secant}) {
            for (double zeta : {0.05, 0.3, 0.6, 0.9, 1.2}) {
                const ContactOdeResult r = solve_contact_ode(in_variable(
                    hertz_contact(zeta, stiffness, OdeTension::no_tension), variable.variable));
                restitution.check(r.restitution_coefficient,
                                  hertz_no_tension_restitution(tsuji_alpha(zeta, stiffness)),
                                  at("zeta", zeta) + " " + name(stiffness));
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(hertz_viscous_restitution_is_scale_invariant,
                     *boost::unit_test::description(
                         "e of Hertz + viscous dashpot does not depend on V, k_H or m.")) {
    const ContactOdeInput base = hertz_contact(0.3, OdeDashpotStiffness::tangent, OdeTension::full);
    const double e_base = solve_contact_ode(base).restitution_coefficient;
    Comparison invariance("Hertz viscous e under scaling", hertz_ode_rel, ode_abs_floor);
    for (double factor : {0.01, 0.1, 10.0, 100.0}) {
        ContactOdeInput input = base;
        input.impact_speed *= factor;
        invariance.check(solve_contact_ode(input).restitution_coefficient, e_base,
                         at("V factor", factor));
        input = base;
        input.stiffness *= factor;
        invariance.check(solve_contact_ode(input).restitution_coefficient, e_base,
                         at("k_H factor", factor));
        input = base;
        input.mass *= factor;
        invariance.check(solve_contact_ode(input).restitution_coefficient, e_base,
                         at("m factor", factor));
    }
}

BOOST_AUTO_TEST_CASE(
    ode_hertz_elastic_matches_hertz_impact,
    *boost::unit_test::description(
        "the elastic Hertz ODE reproduces Hertz impact theory (peak overlap, peak "
        "force, duration, e = 1) with E* sqrt(R*) = (3/4) k_H and m* = m, under "
        "both tension policies (without a dashpot F = 0 only at delta = 0), in the "
        "time variable to rel 1e-8 and in the smooth variable to rel 1e-9.")) {
    for (const HertzVariable& variable : hertz_variables) {
        const std::string in = std::string(", ") + variable.name;
        Comparison overlap("Hertz elastic delta_max" + in, variable.rel, 0.0);
        Comparison force("Hertz elastic F_max" + in, variable.rel, 0.0);
        Comparison duration("Hertz elastic t_c" + in, variable.rel, 0.0);
        Comparison restitution("Hertz elastic e" + in, variable.rel, 0.0);
        for (auto tension : {OdeTension::full, OdeTension::no_tension}) {
            for (double speed : {0.1, 1.0, drop_speed, 10.0}) {
                ContactOdeInput input = in_variable(
                    hertz_contact(0.0, OdeDashpotStiffness::tangent, tension), variable.variable);
                input.dashpot = OdeDashpot::none;
                input.impact_speed = speed;
                const ContactOdeResult r = solve_contact_ode(input);
                const HertzImpact impact =
                    hertz_impact(0.75 * hertz_stiffness / std::sqrt(sphere_radius), sphere_radius,
                                 sphere_mass, speed);
                const std::string where = at("V", speed) + " " + name(tension);
                overlap.check(r.max_overlap, impact.max_overlap, where);
                force.check(r.max_normal_force, impact.max_force, where);
                duration.check(r.contact_duration, impact.contact_duration, where);
                restitution.check(r.restitution_coefficient, 1.0, where);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(
    hertz_contact_time_scales_as_speed_to_minus_one_fifth,
    *boost::unit_test::description(
        "the elastic Hertz contact time scales as V^(-1/5) (fitted log-log slope).")) {
    std::vector<double> log_speed, log_time;
    for (double speed : {0.1, 1.0, 10.0}) {
        ContactOdeInput input = hertz_contact(0.0, OdeDashpotStiffness::tangent, OdeTension::full);
        input.dashpot = OdeDashpot::none;
        input.impact_speed = speed;
        log_speed.push_back(std::log(speed));
        log_time.push_back(std::log(solve_contact_ode(input).contact_duration));
    }
    // least-squares slope of log t_c against log V
    const double n = static_cast<double>(log_speed.size());
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < log_speed.size(); ++i) {
        sx += log_speed[i];
        sy += log_time[i];
        sxx += log_speed[i] * log_speed[i];
        sxy += log_speed[i] * log_time[i];
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    BOOST_TEST_MESSAGE("fitted slope of log t_c vs log V: " << std::setprecision(15) << slope);
    // t_c errors ~ hertz_ode_rel over a range of ln(100) in ln V
    BOOST_TEST(std::abs(slope + 0.2) <= hertz_ode_rel);
}

BOOST_AUTO_TEST_CASE(ode_reports_a_body_at_rest_in_contact,
                     *boost::unit_test::description(
                         "a body that cannot leave the contact is reported by std::runtime_error, "
                         "not by a restitution: gravity holding it (full and no_tension) and the "
                         "over-damped linear `full` contact, whose overlap only tends to zero.")) {
    ContactOdeInput held = linear_contact(0.3, OdeTension::full);
    held.gravity = 1e4; // static overlap m g / k far beyond the rebound
    BOOST_CHECK_THROW(solve_contact_ode(held), std::runtime_error);
    held.tension = OdeTension::no_tension;
    BOOST_CHECK_THROW(solve_contact_ode(held), std::runtime_error);
    BOOST_CHECK_THROW(solve_contact_ode(linear_contact(1.0, OdeTension::full)), std::runtime_error);
    BOOST_CHECK_THROW(solve_contact_ode(linear_contact(2.0, OdeTension::full)), std::runtime_error);
    // alpha = sqrt(6) > sqrt(5): the mapped linear oscillator is over-damped
    BOOST_CHECK_THROW(
        solve_contact_ode(hertz_contact(1.0, OdeDashpotStiffness::tangent, OdeTension::full)),
        std::runtime_error);
    // with a little gravity the body still bounces, and less than without it
    ContactOdeInput light = linear_contact(0.3, OdeTension::full);
    light.gravity = gravity_acceleration;
    const double e = solve_contact_ode(light).restitution_coefficient;
    BOOST_TEST(e < kawaguchi_restitution(0.3));
    BOOST_TEST(e > 0.0);
}

BOOST_AUTO_TEST_CASE(
    smooth_and_time_variables_agree_over_the_law_grid,
    *boost::unit_test::description(
        "at rtol 1e-12 the smooth variable (Taylor steps in s = (delta/delta_0)^{1/4} at the ends, "
        "CVODE in t around the peak) and the time variable give the same verdict (rebound or "
        "BodyAtRest) and agree to the stated accuracy -- e to rel 1e-8 + 1e-12, duration, peak "
        "overlap and peak force to rel 1e-8 (linear: 1e-9) -- over linear viscous (integrated in t "
        "by both), Hertz elastic, Hertz viscous and Hertz stiffness-proportional, zeta 0 ... 2, "
        "g in {0, 9.81}, full and no_tension, tangent and secant dashpot stiffness.")) {
    enum class Law { linear_viscous, hertz_elastic, hertz_viscous, hertz_proportional };
    const auto law_name = [](Law law) {
        switch (law) {
        case Law::linear_viscous:
            return "linear viscous";
        case Law::hertz_elastic:
            return "Hertz elastic";
        case Law::hertz_viscous:
            return "Hertz viscous";
        default:
            return "Hertz stiffness-proportional";
        }
    };
    const double zetas[] = {0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0, 1.2, 1.5, 2.0};
    // the undamped peak overlap, where the stiffness-proportional dashpot is given the
    // damping ratio zeta: beta = 2 zeta / omega, omega^2 = k_d(delta_0) / m
    const double peak_overlap = hertz_impact(0.75 * hertz_stiffness / std::sqrt(sphere_radius),
                                             sphere_radius, sphere_mass, drop_speed)
                                    .max_overlap;
    for (Law law :
         {Law::linear_viscous, Law::hertz_elastic, Law::hertz_viscous, Law::hertz_proportional}) {
        // the linear law is smooth and integrated in t by both: its rows check that the option
        // leaves it alone, to the smooth bound
        const double rel = law == Law::linear_viscous ? smooth_ode_rel : hertz_ode_rel;
        Comparison restitution("e, smooth vs time", rel, ode_abs_floor);
        Comparison duration("t_c, smooth vs time", rel, 0.0);
        Comparison overlap("delta_max, smooth vs time", rel, 0.0);
        Comparison force("F_max, smooth vs time", rel, 0.0);
        for (auto stiffness : {OdeDashpotStiffness::tangent, OdeDashpotStiffness::secant}) {
            for (auto tension : {OdeTension::full, OdeTension::no_tension}) {
                for (double gravity : {0.0, gravity_acceleration}) {
                    for (double zeta : zetas) {
                        if (law == Law::hertz_elastic && zeta != 0.0) continue;
                        if (law == Law::linear_viscous && stiffness == OdeDashpotStiffness::secant)
                            continue; // no Hertz stiffness to choose
                        // the over-damped linear `full` contact creeps for 1e3 contact times in
                        // both (ode_reports_a_body_at_rest_in_contact)
                        if (law == Law::linear_viscous && tension == OdeTension::full &&
                            zeta >= 1.0)
                            continue;
                        ContactOdeInput input = law == Law::linear_viscous
                                                    ? linear_contact(zeta, tension)
                                                    : hertz_contact(zeta, stiffness, tension);
                        input.gravity = gravity;
                        if (law == Law::hertz_elastic) input.dashpot = OdeDashpot::none;
                        if (law == Law::hertz_proportional) {
                            const double factor =
                                stiffness == OdeDashpotStiffness::tangent ? 1.5 : 1.0;
                            const double stiffness_at_peak =
                                factor * hertz_stiffness * std::sqrt(peak_overlap);
                            input.dashpot = OdeDashpot::stiffness_proportional;
                            input.damping = 2.0 * zeta / std::sqrt(stiffness_at_peak / sphere_mass);
                        }
                        std::ostringstream where;
                        where << law_name(law) << " " << name(stiffness) << " " << name(tension)
                              << " g = " << gravity << " zeta = " << zeta;
                        const auto in_time = rebound(in_variable(input, OdeEndVariable::time));
                        const auto smooth = rebound(in_variable(input, OdeEndVariable::smooth));
                        BOOST_CHECK_MESSAGE(in_time.has_value() == smooth.has_value(),
                                            "verdicts differ at " << where.str());
                        if (!in_time || !smooth) continue;
                        restitution.check(smooth->restitution_coefficient,
                                          in_time->restitution_coefficient, where.str());
                        duration.check(smooth->contact_duration, in_time->contact_duration,
                                       where.str());
                        overlap.check(smooth->max_overlap, in_time->max_overlap, where.str());
                        force.check(smooth->max_normal_force, in_time->max_normal_force,
                                    where.str());
                    }
                }
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(
    either_variable_reports_a_hertz_body_at_rest,
    *boost::unit_test::description(
        "in either variable a Hertz body that cannot leave throws BodyAtRest saying why, never a "
        "restitution nor another error: creeping toward delta = 0 (over-damped full contact, alpha "
        "= sqrt(6) zeta > sqrt(5)), gravity exhausting its energy (full) and gravity holding it "
        "(no_tension).")) {
    using demefg::verification::rejects;
    const std::string at_rest = "the body comes to rest in contact";
    for (const HertzVariable& variable : hertz_variables) {
        BOOST_TEST_MESSAGE("variable: " << variable.name);
        for (double zeta : {1.0, 2.0}) {
            const ContactOdeInput creeping =
                in_variable(hertz_contact(zeta, OdeDashpotStiffness::tangent, OdeTension::full),
                            variable.variable);
            rejects<BodyAtRest>([&] { solve_contact_ode(creeping); },
                                {at_rest, "no end of contact within"});
        }
        ContactOdeInput held = in_variable(
            hertz_contact(0.3, OdeDashpotStiffness::tangent, OdeTension::full), variable.variable);
        held.gravity = 1e4; // static overlap (m g / k_H)^{2/3}: 0.6 of the undamped peak
        rejects<BodyAtRest>([&] { solve_contact_ode(held); },
                            {at_rest, "energy relative to the touch point reached zero"});
        held.tension = OdeTension::no_tension;
        rejects<BodyAtRest>([&] { solve_contact_ode(held); },
                            {at_rest, "no end of contact within"});
    }
}

BOOST_AUTO_TEST_CASE(
    hertz_series_reproduces_the_elastic_energy_integral,
    *boost::unit_test::description(
        "the Taylor series in s of the elastic, gravity-free contact (kappa = 5/4) reproduces its "
        "closed forms w = sqrt(1 - s^10) and theta = (2/5) B(s^10; 2/5, 1/2) over one step of the "
        "length its rule allows, about the touch and about s = 1/2, to that step's tolerance plus "
        "round-off.")) {
    using demefg::oracle::detail::HertzSeries;
    using demefg::oracle::detail::ScaledHertzLaw;
    ScaledHertzLaw elastic;
    elastic.spring = 1.25; // kappa for delta_0 the undamped peak
    // theta = int_0^s 4 u^3 / sqrt(1 - u^10) du = (2/5) B(2/5, 1/2) I_{s^10}(2/5, 1/2)
    const auto theta = [](double s) {
        return 0.4 * gsl_sf_beta(0.4, 0.5) * gsl_sf_beta_inc(0.4, 0.5, std::pow(s, 10));
    };
    const auto rate = [](double s) { return std::sqrt(-std::expm1(10.0 * std::log(s))); };
    constexpr double tolerance = 1e-14; // atol of w and theta at rtol 1e-12
    // truncation: the rule leaves below 1/20 of the tolerance (hertz_series.hpp); round-off:
    // 41 terms of magnitude <= 1 in Horner's rule and the closed forms (GSL's incomplete beta
    // to ~1e-15), a few hundred ulps of 1 at most
    constexpr double bound = tolerance + 256.0 * std::numeric_limits<double>::epsilon();
    Comparison w_error("series w", 0.0, bound);
    Comparison theta_error("series theta", 0.0, bound);
    for (double centre : {0.0, 0.5}) {
        const HertzSeries series(elastic, centre, centre == 0.0 ? 1.0 : rate(centre),
                                 centre == 0.0 ? 0.0 : theta(centre));
        const double step = series.step_length(tolerance, tolerance);
        BOOST_TEST_MESSAGE("centre " << centre << ": step " << step);
        BOOST_TEST(step > 0.1); // the radius is 1 - centre (the peak, w = 0, at s = 1)
        for (int i = 1; i <= 8; ++i) {
            const double s = centre + step * i / 8.0;
            w_error.check(series.rate(s), rate(s), at("s", s));
            theta_error.check(series.time(s), theta(s), at("s", s));
        }
    }
}

BOOST_AUTO_TEST_CASE(
    cvode_failure_names_the_function,
    *boost::unit_test::description(
        "a failing CVODE call throws std::runtime_error naming the function and flag.")) {
    const auto failing_rhs = [](double, N_Vector, N_Vector, void*) -> int {
        return -1; // unrecoverable
    };
    const std::array<double, 1> y0{1.0};
    const std::array<double, 1> atol{1e-12};
    CvodeSession session(failing_rhs, nullptr, 0.0, y0, 1e-8, atol);
    try {
        session.advance(1.0);
        BOOST_ERROR("no exception from a failing right-hand side");
    } catch (const std::runtime_error& error) {
        BOOST_TEST_MESSAGE("failing right-hand side: " << error.what());
        BOOST_TEST(std::string(error.what()).rfind("CVODE: CVode failed with CV_", 0) == 0);
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(inverse_restitution)

BOOST_AUTO_TEST_CASE(brent_recovers_kawaguchi_damping_ratio,
                     *boost::unit_test::description(
                         "Brent recovers Kawaguchi's zeta as its closed-form inverse does.")) {
    Comparison zeta("Brent zeta (Kawaguchi)", 0.0, 1e-12);
    for (double e : {1e-4, 0.1, 0.3, 0.49, 0.7, 0.9, 0.999}) {
        zeta.check(damping_ratio_for_restitution(kawaguchi_restitution, e, 0.0, 0.99),
                   kawaguchi_damping_ratio(e), at("e", e));
    }
}

BOOST_AUTO_TEST_CASE(
    brent_recovers_no_tension_damping_ratio,
    *boost::unit_test::description("Brent recovers zeta on every branch of the no_tension law.")) {
    Comparison zeta("Brent zeta (no_tension)", 0.0, 1e-12);
    for (double z : {0.1, 0.5, 0.7071, 0.9, 1.0, 1.7, 4.0}) {
        zeta.check(damping_ratio_for_restitution(linear_no_tension_restitution,
                                                 linear_no_tension_restitution(z), 0.0, 10.0),
                   z, at("zeta", z));
    }
}

BOOST_AUTO_TEST_CASE(
    brent_on_the_hertz_ode_recovers_antypov_elliott_damping,
    *boost::unit_test::description(
        "Brent on the Hertz ODE recovers the Antypov-Elliott damping for e = 0.5.")) {
    const double e = 0.5;
    const auto ode_restitution = [](double zeta) {
        return solve_contact_ode(
                   hertz_contact(zeta, OdeDashpotStiffness::tangent, OdeTension::full))
            .restitution_coefficient;
    };
    const double zeta = damping_ratio_for_restitution(ode_restitution, e, 0.0, 0.85);
    const double error = std::abs(zeta - antypov_elliott_alpha(e) / std::sqrt(6.0));
    BOOST_TEST_MESSAGE("Brent zeta (Hertz ODE, e = 0.5): |error| = " << error);
    // e error ~ hertz_ode_rel e, |de/dzeta| ~ 1 near e = 0.5
    BOOST_TEST(error <= hertz_ode_rel);
}

BOOST_AUTO_TEST_CASE(
    brent_throws_on_an_unbracketed_restitution,
    *boost::unit_test::description(
        "an e outside the bracket throws std::invalid_argument naming e; an exception inside the "
        "restitution function reaches the caller unchanged.")) {
    BOOST_CHECK_THROW(damping_ratio_for_restitution(kawaguchi_restitution, 1.5, 0.0, 0.9),
                      std::invalid_argument);
    BOOST_CHECK_THROW(damping_ratio_for_restitution(kawaguchi_restitution, 1e-30, 0.0, 0.9),
                      std::invalid_argument);
    try {
        damping_ratio_for_restitution(kawaguchi_restitution, 0.001, 0.0, 0.5);
        BOOST_ERROR("no exception for an unbracketed e");
    } catch (const std::invalid_argument& error) {
        BOOST_TEST_MESSAGE("unbracketed e: " << error.what());
        BOOST_TEST(std::string(error.what()).rfind("e = 0.001 is outside [", 0) == 0);
    }
    const auto failing = [](double zeta) -> double {
        if (zeta > 0.25) throw std::domain_error("restitution curve failed");
        return 1.0 - zeta;
    };
    BOOST_CHECK_THROW(damping_ratio_for_restitution(failing, 0.6, 0.0, 0.5), std::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(stability)

BOOST_AUTO_TEST_CASE(
    critical_step_matches_the_jury_limit,
    *boost::unit_test::description("the lagged-dashpot limit is omega dt = 2 (sqrt(1 + zeta^2) - "
                                   "zeta) and the time-centred one omega dt = 2.")) {
    const double omega = 2.0 * pi * 1e3;
    Comparison lagged("lagged critical step", 1e-12, 0.0);
    Comparison centred("time-centred critical step", closed_form_rel, 0.0);
    for (double zeta : {0.0, 0.05, 0.3, 1.0, 2.0, 10.0}) {
        lagged.check(central_difference_critical_step(omega, zeta, DampingVelocity::lagged),
                     2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta), at("zeta", zeta));
        centred.check(central_difference_critical_step(omega, zeta, DampingVelocity::time_centred),
                      2.0 / omega, at("zeta", zeta));
    }
}

BOOST_AUTO_TEST_CASE(
    spectral_radius_crosses_one_at_the_limit,
    *boost::unit_test::description(
        "the spectral radius is <= 1 just below the limit and > 1 just above it.")) {
    constexpr double margin = 1e-6;
    const double omega = 1.0;
    for (auto velocity : {DampingVelocity::lagged, DampingVelocity::time_centred}) {
        for (double zeta : {0.0, 0.05, 0.3, 1.0, 2.0, 10.0}) {
            const double limit = central_difference_critical_step(omega, zeta, velocity);
            const double below =
                central_difference_spectral_radius(limit * (1.0 - margin), zeta, velocity);
            const double above =
                central_difference_spectral_radius(limit * (1.0 + margin), zeta, velocity);
            BOOST_TEST(below <= 1.0, "zeta = " << zeta << ": rho below = " << below);
            BOOST_TEST(above > 1.0, "zeta = " << zeta << ": rho above = " << above);
        }
    }
    // without damping the roots sit on the unit circle below the limit
    BOOST_TEST(central_difference_spectral_radius(1.0, 0.0, DampingVelocity::lagged) == 1.0);
}

BOOST_AUTO_TEST_CASE(
    recurrence_grows_above_the_limit_and_stays_bounded_below,
    *boost::unit_test::description("iterating the recurrence itself for 1e4 steps grows above the "
                                   "limit and stays bounded below it (1 % either side).")) {
    constexpr int steps = 10000;
    constexpr double margin = 1e-2;
    constexpr double bounded = 1e2; // max |x| / |x0| allowed below the limit
    constexpr double growing = 1e6; // max |x| / |x0| required above it
    const double omega = 1.0;
    const auto largest_amplitude = [&](double omega_dt, double zeta, DampingVelocity v) {
        double previous = 1.0;
        double current = 1.0; // x0 = x1 = 1
        double largest = 1.0;
        for (int n = 1; n < steps; ++n) {
            double next;
            if (v == DampingVelocity::lagged) {
                // x^{n+1} = 2x^n - x^{n-1} - Omega^2 x^n - 2 zeta Omega (x^n - x^{n-1})
                next = 2.0 * current - previous - omega_dt * omega_dt * current -
                       2.0 * zeta * omega_dt * (current - previous);
            } else {
                // (1 + zeta Omega) x^{n+1} = 2x^n - (1 - zeta Omega) x^{n-1} - Omega^2 x^n
                next = (2.0 * current - (1.0 - zeta * omega_dt) * previous -
                        omega_dt * omega_dt * current) /
                       (1.0 + zeta * omega_dt);
            }
            previous = current;
            current = next;
            largest = std::max(largest, std::abs(current));
        }
        return largest;
    };
    for (auto velocity : {DampingVelocity::lagged, DampingVelocity::time_centred}) {
        for (double zeta : {0.0, 0.1, 0.5, 2.0}) {
            const double limit = central_difference_critical_step(omega, zeta, velocity);
            const double below = largest_amplitude(limit * (1.0 - margin), zeta, velocity);
            const double above = largest_amplitude(limit * (1.0 + margin), zeta, velocity);
            BOOST_TEST(below <= bounded, "zeta = " << zeta << ": max |x| below = " << below);
            BOOST_TEST(above >= growing, "zeta = " << zeta << ": max |x| above = " << above);
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(bad_input)

BOOST_AUTO_TEST_CASE(
    bad_input_throws_invalid_argument,
    *boost::unit_test::description(
        "non-physical arguments throw std::invalid_argument naming the argument.")) {
    BOOST_CHECK_THROW(kawaguchi_restitution(-0.1), std::invalid_argument);
    BOOST_CHECK_THROW(kawaguchi_restitution(1.0), std::invalid_argument);
    BOOST_CHECK_THROW(kawaguchi_restitution(std::nan("")), std::invalid_argument);
    BOOST_CHECK_THROW(linear_full_contact_duration(0.2, 0.0), std::invalid_argument);
    BOOST_CHECK_THROW(linear_no_tension_restitution(-1e-3), std::invalid_argument);
    BOOST_CHECK_THROW(linear_no_tension_contact_duration(0.5, -1.0), std::invalid_argument);
    for (double e : {0.0, -0.2, 1.0 + 1e-12}) {
        BOOST_CHECK_THROW(kawaguchi_damping_ratio(e), std::invalid_argument);
        BOOST_CHECK_THROW(antypov_elliott_alpha(e), std::invalid_argument);
    }
    BOOST_CHECK_THROW(antypov_elliott_restitution(std::sqrt(5.0)), std::invalid_argument);
    BOOST_CHECK_THROW(hertz_impact(0.0, 1.0, 1.0, 1.0), std::invalid_argument);
    BOOST_CHECK_THROW(hertz_impact(1.0, -1.0, 1.0, 1.0), std::invalid_argument);
    BOOST_CHECK_THROW(hertz_impact(1.0, 1.0, 0.0, 1.0), std::invalid_argument);
    BOOST_CHECK_THROW(hertz_impact(1.0, 1.0, 1.0, -1.0), std::invalid_argument);
    for (double nu : {-1.0, 0.5 + 1e-12, 0.7}) {
        BOOST_CHECK_THROW(pfc_hertz_stiffness(hertz_shear_modulus, nu, sphere_radius),
                          std::invalid_argument);
    }
    BOOST_CHECK_THROW(pfc_hertz_stiffness(0.0, 0.3, sphere_radius), std::invalid_argument);
    BOOST_CHECK_THROW(central_difference_critical_step(0.0, 0.1, DampingVelocity::lagged),
                      std::invalid_argument);
    BOOST_CHECK_THROW(central_difference_critical_step(1.0, -0.1, DampingVelocity::lagged),
                      std::invalid_argument);
    BOOST_CHECK_THROW(central_difference_spectral_radius(-1.0, 0.1, DampingVelocity::lagged),
                      std::invalid_argument);

    const ContactOdeInput good = linear_contact(0.2, OdeTension::full);
    auto bad = good;
    bad.mass = 0.0;
    BOOST_CHECK_THROW(solve_contact_ode(bad), std::invalid_argument);
    bad = good;
    bad.stiffness = -1.0;
    BOOST_CHECK_THROW(solve_contact_ode(bad), std::invalid_argument);
    bad = good;
    bad.impact_speed = 0.0;
    BOOST_CHECK_THROW(solve_contact_ode(bad), std::invalid_argument);
    bad = good;
    bad.damping = -0.1;
    BOOST_CHECK_THROW(solve_contact_ode(bad), std::invalid_argument);
    bad = good;
    bad.gravity = -gravity_acceleration;
    BOOST_CHECK_THROW(solve_contact_ode(bad), std::invalid_argument);
    bad = good;
    bad.relative_tolerance = 0.0;
    BOOST_CHECK_THROW(solve_contact_ode(bad), std::invalid_argument);
    bad = good;
    bad.dashpot = OdeDashpot::none; // with damping 0.2
    BOOST_CHECK_THROW(solve_contact_ode(bad), std::invalid_argument);
    bad = good;
    bad.end_variable = static_cast<OdeEndVariable>(2);
    BOOST_CHECK_THROW(solve_contact_ode(bad), std::invalid_argument);

    try {
        kawaguchi_restitution(1.2);
        BOOST_ERROR("no exception for damping_ratio = 1.2");
    } catch (const std::invalid_argument& error) {
        BOOST_TEST(std::string(error.what()) == "damping_ratio = 1.2 is outside [0, 1)");
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_CASE(
    ode_constant_dashpot_against_kawaguchi_and_an_independent_integration,
    *boost::unit_test::description(
        "OdeDashpot::constant (c given, the same at every overlap): on the linear spring it is "
        "the viscous dashpot of zeta = c/(2 sqrt(m k)), e = Kawaguchi; on the Hertz spring e "
        "and the contact duration equal a direct integration of m delta'' = -k_H delta^{3/2} "
        "- c delta' by GSL rk8pd (1e-13) to its end delta = 0.")) {
    ContactOdeInput linear = linear_contact(0.0, OdeTension::full);
    linear.dashpot = OdeDashpot::constant;
    for (double zeta : {0.1, 0.3, 0.6}) {
        linear.damping = 2.0 * zeta * std::sqrt(sphere_mass * linear_stiffness);
        // the linear ODE at rtol 1e-12 against the closed form: hertz_ode_rel (1e-8), the
        // bound of the ODE's global error the viscous tests use
        BOOST_TEST(demefg::verification::within(solve_contact_ode(linear).restitution_coefficient,
                                                kawaguchi_restitution(zeta), hertz_ode_rel,
                                                ode_abs_floor));
    }
    struct HertzDashpot {
        double k, c, m;
    };
    for (double c_ratio : {0.05, 0.2}) { // c / sqrt(m k_H delta_0^{1/2}): a light, a heavier one
        ContactOdeInput hertz = hertz_contact(0.0, OdeDashpotStiffness::tangent, OdeTension::full);
        hertz.dashpot = OdeDashpot::constant;
        const double delta0 =
            std::pow(15.0 * sphere_mass * drop_speed * drop_speed / (16.0 * 0.75 * hertz_stiffness),
                     0.4); // Hertz peak overlap, E* sqrt(R*) = 3/4 k_H
        hertz.damping = c_ratio * std::sqrt(sphere_mass * hertz_stiffness * std::sqrt(delta0));
        const ContactOdeResult r = solve_contact_ode(hertz);
        HertzDashpot law{hertz_stiffness, hertz.damping, sphere_mass};
        gsl_odeiv2_system sys{[](double, const double y[], double f[], void* p) -> int {
                                  const auto& q = *static_cast<HertzDashpot*>(p);
                                  const double d = std::max(y[0], 0.0);
                                  f[0] = y[1];
                                  f[1] = -(q.k * d * std::sqrt(d) + q.c * y[1]) / q.m;
                                  return GSL_SUCCESS;
                              },
                              nullptr, 2, &law};
        const double h = r.contact_duration / 2e4; // fixed steps of rk8pd (order 8)
        std::unique_ptr<gsl_odeiv2_driver, decltype(&gsl_odeiv2_driver_free)> driver(
            gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, h, 1e-13, 1e-13),
            &gsl_odeiv2_driver_free);
        double t = 0.0, y[2] = {0.0, drop_speed};
        // march to the first step past delta = 0 after the peak, then interpolate linearly in
        // the last step: with h = t_c/2e4 the end's time and speed are exact to ~(h/t_c)^2
        double t_prev = 0.0, y_prev[2] = {0.0, drop_speed};
        bool past_peak = false;
        for (int n = 0; n < 200000; ++n) {
            t_prev = t;
            y_prev[0] = y[0];
            y_prev[1] = y[1];
            BOOST_REQUIRE(gsl_odeiv2_driver_apply(driver.get(), &t, t + h, y) == GSL_SUCCESS);
            if (y[1] < 0.0) past_peak = true;
            if (past_peak && y[0] <= 0.0) break;
        }
        const double w = y_prev[0] / (y_prev[0] - y[0]);
        const double t_end = t_prev + w * (t - t_prev);
        const double e_direct = -(y_prev[1] + w * (y[1] - y_prev[1])) / drop_speed;
        // the linear interpolation of the last step: its error ~ (1/2) delta'' h^2 in speed,
        // below 1e-8 V here; 1e-7 relative leaves a margin for rk8pd's own error
        BOOST_TEST(demefg::verification::within(r.restitution_coefficient, e_direct, 1e-7));
        BOOST_TEST(demefg::verification::within(r.contact_duration, t_end, 1e-7));
        BOOST_TEST(r.restitution_coefficient < 1.0);
    }
}
