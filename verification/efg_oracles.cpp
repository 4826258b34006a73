// Self-tests of the EFG oracles (label unit): limits and internal consistency, no kernel code.
#define BOOST_TEST_MODULE efg_oracles
#include <boost/test/unit_test.hpp>

#include "oracles/beam/cantilever_euler_bernoulli.hpp"
#include "oracles/beam/cantilever_frequencies.hpp"
#include "oracles/beam/cantilever_timoshenko.hpp"
#include "oracles/integrators/newmark_amplification.hpp"

#include <cmath>

using namespace demefg::oracle;

namespace {
void check_timoshenko_goodier(bool plane_strain) {
    CantileverBeam b; // L = 48, D = 12, E = 3e7, nu = 0.3, P = 1000
    b.plane_strain = plane_strain;
    const double E = b.youngs_modulus, nu = b.poisson_ratio, G = E / (2 * (1 + nu));
    // sigma_xx = c (eps_xx + r eps_yy), sigma_yy = c (eps_yy + r eps_xx), tau = G gamma:
    // plane stress c = E/(1 - nu^2), r = nu; plane strain c = E(1 - nu)/((1 + nu)(1 - 2 nu)),
    // r = nu/(1 - nu) (textbook D matrices, independent of the oracle's E', nu' substitution).
    const double c = plane_strain ? E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) : E / (1 - nu * nu);
    const double r = plane_strain ? nu / (1 - nu) : nu;
    for (double x : {0.0, 7.0, 30.0, 48.0})
        for (double y : {-6.0, -2.5, 0.0, 4.0}) {
            const auto g = timoshenko_goodier_displacement_gradient(b, x, y);
            const auto s = timoshenko_goodier_stress(b, x, y);
            // Stresses are O(P L D / I) ~ 4e3 Pa; 1e-9 relative is round-off.
            const double scale = 1e-9 * b.load * b.length * b.depth / b.second_moment();
            BOOST_TEST(std::abs(c * (g[0] + r * g[3]) - s[0]) <= scale);
            BOOST_TEST(std::abs(c * (g[3] + r * g[0]) - s[1]) <= scale);
            BOOST_TEST(std::abs(G * (g[1] + g[2]) - s[2]) <= scale);
            // Gradient against central differences of the displacement (step 1e-4 m: the
            // field is cubic, so the truncation error 1e-8 |u'''| is far below the 1e-6 bound).
            const double h = 1e-4;
            const auto up = timoshenko_goodier_displacement(b, x + h, y);
            const auto um = timoshenko_goodier_displacement(b, x - h, y);
            BOOST_TEST(std::abs((up[1] - um[1]) / (2 * h) - g[2]) <= 1e-6 * std::abs(g[2]) + 1e-12);
            // Equilibrium d sigma_xx/dx + d tau_xy/dy = 0 (both linear/quadratic: exact FD).
            const auto sxp = timoshenko_goodier_stress(b, x + h, y),
                       sxm = timoshenko_goodier_stress(b, x - h, y);
            const auto syp = timoshenko_goodier_stress(b, x, y + h),
                       sym = timoshenko_goodier_stress(b, x, y - h);
            BOOST_TEST(std::abs((sxp[0] - sxm[0]) / (2 * h) + (syp[2] - sym[2]) / (2 * h)) <=
                       1e-6 * scale / 1e-9);
        }
    // Simpson on the parabola is exact.
    const double D = b.depth;
    const double shear = D / 6 *
                         (timoshenko_goodier_stress(b, b.length, -D / 2)[2] +
                          4 * timoshenko_goodier_stress(b, b.length, 0)[2] +
                          timoshenko_goodier_stress(b, b.length, D / 2)[2]);
    BOOST_TEST(std::abs(shear * b.thickness - b.load) <= 1e-9 * b.load);
}
} // namespace

BOOST_AUTO_TEST_CASE(
    timoshenko_goodier_solution_is_consistent_and_in_equilibrium,
    *boost::unit_test::description("the T&G stresses follow from the T&G displacements by Hooke's "
                                   "law (plane stress, and plane strain with its own D matrix), "
                                   "satisfy equilibrium, and the end shear integrates to P.")) {
    for (bool plane_strain : {false, true})
        BOOST_TEST_CONTEXT("plane_strain " << plane_strain) {
            check_timoshenko_goodier(plane_strain);
        }
}

