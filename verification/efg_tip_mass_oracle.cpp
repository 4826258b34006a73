// Self-tests of the tip-mass cantilever oracle (label unit): limits of the frequency equation,
// Rayleigh's bound, and the modal step response against beam statics. Every expected value
// comes from theory (textbook roots, asymptotic expansions, P L^3 / (3 E I)), none from a
// previous run of the oracle.
#define BOOST_TEST_MODULE efg_tip_mass_oracle
#include <boost/test/unit_test.hpp>

#include "verification/support/checks.hpp"

#include "oracles/beam/cantilever_frequencies.hpp"
#include "oracles/beam/cantilever_tip_mass.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace demefg::oracle;
using demefg::verification::rejects;

namespace {

/// A steel-like strip, 1 m long: only ratios enter the checks, so the values are arbitrary.
BeamSection strip() {
    BeamSection b;
    b.length = 1.0;
    b.youngs_modulus = 2.1e11;
    b.density = 7800.0;
    b.area = 1e-3;
    b.second_moment = 1e-8;
    return b;
}

double beam_mass(const BeamSection& b) {
    return b.density * b.area * b.length;
}

/// P L^3 / (3 E I): the Euler-Bernoulli static tip deflection under a tip force P.
double static_tip_deflection(const BeamSection& b, double load) {
    return load * b.length * b.length * b.length / (3.0 * b.youngs_modulus * b.second_moment);
}

/// First positive root of tan z = tanh z (cos z sinh z - sin z cosh z = 0), the limit of the
/// second root as mu -> inf (Blevins, Table 8-1, clamped-pinned beam: 3.926602312047919).
constexpr double clamped_pinned_root = 3.926602312047919;

} // namespace

BOOST_AUTO_TEST_CASE(
    tip_mass_roots_without_a_mass_are_the_bare_cantilever_roots,
    *boost::unit_test::description(
        "without a tip mass the roots are the bare cantilever's, 1.875104068711961, "
        "4.694091132974175, 7.854757438237613, 10.99554073487547, and agree with the existing "
        "Euler-Bernoulli oracle (roots and frequencies).")) {
    // Reference roots of 1 + cos z cosh z = 0 to 16 digits (e.g. Blevins, Table 8-1).
    const std::vector<double> textbook{1.875104068711961, 4.694091132974175, 7.854757438237613,
                                       10.99554073487547};
    const auto z = tip_mass_cantilever_eigenvalues(0.0, 6);
    BOOST_TEST_REQUIRE(z.size() == 6u);
    // Brent stops at 1e-14 relative (1.1e-13 absolute at z = 11): 1e-12 leaves a factor 10.
    for (std::size_t k = 0; k < textbook.size(); ++k)
        BOOST_TEST(std::abs(z[k] - textbook[k]) <= 1e-12, "root " << k + 1 << ": " << z[k]);
    // Both oracles refine the same equation to 1e-14 relative: they agree to 1e-13 relative.
    const auto eb = euler_bernoulli_cantilever_eigenvalues(6);
    for (std::size_t k = 0; k < z.size(); ++k)
        BOOST_TEST(std::abs(z[k] - eb[k]) <= 1e-13 * eb[k]);
    const BeamSection b = strip();
    const auto w = tip_mass_cantilever_frequencies(b, 0.0, 6);
    const auto w_eb = euler_bernoulli_cantilever_frequencies(b, 6);
    for (std::size_t k = 0; k < w.size(); ++k) // omega ~ z^2: twice the root tolerance
        BOOST_TEST(std::abs(w[k] - w_eb[k]) <= 3e-13 * w_eb[k]);
}

