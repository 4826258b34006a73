// Self-tests of the Timoshenko tip-mass cantilever oracle (oracles/beam/timoshenko_tip_mass):
// without a tip mass it is the bare Timoshenko cantilever (cantilever_frequencies.cpp's
// determinant, written separately); on a slender beam (L/D = 100) it tends to the
// Euler-Bernoulli tip-mass equation (shear and rotary inertia are O((D/L)^2) = 1e-4); its
// modal series of the static tip flexibility tends to L^3/(3 E I) + L/(kappa G A), the
// closed form, from below (every term is positive).
#define BOOST_TEST_MODULE beam_tip_mass_oracles
#include <boost/test/unit_test.hpp>

#include "oracles/beam/cantilever_frequencies.hpp"
#include "oracles/beam/cantilever_tip_mass.hpp"
#include "oracles/beam/timoshenko_tip_mass.hpp"

#include <algorithm>
#include <cmath>

using namespace demefg::oracle;

namespace {

BeamSection beam(double length, double depth) {
    BeamSection b;
    b.length = length;
    b.youngs_modulus = 2.1e8;
    b.shear_modulus = 2.1e8 / 2.6;
    b.density = 2000.0;
    b.area = depth * 0.025;
    b.second_moment = 0.025 * depth * depth * depth / 12.0;
    b.shear_coefficient = rectangular_shear_coefficient(0.3);
    return b;
}

} // namespace

BOOST_AUTO_TEST_CASE(without_a_tip_mass_it_is_the_bare_timoshenko_cantilever,
                     *boost::unit_test::description(
                         "M = 0: the first four frequencies of the thesis beam (1 x 0.2 m) "
                         "equal timoshenko_cantilever_frequencies to 1e-10 relative")) {
    const BeamSection b = beam(1.0, 0.2);
    const auto with = timoshenko_tip_mass_frequencies(b, 0.0, 4);
    const auto bare = timoshenko_cantilever_frequencies(b, 4);
    for (int k = 0; k < 4; ++k)
        BOOST_TEST(std::abs(with[k] / bare[k] - 1.0) < 1e-10);
}

BOOST_AUTO_TEST_CASE(a_slender_beam_tends_to_euler_bernoulli,
                     *boost::unit_test::description(
                         "L/D = 100 with a tip mass of twice the beam's: the first three "
                         "frequencies below the Euler-Bernoulli tip-mass equation's by less than "
                         "twice the first-order correction, the larger of (1/2)(z_k r / L)^2 "
                         "(1 + E / (kappa G)) (a travelling mode's shear and rotary inertia) and "
                         "(3/2)(r / L)^2 E / (kappa G) (half the static shear flexibility, for the "
                         "tip-mass mode), r^2 = I / A")) {
    const BeamSection b = beam(20.0, 0.2);
    const double M = 2.0 * b.density * b.area * b.length;
    const auto t = timoshenko_tip_mass_frequencies(b, M, 3);
    const auto e = tip_mass_cantilever_frequencies(b, M, 3);
    const auto z = tip_mass_cantilever_eigenvalues(2.0, 3);
    const double r2 = b.second_moment / b.area;
    const double shear = 1.0 + b.youngs_modulus / (b.shear_coefficient * b.shear_modulus);
    for (int k = 0; k < 3; ++k) {
        const double slenderness = r2 / (b.length * b.length);
        const double bound = 2.0 * std::max(0.5 * z[k] * z[k] * slenderness * shear,
                                            1.5 * slenderness * (shear - 1.0));
        BOOST_TEST(t[k] < e[k]); // shear and rotary inertia only soften
        BOOST_TEST(1.0 - t[k] / e[k] < bound, "mode " << k + 1 << ": " << 1.0 - t[k] / e[k]
                                                      << " against " << bound);
    }
}

BOOST_AUTO_TEST_CASE(
    the_modal_series_tends_to_the_static_flexibility,
    *boost::unit_test::description(
        "the thesis beam with the 7.85 kg disc: sum_k w_k(L)^2 / (omega_k^2 m_k) over the modes "
        "below the cut-off rises toward L^3/(3 E I) + L/(kappa G A) and is within 1e-3 of it "
        "with all of them (the first mode alone carries above 97 %)")) {
    const BeamSection b = beam(1.0, 0.2);
    const double M = 1000.0 * M_PI * 0.05 * 0.05;
    const auto modes = timoshenko_tip_mass_modes(b, M, 40);
    const double exact = timoshenko_static_tip_flexibility(b);
    double sum = 0.0, previous = 0.0;
    for (const auto& m : modes) {
        sum += m.flexibility;
        BOOST_TEST(sum > previous);
        previous = sum;
    }
    BOOST_TEST(modes.size() >= 3u);
    BOOST_TEST(modes[0].flexibility > 0.97 * exact);
    BOOST_TEST(sum < exact * (1.0 + 1e-12));
    BOOST_TEST(std::abs(sum / exact - 1.0) < 1e-3, "series " << sum << " exact " << exact);
}