BOOST_AUTO_TEST_CASE(
    timoshenko_goodier_poisson_ratio_range_depends_on_the_plane_condition,
    *boost::unit_test::description(
        "plane strain refuses nu = 0.5 (incompressible: D is singular), plane stress not.")) {
    CantileverBeam b;
    b.poisson_ratio = 0.5;
    BOOST_CHECK_NO_THROW(timoshenko_goodier_displacement(b, 1.0, 1.0));
    b.plane_strain = true;
    BOOST_CHECK_THROW(timoshenko_goodier_displacement(b, 1.0, 1.0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(
    timoshenko_goodier_tip_deflection_adds_shear_to_euler_bernoulli,
    *boost::unit_test::description("the T&G tip deflection exceeds Euler-Bernoulli by the shear "
                                   "term (4 + 5 nu) D^2/(8 L^2).")) {
    const CantileverBeam b;
    const EulerBernoulliBeam e{b.length, b.youngs_modulus, b.second_moment()};
    const double ratio = timoshenko_goodier_displacement(b, b.length, 0)[1] /
                         euler_bernoulli_tip_deflection(e, b.load);
    const double shear = (4 + 5 * b.poisson_ratio) * b.depth * b.depth / (8 * b.length * b.length);
    BOOST_TEST(std::abs(ratio - 1 - shear) <= 1e-12);
}

BOOST_AUTO_TEST_CASE(
    euler_bernoulli_cantilever_roots_are_the_textbook_values,
    *boost::unit_test::description(
        "Euler-Bernoulli cantilever roots are the textbook values 1.8751, 4.6941, 7.8548.")) {
    const auto z = euler_bernoulli_cantilever_eigenvalues(3);
    // Tabulated to 6 digits (e.g. Blevins, Formulas for Natural Frequency, Table 8-1).
    BOOST_TEST(std::abs(z[0] - 1.875104) <= 1e-6);
    BOOST_TEST(std::abs(z[1] - 4.694091) <= 1e-6);
    BOOST_TEST(std::abs(z[2] - 7.854757) <= 1e-6);
}

BOOST_AUTO_TEST_CASE(
    timoshenko_frequencies_tend_to_euler_bernoulli_for_slender_beams,
    *boost::unit_test::description(
        "Timoshenko frequencies approach Euler-Bernoulli for a slender beam and lie below.")) {
    for (double depth : {0.2, 0.01}) {
        BeamSection s;
        s.length = 1.0;
        s.youngs_modulus = 2.1e8;
        s.shear_modulus = 2.1e8 / 2.6;
        s.density = 2000;
        s.area = depth * 0.025;
        s.second_moment = 0.025 * depth * depth * depth / 12;
        s.shear_coefficient = rectangular_shear_coefficient(0.3);
        const auto eb = euler_bernoulli_cantilever_frequencies(s, 3);
        const auto tb = timoshenko_cantilever_frequencies(s, 3);
        for (int k = 0; k < 3; ++k) {
            BOOST_TEST(tb[k] < eb[k]);
            // Correction ~ (b_k r)^2 (1 + E/(kappa G)) / 2 with r = D / sqrt(12): for D/L = 0.01
            // and mode 3 that is ~1.0e-3, so 2e-3 bounds it.
            if (depth < 0.1) BOOST_TEST(std::abs(tb[k] / eb[k] - 1) <= 2e-3);
        }
    }
}

BOOST_AUTO_TEST_CASE(
    newmark_amplification_matches_known_limits,
    *boost::unit_test::description(
        "average acceleration is non-dissipative with period error ~ Omega^2/12; (1.5, 0.8) damps "
        "with xi ~ (gamma - 1/2) Omega / 2; both unconditionally stable.")) {
    // Omega >= 1e-2: as Omega -> 0 the principal pair coalesces into a defective double
    // eigenvalue 1, and the computed phase carries an error ~ eps / Omega relative to the
    // O(Omega^2) elongation (2.7e-3 relative at Omega = 1e-3).
    for (double w : {1e-2, 3e-2, 0.1}) {
        const auto a = newmark_spectrum(0.5, 0.25, w);
        BOOST_TEST(std::abs(a.spectral_radius - 1) <= 1e-14);
        // Next term of the expansion is O(Omega^4): relative tolerance Omega^2.
        BOOST_TEST(std::abs(a.period_elongation / (w * w / 12) - 1) <= w * w + 1e-6);
        const auto b = newmark_spectrum(1.5, 0.8, w);
        BOOST_TEST(std::abs(b.algorithmic_damping_ratio / ((1.5 - 0.5) * w / 2) - 1) <=
                   2 * w + 1e-6);
    }
    for (double w : {1.0, 10.0, 1e3}) {
        BOOST_TEST(newmark_spectrum(0.5, 0.25, w).spectral_radius <= 1 + 1e-12);
        BOOST_TEST(newmark_spectrum(1.5, 0.8, w).spectral_radius < 1);
    }
    // Central difference (1/2, 0) is unstable beyond Omega = 2.
    BOOST_TEST(newmark_spectrum(0.5, 0.0, 2.1).spectral_radius > 1);
    BOOST_TEST(newmark_spectrum(0.5, 0.0, 1.9).spectral_radius <= 1 + 1e-12);
}