BOOST_AUTO_TEST_CASE(
    tip_mass_roots_tend_to_the_spring_mass_and_pinned_tip_limits,
    *boost::unit_test::description(
        "a heavy tip mass turns the first mode into a massless spring 3 E I / L^3 under M, z_1 -> "
        "(3 / mu)^(1/4) with relative error -33 / (560 mu), and pins the tip for the others: z_2 "
        "-> 3.9266023120 (tan z = tanh z) with error (cos r + sech r) / (mu r g'(r)).")) {
    // Rayleigh with the exact large-mu shape: z_1^4 = 3 / (mu + 33/140) + O(mu^-3), so
    // z_1 / (3 / mu)^(1/4) - 1 = -(1/4)(33/140) / mu + O(mu^-2) = -(33/560) / mu + O(mu^-2).
    constexpr double first_order = 33.0 / 560.0;
    double previous_error = std::numeric_limits<double>::infinity();
    for (double mu : {10.0, 100.0, 1e3, 1e4, 1e6}) {
        BOOST_TEST_CONTEXT("mu = " << mu) {
            const auto z = tip_mass_cantilever_eigenvalues(mu, 2);
            const double error = std::abs(z[0] / std::pow(3.0 / mu, 0.25) - 1.0);
            BOOST_TEST(error < previous_error); // -> 0 as mu grows
            previous_error = error;
            if (mu >= 100.0) BOOST_TEST(error < 1e-2);
            // The O(mu^-2) remainder is a relative O(1/mu) correction of the first-order term;
            // the 1e-14 root tolerance adds 1e-14 / (0.059 / mu) < 2e-13 mu relative to it.
            BOOST_TEST(std::abs(mu * error / first_order - 1.0) <= 1.0 / mu + 2e-13 * mu);
            // The refined limit (3 / (mu + 33/140))^(1/4) is O(mu^-2) off: 1 / mu^2 bounds it
            // for an O(1) coefficient, plus the root tolerance.
            const double refined = std::pow(3.0 / (mu + 33.0 / 140.0), 0.25);
            BOOST_TEST(std::abs(z[0] / refined - 1.0) <= 1.0 / (mu * mu) + 1e-13);

            // Second root: f(z) / cosh z = cos z + sech z + mu z g(z), g = cos z tanh z - sin z;
            // one Newton step from the root r of g gives z_2 - r = -(cos r + sech r) /
            // (mu r g'(r)) + O(mu^-2), g' = -sin tanh + cos sech^2 - cos.
            const double r = clamped_pinned_root;
            const double sech = 1.0 / std::cosh(r);
            const double dg = -std::sin(r) * std::tanh(r) + std::cos(r) * sech * sech - std::cos(r);
            const double shift = -(std::cos(r) + sech) / (mu * r * dg);
            // Relative O(1/mu) remainder; the root tolerance (4e-14 absolute) is 3e-13 mu of the
            // shift (0.12 / mu).
            BOOST_TEST(std::abs((z[1] - r) / shift - 1.0) <= 1.0 / mu + 1e-12 * mu);
        }
    }
    // The limit itself: at mu = 1e6 the shift 0.12 / mu is 1.2e-7.
    BOOST_TEST(std::abs(tip_mass_cantilever_eigenvalues(1e6, 2)[1] - clamped_pinned_root) <= 2e-7);
}

BOOST_AUTO_TEST_CASE(
    rayleigh_tip_mass_frequency_is_a_tight_upper_bound,
    *boost::unit_test::description(
        "Rayleigh's one-degree model bounds the first frequency from above, within 1.5 % for any "
        "tip mass, and becomes exact, as does the first frequency, at the spring-mass limit sqrt(3 "
        "E I / (M L^3)) as mu -> inf.")) {
    const BeamSection b = strip();
    const double m = beam_mass(b);
    // mu = 0: omega_R / omega_1 = sqrt(3 * 140 / 33) / z_1^2 with the textbook z_1.
    const double z1 = 1.875104068711961;
    const double bare_ratio = std::sqrt(3.0 * 140.0 / 33.0) / (z1 * z1); // 1.01465
    double previous_excess = std::numeric_limits<double>::infinity();
    for (double mu : {0.0, 0.1, 0.5, 1.0, 5.0, 100.0}) {
        BOOST_TEST_CONTEXT("mu = " << mu) {
            const double omega_1 = tip_mass_cantilever_frequencies(b, mu * m, 1)[0];
            const double excess = rayleigh_tip_mass_frequency(b, mu * m) / omega_1 - 1.0;
            // Rayleigh's principle: any admissible shape over-estimates omega_1. The ratio is
            // computed to ~1e-14 (root tolerance twice), so the bound is checked to -1e-13.
            BOOST_TEST(excess >= -1e-13);
            BOOST_TEST(excess <= 0.015);
            // The tip mass dominates more and more of the kinetic energy, where the static
            // shape is exact: the excess falls monotonically with mu.
            BOOST_TEST(excess < previous_excess);
            previous_excess = excess;
            if (mu == 0.0) BOOST_TEST(std::abs(excess - (bare_ratio - 1.0)) <= 1e-13);
            // The shape error is O(1/mu), the frequency error second order in it: 1 / mu^2
            // bounds it for an O(1) coefficient (same 1e-13 floor as above).
            if (mu >= 1.0) BOOST_TEST(excess <= 1.0 / (mu * mu) + 1e-13);
        }
    }
    // Both tend to sqrt(k / M), k = 3 E I / L^3: omega_R exactly as sqrt(M / (M + 33/140 m)),
    // omega_1 to the same first order 1 - (33/140) / (2 mu).
    const double mu = 1e6;
    const double L = b.length;
    const double spring_mass =
        std::sqrt(3.0 * b.youngs_modulus * b.second_moment / (mu * m * L * L * L));
    const double omega_1 = tip_mass_cantilever_frequencies(b, mu * m, 1)[0];
    const double omega_r = rayleigh_tip_mass_frequency(b, mu * m);
    // Same formula rearranged: a few ulps.
    BOOST_TEST(std::abs(omega_r / spring_mass - std::sqrt(mu / (mu + 33.0 / 140.0))) <= 1e-14);
    // Next term O(mu^-2) = 1e-12; the root tolerance adds 2e-14.
    BOOST_TEST(std::abs(omega_1 / spring_mass - (1.0 - 33.0 / 280.0 / mu)) <= 1e-11);
}

