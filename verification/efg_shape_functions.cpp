// EFG shape functions: weight, range search and MLS consistency (label unit).
// Properties of the approximation itself, independent of any boundary-value problem:
// partition of unity, linear reproduction, the derivative identities that follow from them,
// agreement of the two MLS formulations, and derivatives against central differences.
#define BOOST_TEST_MODULE efg_shape_functions
#include <boost/test/unit_test.hpp>

#include "efg/mls_shape.hpp"
#include "efg/weight.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace demefg::efg;

namespace {

constexpr double spacing = 0.25;    // node spacing [m] of the 9 x 7 test grid
constexpr double d_max = 2.5;       // support half-width / spacing: >= 2 rows of nodes each side
constexpr unsigned seed = 20240605; // fixed: the perturbed layout is reproducible

// 9 x 7 nodes on [0, 2] x [0, 1.5]; `perturbed`: interior nodes moved by up to 0.3 spacing
// in each direction (boundary nodes stay on the boundary).
NodeSet test_nodes(bool perturbed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> shift(-0.3 * spacing, 0.3 * spacing);
    std::vector<Eigen::Vector2d> p;
    for (int j = 0; j < 7; ++j)
        for (int i = 0; i < 9; ++i) {
            Eigen::Vector2d x(i * spacing, j * spacing);
            if (perturbed && i > 0 && i < 8 && j > 0 && j < 6)
                x += Eigen::Vector2d(shift(rng), shift(rng));
            p.push_back(x);
        }
    const std::size_t n = p.size();
    return NodeSet(std::move(p), std::vector<double>(n, d_max * spacing),
                   std::vector<double>(n, d_max * spacing));
}

std::vector<Eigen::Vector2d> sample_points(int count) {
    std::mt19937 rng(seed + 1);
    std::uniform_real_distribution<double> ux(0.0, 2.0), uy(0.0, 1.5);
    std::vector<Eigen::Vector2d> x;
    for (int k = 0; k < count; ++k)
        x.emplace_back(ux(rng), uy(rng));
    x.emplace_back(0.0, 0.0); // a corner, where the support is one-sided
    x.emplace_back(2.0, 0.75);
    return x;
}

const MlsOptions orthogonal{MlsFormulation::orthogonal_basis, BasisCoordinates::shifted_scaled};
const MlsOptions moment{MlsFormulation::moment_matrix, BasisCoordinates::shifted_scaled};

// Round-off bound for the sums below: n <= 36 terms of size <= O(1) after a 3x3 solve whose
// condition number is < 1e3 on these layouts, so |error| <~ 1e3 * 36 * 2.2e-16 ~ 1e-11 in the
// worst case; 1e-11 (values) and 1e-11 / spacing (derivatives, which scale as 1/spacing).
constexpr double tol = 1e-11;

} // namespace

BOOST_AUTO_TEST_CASE(
    cubic_spline_weight_is_smooth_and_vanishes_at_the_support_edge,
    *boost::unit_test::description("w(r) of eq. 6.5 (r^3 corrected) is 2/3 at r = 0, C1 at r = 1/2 "
                                   "and vanishes with its slope at r = 1.")) {
    BOOST_TEST(std::abs(cubic_spline(0.0).w - 2.0 / 3.0) <= 1e-15);
    const double e = 1e-12; // one-sided limits at the breakpoint
    BOOST_TEST(std::abs(cubic_spline(0.5 - e).w - cubic_spline(0.5 + e).w) <= 1e-11);
    BOOST_TEST(std::abs(cubic_spline(0.5).w - 1.0 / 6.0) <= 1e-15);
    BOOST_TEST(std::abs(cubic_spline(0.5 - e).dw_dr - cubic_spline(0.5 + e).dw_dr) <= 1e-11);
    BOOST_TEST(std::abs(cubic_spline(1.0).w) <= 1e-15);
    BOOST_TEST(std::abs(cubic_spline(1.0).dw_dr) <= 1e-15);
    BOOST_TEST(cubic_spline(1.0 + e).w == 0.0);
    // With the printed r^4 the outer branch still vanishes at r = 1 but jumps at r = 1/2
    // (1/4 against the inner branch's 1/6); the corrected r^3 is continuous there.
    const double misprint_at_half = 4.0 / 3.0 - 2.0 + 1.0 - (4.0 / 3.0) * std::pow(0.5, 4);
    BOOST_TEST(std::abs(misprint_at_half - cubic_spline(0.5).w) > 0.05);
}

