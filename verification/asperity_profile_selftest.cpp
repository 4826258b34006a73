// Self-tests of the asperity surface geometry (oracles/asperity/profile.hpp, label unit): the
// closed-form mean and variance of the height profile (the intent of thesis eq. 5.42-5.43)
// against GSL quadrature of h(x), the even-surface formulas against the per-disc sums, and the
// collision angle (eq. 5.44, read in [pi/2, pi]) against the valley's geometry.
#define BOOST_TEST_MODULE asperity_profile_selftest
#include <boost/test/unit_test.hpp>

#include "oracles/asperity/profile.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace demefg::oracle;

namespace {

// A row of unequal discs with unequal gaps (radii 0.03-0.08 m), as a mixed surface.
AsperitySurface uneven_row() {
    AsperitySurface s;
    const double radii[] = {0.05, 0.03, 0.08, 0.045, 0.06, 0.035, 0.07};
    const double gaps[] = {0.0, 0.02, 0.005, 0.04, 0.0, 0.011}; // edge to edge [m]
    double x = radii[0];
    for (int j = 0; j < 7; ++j) {
        if (j > 0) x += radii[j - 1] + gaps[j - 1] + radii[j];
        s.centre_x.push_back(x);
        s.radius.push_back(radii[j]);
    }
    return s;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    even_surface_statistics_match_the_per_period_formulas,
    *boost::unit_test::description(
        "over N - 1 whole periods the per-disc sums equal pi r/(2(2+eta)) and r^2 (4/(3(2+eta)) "
        "- pi^2/(4(2+eta)^2)) to round-off, for r = 0.04-0.07 m and eta = 0-1.")) {
    for (double r : {0.04, 0.05, 0.06, 0.07})
        for (double eta : {0.0, 0.3, 0.5, 1.0}) {
            const ProfileStatistics p = profile_statistics(even_asperity_surface(40, r, eta));
            // Sums of 40 terms divided by a length: a few ulps of the result each.
            BOOST_TEST(p.mean == even_profile_mean(r, eta), boost::test_tools::tolerance(1e-13));
            BOOST_TEST(p.variance == even_profile_variance(r, eta),
                       boost::test_tools::tolerance(1e-12));
            BOOST_TEST(p.length == 39 * (2.0 + eta) * r, boost::test_tools::tolerance(1e-14));
        }
}

BOOST_AUTO_TEST_CASE(
    statistics_match_gsl_quadrature_of_the_height,
    *boost::unit_test::description(
        "the closed forms equal adaptive quadrature (QAGP) of h and h^2 over [x_0, x_{N-1}] to "
        "1e-11 relative, on even rows and on a row of unequal discs and gaps.")) {
    // QAGP is asked for 1e-12 of r_max times the length (about 1e-12 of the mean, which is
    // near r_max/2); the variance is a difference of two such integrals and about 1/4 of the
    // mean square, so 1e-11 relative leaves a factor of 3 at least.
    for (const AsperitySurface& s : {even_asperity_surface(12, 0.05, 0.0),
                                     even_asperity_surface(9, 0.07, 1.0), uneven_row()}) {
        const ProfileStatistics exact = profile_statistics(s);
        const ProfileStatistics quad = profile_statistics_by_quadrature(s);
        BOOST_TEST(quad.mean == exact.mean, boost::test_tools::tolerance(1e-11));
        BOOST_TEST(quad.variance == exact.variance, boost::test_tools::tolerance(1e-11));
    }
}

BOOST_AUTO_TEST_CASE(
    the_mean_falls_with_the_gap_and_rises_with_the_radius,
    *boost::unit_test::description(
        "mean height pi r/(2(2+eta)): touching discs (eta = 0) give pi r/4, the area of a half "
        "disc over its diameter; the variance is positive.")) {
    BOOST_TEST(even_profile_mean(0.05, 0.0) == std::numbers::pi * 0.05 / 4.0,
               boost::test_tools::tolerance(1e-15));
    BOOST_TEST(even_profile_mean(0.05, 1.0) < even_profile_mean(0.05, 0.5));
    BOOST_TEST(even_profile_mean(0.06, 0.5) > even_profile_mean(0.05, 0.5));
    for (double eta : {0.0, 0.5, 1.0, 5.0})
        BOOST_TEST(even_profile_variance(0.05, eta) > 0.0);
}

BOOST_AUTO_TEST_CASE(
    collision_angle_puts_the_disc_on_both_base_discs_of_the_valley,
    *boost::unit_test::description(
        "gamma^c in [pi/2, pi]: the centre at angle gamma^c on disc j's circle of radius r + r_j "
        "is at distance r + r_{j-1} from disc j-1 (to 1e-14 m), on even and uneven rows; the even "
        "formula equals the valley construction; gamma^c rises with the gap and the base "
        "radius.")) {
    const double r = 0.3;
    for (double rb : {0.04, 0.07})
        for (double eta : {0.0, 0.5, 1.0}) {
            const AsperitySurface s = even_asperity_surface(5, rb, eta);
            const double g = even_collision_angle(r, rb, eta);
            BOOST_TEST(g >= std::numbers::pi / 2);
            BOOST_TEST(g <= std::numbers::pi);
            BOOST_TEST(valley_collision_angle(s, 2, r) == g, boost::test_tools::tolerance(1e-14));
        }
    const AsperitySurface u = uneven_row();
    for (int j = 1; j < int(u.size()); ++j) {
        const double g = valley_collision_angle(u, j, r);
        const auto k = std::size_t(j);
        const double px = u.centre_x[k] + (r + u.radius[k]) * std::cos(g);
        const double py = (r + u.radius[k]) * std::sin(g);
        BOOST_TEST(std::hypot(px - u.centre_x[k - 1], py) - (r + u.radius[k - 1]) == 0.0,
                   boost::test_tools::tolerance(1e-14));
        BOOST_TEST(py > 0.0);
    }
    BOOST_TEST(even_collision_angle(r, 0.05, 1.0) > even_collision_angle(r, 0.05, 0.0));
    BOOST_TEST(even_collision_angle(r, 0.07, 0.5) > even_collision_angle(r, 0.04, 0.5));
    // r = 0.3, r_b = 0.05, eta = 0: pi - arccos(1/7) = 98.21 degrees.
    BOOST_TEST(even_collision_angle(r, 0.05, 0.0) * 180.0 / std::numbers::pi == 98.2132,
               boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(bad_geometry_is_refused,
                     *boost::unit_test::description(
                         "overlapping base discs, a valley too wide to touch both discs, a "
                         "negative gap and j out of range are refused with a message.")) {
    AsperitySurface overlap = even_asperity_surface(3, 0.05, 0.0);
    overlap.centre_x[1] -= 0.01;
    BOOST_CHECK_THROW(profile_statistics(overlap), std::invalid_argument);
    BOOST_CHECK_THROW(even_collision_angle(0.3, 0.05, 12.0), std::invalid_argument);
    BOOST_CHECK_THROW(even_profile_mean(0.05, -0.1), std::invalid_argument);
    BOOST_CHECK_THROW(valley_collision_angle(even_asperity_surface(3, 0.05, 0.0), 0, 0.3),
                      std::invalid_argument);
    BOOST_CHECK_THROW(valley_collision_angle(even_asperity_surface(3, 0.05, 20.0), 1, 0.3),
                      std::invalid_argument);
}