BOOST_AUTO_TEST_CASE(
    tip_mass_static_series_converges_to_beam_statics,
    *boost::unit_test::description(
        "the modal series of the static tip deflection converges to P L^3 / (3 E I) for any tip "
        "mass (within 1e-5 with 20 modes), and for the bare cantilever its remainder is exactly "
        "sum_{k > n} 12 / z_k^4, the k^-4 tail with z_k = (k - 1/2) pi.")) {
    const BeamSection b = strip();
    const double m = beam_mass(b);
    const double load = 250.0;
    const double exact = static_tip_deflection(b, load);
    for (double mu : {0.0, 0.1, 1.0, 5.0, 100.0}) {
        BOOST_TEST_CONTEXT("mu = " << mu) {
            const double s10 = tip_mass_static_tip_deflection(b, mu * m, load, 10);
            const double s20 = tip_mass_static_tip_deflection(b, mu * m, load, 20);
            // Every term is positive (P > 0), so the partial sums rise towards the limit; the
            // 1e-12 quadrature tolerance per modal mass allows 1e-12 above it.
            BOOST_TEST(s10 < s20);
            BOOST_TEST(s20 <= exact * (1.0 + 1e-12));
            // The bare tail sum_{k > 20} 12 / z_k^4 is 5.1e-6; the tip mass only shrinks the
            // tip amplitude of the higher modes.
            BOOST_TEST(std::abs(s20 / exact - 1.0) <= 1e-5);
        }
    }
    // mu = 0: phi_k(L)^2 = 4 and int_0^1 phi_k^2 = 1 (Blevins, Table 8-1 normalisation), so the
    // k-th term is 12 / z_k^4 of the exact value and the remainder after n modes is the tail
    // below; z_k = (k - 1/2) pi + O(exp(-z_k)) is exact to 1e-7 relative from k = 6 on.
    for (int n : {5, 10, 20}) {
        double tail = 0.0;
        for (int k = 200000; k > n; --k) // backwards: small terms first
            tail += 12.0 / std::pow((k - 0.5) * std::numbers::pi, 4);
        const double remainder = 1.0 - tip_mass_static_tip_deflection(b, 0.0, load, n) / exact;
        // 1e-12 quadrature and round-off in 1 - s / exact (1e-16) against tails of 3e-4 ...
        // 5e-6; the truncated tail beyond k = 2e5 is 4e-18.
        BOOST_TEST(std::abs(remainder / tail - 1.0) <= 1e-5, "n = " << n << ": " << remainder);
    }
}

BOOST_AUTO_TEST_CASE(
    tip_mass_step_response_oscillates_about_the_static_deflection,
    *boost::unit_test::description(
        "under a suddenly applied tip force the tip starts at rest from zero, oscillates about the "
        "static deflection (its time average over many first-mode periods), and peaks at between "
        "1.9 and 2 times it in the first period (dynamic amplification 2 for one mode).")) {
    const BeamSection b = strip();
    const double tip_mass = 1.0 * beam_mass(b); // mu = 1
    const double load = 250.0;
    const int modes = 20;
    const double exact = static_tip_deflection(b, load);
    const double series = tip_mass_static_tip_deflection(b, tip_mass, load, modes);

    // 1 - cos(0) = 0 in every term.
    BOOST_TEST(tip_mass_step_response(b, tip_mass, load, 0.0, modes) == 0.0);

    // Time average by the midpoint rule over N first-mode periods, h = T_1 / n_h. For
    // sum_k a_k (1 - cos omega_k t) the discrete mean of cos(omega_k t_j) is exactly
    // sin(omega_k T) / (2 M sin(omega_k h / 2)), so |mean - series| <= series * max_k of that
    // (sum a_k = series): zero for k = 1, small unless a mode aliases, which the bound exposes.
    const auto omega = tip_mass_cantilever_frequencies(b, tip_mass, modes);
    const int periods = 50, per_period = 100, samples = periods * per_period;
    const double h = 2.0 * std::numbers::pi / omega[0] / per_period;
    const double T = samples * h;
    double bound = 0.0;
    for (double w : omega)
        bound =
            std::max(bound, std::abs(std::sin(w * T) / (2.0 * samples * std::sin(0.5 * w * h))));
    BOOST_TEST_REQUIRE(bound < 1e-3); // the sampling is fine enough to mean something
    double sum = 0.0;
    for (int j = 0; j < samples; ++j)
        sum += tip_mass_step_response(b, tip_mass, load, (j + 0.5) * h, modes);
    const double mean = sum / samples;
    // Plus round-off of 5000 summed values (1e-12 relative).
    BOOST_TEST(std::abs(mean - series) <= (bound + 1e-12) * series,
               "mean / series - 1 = " << mean / series - 1 << ", bound " << bound);
    BOOST_TEST(std::abs(mean / exact - 1.0) <= bound + 1e-5); // and the series is exact to 1e-5

    // Peak over the first period (including t = T_1 / 2): at most 2 sum a_k < 2 P L^3 / (3 E I)
    // since 1 - cos <= 2, at least 2 a_1, and a_1 dominates for mu = 1 (Rayleigh is within
    // 0.1 %: the static shape, hence the first mode, carries nearly all the tip flexibility).
    const int points = 2000;
    double peak = 0.0, lowest = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= points; ++j) {
        const double t = j * (2.0 * std::numbers::pi / omega[0]) / points;
        const double w = tip_mass_step_response(b, tip_mass, load, t, modes);
        peak = std::max(peak, w);
        lowest = std::min(lowest, w);
    }
    BOOST_TEST(lowest >= 0.0); // every term a_k (1 - cos) >= 0
    BOOST_TEST(peak >= 1.9 * exact, "peak / static = " << peak / exact);
    BOOST_TEST(peak <= 2.0 * exact, "peak / static = " << peak / exact);
}