BOOST_AUTO_TEST_CASE(range_search_finds_exactly_the_covering_nodes,
                     *boost::unit_test::description(
                         "the bucket-grid range search returns exactly the nodes whose support "
                         "covers the point (compared with a loop over all nodes).")) {
    const NodeSet nodes = test_nodes(true);
    std::vector<int> found;
    for (const Eigen::Vector2d& x : sample_points(300)) {
        nodes.nodes_covering(x, found);
        std::vector<int> brute;
        for (int I = 0; I < nodes.size(); ++I)
            if (std::abs(x.x() - nodes.position(I).x()) < nodes.support_x(I) &&
                std::abs(x.y() - nodes.position(I).y()) < nodes.support_y(I))
                brute.push_back(I);
        BOOST_TEST(found == brute);
    }
}

BOOST_AUTO_TEST_CASE(
    shape_functions_form_a_partition_of_unity,
    *boost::unit_test::description("sum_I phi_I(x) = 1 (partition of unity) on regular and "
                                   "perturbed nodes, both formulations.")) {
    for (bool perturbed : {false, true}) {
        const NodeSet nodes = test_nodes(perturbed);
        for (const MlsOptions& o : {orthogonal, moment}) {
            const MlsApproximation mls(nodes, o);
            double worst = 0.0;
            for (const Eigen::Vector2d& x : sample_points(200)) {
                const ShapeValues s = mls.evaluate(x);
                double sum = 0.0;
                for (double p : s.phi)
                    sum += p;
                worst = std::max(worst, std::abs(sum - 1.0));
            }
            BOOST_TEST(worst <= tol,
                       "perturbed " << perturbed << ": max |sum phi - 1| = " << worst);
        }
    }
}

BOOST_AUTO_TEST_CASE(
    shape_functions_reproduce_linear_fields,
    *boost::unit_test::description(
        "sum_I phi_I(x) x_I = x and sum_I phi_I(x) y_I = y (linear reproduction).")) {
    for (bool perturbed : {false, true}) {
        const NodeSet nodes = test_nodes(perturbed);
        for (const MlsOptions& o : {orthogonal, moment}) {
            const MlsApproximation mls(nodes, o);
            double worst = 0.0;
            for (const Eigen::Vector2d& x : sample_points(200)) {
                const ShapeValues s = mls.evaluate(x);
                Eigen::Vector2d r = Eigen::Vector2d::Zero();
                for (int a = 0; a < s.size(); ++a)
                    r += s.phi[a] * nodes.position(s.nodes[a]);
                worst = std::max(worst, (r - x).cwiseAbs().maxCoeff());
            }
            // Coordinates are O(2 m): the bound scales with them.
            BOOST_TEST(worst <= 2.0 * tol, "perturbed " << perturbed << ": max error " << worst);
        }
    }
}

BOOST_AUTO_TEST_CASE(shape_function_derivatives_satisfy_the_consistency_identities,
                     *boost::unit_test::description(
                         "sum phi_I,x = 0, sum phi_I,x x_I = 1, sum phi_I,x y_I = 0 and the same "
                         "for y (the derivatives of the two identities above).")) {
    for (bool perturbed : {false, true}) {
        const NodeSet nodes = test_nodes(perturbed);
        for (const MlsOptions& o : {orthogonal, moment}) {
            const MlsApproximation mls(nodes, o);
            double worst = 0.0;
            for (const Eigen::Vector2d& x : sample_points(200)) {
                const ShapeValues s = mls.evaluate(x);
                Eigen::Matrix<double, 2, 3> sums = Eigen::Matrix<double, 2, 3>::Zero();
                for (int a = 0; a < s.size(); ++a) {
                    const Eigen::Vector2d& p = nodes.position(s.nodes[a]);
                    sums.row(0) += s.dphi_dx[a] * Eigen::RowVector3d(1.0, p.x(), p.y());
                    sums.row(1) += s.dphi_dy[a] * Eigen::RowVector3d(1.0, p.x(), p.y());
                }
                Eigen::Matrix<double, 2, 3> expected;
                expected << 0.0, 1.0, 0.0, 0.0, 0.0, 1.0;
                worst = std::max(worst, (sums - expected).cwiseAbs().maxCoeff());
            }
            BOOST_TEST(worst <= 2.0 * tol / spacing, "perturbed " << perturbed << ": " << worst);
        }
    }
}