BOOST_AUTO_TEST_CASE(
    tip_mass_oracle_refuses_bad_input,
    *boost::unit_test::description(
        "non-physical input is refused with std::invalid_argument naming the parameter.")) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const BeamSection good = strip();
    for (double mu : {-1e-3, nan, inf})
        rejects([&] { tip_mass_cantilever_eigenvalues(mu, 3); }, {"mass_ratio"});
    for (int count : {0, -2}) {
        rejects([&] { tip_mass_cantilever_eigenvalues(1.0, count); }, {"count"});
        rejects([&] { tip_mass_cantilever_frequencies(good, 1.0, count); }, {"count"});
    }
    const auto with = [&](double BeamSection::*field, double value) {
        BeamSection b = good;
        b.*field = value;
        return b;
    };
    const std::vector<std::pair<double BeamSection::*, std::string>> fields{
        {&BeamSection::length, "length"},
        {&BeamSection::youngs_modulus, "youngs_modulus"},
        {&BeamSection::density, "density"},
        {&BeamSection::area, "area"},
        {&BeamSection::second_moment, "second_moment"}};
    for (const auto& [field, name] : fields)
        for (double value : {0.0, -1.0, nan}) {
            const BeamSection b = with(field, value);
            BOOST_TEST_CONTEXT(name << " = " << value) {
                rejects([&] { tip_mass_cantilever_frequencies(b, 1.0, 2); }, {name});
                rejects([&] { rayleigh_tip_mass_frequency(b, 1.0); }, {name});
                rejects([&] { tip_mass_static_tip_deflection(b, 1.0, 1.0, 2); }, {name});
                rejects([&] { tip_mass_step_response(b, 1.0, 1.0, 0.1, 2); }, {name});
            }
        }
    for (double M : {-1.0, nan, inf}) {
        rejects([&] { tip_mass_cantilever_frequencies(good, M, 2); }, {"tip_mass"});
        rejects([&] { rayleigh_tip_mass_frequency(good, M); }, {"tip_mass"});
        rejects([&] { tip_mass_static_tip_deflection(good, M, 1.0, 2); }, {"tip_mass"});
        rejects([&] { tip_mass_step_response(good, M, 1.0, 0.1, 2); }, {"tip_mass"});
    }
    for (int modes : {0, -1}) {
        rejects([&] { tip_mass_static_tip_deflection(good, 1.0, 1.0, modes); }, {"modes"});
        rejects([&] { tip_mass_step_response(good, 1.0, 1.0, 0.1, modes); }, {"modes"});
    }
    for (double t : {-1e-9, nan, inf})
        rejects([&] { tip_mass_step_response(good, 1.0, 1.0, t, 2); }, {"time"});
    for (double P : {nan, inf}) {
        rejects([&] { tip_mass_static_tip_deflection(good, 1.0, P, 2); }, {"load"});
        rejects([&] { tip_mass_step_response(good, 1.0, P, 0.1, 2); }, {"load"});
    }
    // The boundary values are allowed: no tip mass, t = 0, one mode, a negative (upward) load.
    BOOST_CHECK_NO_THROW(tip_mass_step_response(good, 0.0, -1.0, 0.0, 1));
}