BOOST_AUTO_TEST_CASE(
    orthogonal_and_moment_formulations_agree_to_round_off,
    *boost::unit_test::description("the orthogonal (Gram-Schmidt) and moment-matrix formulations "
                                   "give the same phi and derivatives to round-off.")) {
    for (bool perturbed : {false, true}) {
        const NodeSet nodes = test_nodes(perturbed);
        const MlsApproximation a(nodes, orthogonal), b(nodes, moment);
        double phi = 0.0, dphi = 0.0;
        for (const Eigen::Vector2d& x : sample_points(200)) {
            const ShapeValues sa = a.evaluate(x), sb = b.evaluate(x);
            BOOST_REQUIRE(sa.nodes == sb.nodes);
            for (int k = 0; k < sa.size(); ++k) {
                phi = std::max(phi, std::abs(sa.phi[k] - sb.phi[k]));
                dphi = std::max(dphi, std::max(std::abs(sa.dphi_dx[k] - sb.dphi_dx[k]),
                                               std::abs(sa.dphi_dy[k] - sb.dphi_dy[k])));
            }
        }
        BOOST_TEST(phi <= tol, "max |phi_orth - phi_moment| = " << phi);
        BOOST_TEST(dphi <= tol / spacing, "max |dphi_orth - dphi_moment| = " << dphi);
    }
}

BOOST_AUTO_TEST_CASE(
    shape_function_derivatives_match_central_differences,
    *boost::unit_test::description("dphi/dx and dphi/dy equal central differences of phi.")) {
    // Step h = 1e-5 support half-widths (6.25e-6 m). Truncation error h^2/6 |phi'''| with
    // |phi'''| ~ 1/d^3 (d = 0.625 m) is ~ 3e-11 / d; round-off eps |phi| / h ~ 4e-11. Both are
    // far below the 1e-7 / spacing tolerance, which still catches any wrong term (an error in
    // one term of the quotient rule is O(1/d)). The spline is C2, so phi''' is bounded.
    const double h = 1e-5 * d_max * spacing;
    for (bool perturbed : {false, true}) {
        const NodeSet nodes = test_nodes(perturbed);
        for (const MlsOptions& o : {orthogonal, moment}) {
            const MlsApproximation mls(nodes, o);
            double worst = 0.0;
            for (const Eigen::Vector2d& x : sample_points(60)) {
                // Keep the stencil inside the domain (one-sided points are covered above).
                const Eigen::Vector2d xc = x.cwiseMax(Eigen::Vector2d(2 * h, 2 * h))
                                               .cwiseMin(Eigen::Vector2d(2.0 - 2 * h, 1.5 - 2 * h));
                const ShapeValues s = mls.evaluate(xc);
                const ShapeValues px = mls.evaluate(xc + Eigen::Vector2d(h, 0));
                const ShapeValues mx = mls.evaluate(xc - Eigen::Vector2d(h, 0));
                const ShapeValues py = mls.evaluate(xc + Eigen::Vector2d(0, h));
                const ShapeValues my = mls.evaluate(xc - Eigen::Vector2d(0, h));
                const auto phi_of = [](const ShapeValues& v, int node) {
                    const auto it = std::find(v.nodes.begin(), v.nodes.end(), node);
                    return it == v.nodes.end() ? 0.0 : v.phi[it - v.nodes.begin()];
                };
                for (int a = 0; a < s.size(); ++a) {
                    const int I = s.nodes[a];
                    const double fdx = (phi_of(px, I) - phi_of(mx, I)) / (2 * h);
                    const double fdy = (phi_of(py, I) - phi_of(my, I)) / (2 * h);
                    worst = std::max(worst, std::max(std::abs(fdx - s.dphi_dx[a]),
                                                     std::abs(fdy - s.dphi_dy[a])));
                }
            }
            BOOST_TEST(worst <= 1e-7 / spacing, "perturbed " << perturbed << ": " << worst);
        }
    }
}

BOOST_AUTO_TEST_CASE(shape_functions_lack_the_kronecker_delta_property,
                     *boost::unit_test::description(
                         "MLS shape functions are not interpolating (phi_I(x_I) != 1), so nodal "
                         "parameters are not nodal displacements (thesis eq. 2.14).")) {
    const NodeSet nodes = test_nodes(false);
    const MlsApproximation mls(nodes, orthogonal);
    const int centre = 3 * 9 + 4;
    const ShapeValues s = mls.evaluate(nodes.position(centre));
    const auto it = std::find(s.nodes.begin(), s.nodes.end(), centre);
    BOOST_REQUIRE(it != s.nodes.end());
    const double own = s.phi[it - s.nodes.begin()];
    // The own weight is the largest but others are positive too: phi_I(x_I) well below 1.
    BOOST_TEST(own < 0.9);
    BOOST_TEST(s.size() > 1);
}

BOOST_AUTO_TEST_CASE(
    regular_grid_with_d_max_2_reproduces_the_b_spline_second_moment,
    *boost::unit_test::description(
        "with d_max = 2 on a regular grid the cubic-spline weight (eq. 6.5, r = |x - x_I| / (2h)) "
        "is the cubic B-spline B(t) = 2/3 - t^2 + |t|^3/2, |t| = |x - x_I|/h <= 1 (and (2 - "
        "|t|)^3/6 up to 2). Away from the boundary B-splines sum to one and reproduce linear "
        "fields, so MLS returns them unchanged, and their second moment is the variance of four "
        "uniform [-h/2, h/2] variables: sum phi_I (x_I - x)^2 = h^2/3 exactly, for every x. The "
        "MLS error of a quadratic is then a constant offset that carries no strain (the "
        "regular-grid superconvergence of the h-convergence study); with d_max = 1.5 the moment "
        "ripples.")) {
    const double h = 1.0; // node spacing [m] of an 11 x 11 grid on [0, 10]^2
    const auto moment_range = [&](double d_max) {
        const NodeSet nodes = regular_node_grid({0, 10, 0, 10}, 11, 11, d_max);
        const MlsApproximation mls(nodes, orthogonal);
        double lo = 1e9, hi = -1e9, slope = 0.0;
        ShapeValues s;
        for (int k = 0; k <= 100; ++k) { // one node period in the interior, 4 <= x <= 5
            const Eigen::Vector2d x(4.0 + 0.01 * k * h, 5.3);
            mls.evaluate(x, s);
            double m2 = 0.0, dm2 = 0.0;
            for (int a = 0; a < s.size(); ++a) {
                const double d = nodes.position(s.nodes[a]).x() - x.x();
                m2 += s.phi[a] * d * d;
                dm2 += s.dphi_dx[a] * d * d; // d/dx of sum phi_I (x_I - x)^2 is this - 0
            }
            lo = std::min(lo, m2);
            hi = std::max(hi, m2);
            slope = std::max(slope, std::abs(dm2));
        }
        return std::array<double, 3>{lo, hi, slope};
    };
    const auto b_spline = moment_range(2.0);
    // Sums of ~16 terms of size <= h^2 after a well-conditioned 3x3 solve: 1e-12 h^2.
    BOOST_TEST(std::abs(b_spline[0] - h * h / 3) <= 1e-12);
    BOOST_TEST(std::abs(b_spline[1] - h * h / 3) <= 1e-12);
    BOOST_TEST(b_spline[2] <= 1e-11 * h);
    const auto narrow = moment_range(1.5);
    BOOST_TEST(narrow[1] - narrow[0] > 0.05 * h * h); // not a B-spline: the moment ripples
}
