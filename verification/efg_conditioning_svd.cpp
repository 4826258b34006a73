// The EFG conditioning figure against a direct SVD (label verification). The kernel reports
// the raw-coordinate moment matrix's 2-norm condition number from the factors of
// A = M A_s M^T (core/efg/mls_shape.cpp), so that it does not saturate at 1/eps; here the raw
// matrix A = sum_I w_I p(x_I) p(x_I)^T, p = [1, x, y], is formed directly from the covering
// nodes and weights the evaluation returns and its condition number sigma_max/sigma_min taken
// from Eigen's Jacobi SVD. The efg.conditioning study checks only the growth rate of the
// figure (X^4), which a constant factor in it leaves unchanged.
#define BOOST_TEST_MODULE efg_conditioning_svd
#include <boost/test/unit_test.hpp>

#include "efg/mls_shape.hpp"
#include "efg/nodes.hpp"

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <vector>

using namespace demefg::efg;

BOOST_AUTO_TEST_CASE(
    raw_condition_number_matches_a_direct_svd,
    *boost::unit_test::description(
        "the raw-coordinate moment matrix's condition number the kernel reports equals "
        "sigma_max/sigma_min of the matrix formed directly from the covering nodes, by Jacobi "
        "SVD, to 1e3 u cond (the round-off of forming and factoring it) on a 5 x 5 grid of "
        "spacing 0.25 m moved to X = 0, 1, 3, 10 m, at nine points each")) {
    const double h = 0.25;
    constexpr double u = std::numeric_limits<double>::epsilon();
    double worst = 0.0, largest = 0.0;
    for (double X : {0.0, 1.0, 3.0, 10.0}) {
        std::vector<Eigen::Vector2d> pos;
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i)
                pos.emplace_back(X + i * h, X + j * h);
        const NodeSet nodes(pos, std::vector<double>(25, 2.0 * h),
                            std::vector<double>(25, 2.0 * h));
        const MlsApproximation mls(nodes, {MlsFormulation::moment_matrix, BasisCoordinates::raw});
        for (double fx : {0.13, 0.5, 0.91})
            for (double fy : {0.07, 0.44, 0.83}) {
                const Eigen::Vector2d x(X + 4 * h * fx, X + 4 * h * fy);
                const ShapeValues s = mls.evaluate(x);
                Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
                for (int k = 0; k < s.size(); ++k) {
                    const Eigen::Vector2d xi = nodes.position(s.nodes[std::size_t(k)]);
                    const Eigen::Vector3d p(1.0, xi.x(), xi.y());
                    a += s.weight[std::size_t(k)] * p * p.transpose();
                }
                const Eigen::Vector3d sigma = Eigen::JacobiSVD<Eigen::Matrix3d>(a).singularValues();
                const double direct = sigma(0) / sigma(2);
                // Forming A (<= 25 terms) and the SVD each err by a few u ||A|| absolutely, so
                // sigma_min, and the ratio, by ~ n u cond relatively: 1e3 u cond covers n = 25.
                const double error = std::abs(s.condition_number - direct) / direct;
                BOOST_TEST(error <= 1e3 * u * direct,
                           "at X = " << X << ", x = (" << x.x() << ", " << x.y() << "): kernel "
                                     << s.condition_number << ", SVD " << direct);
                worst = std::max(worst, error);
                largest = std::max(largest, direct);
            }
    }
    BOOST_TEST_MESSAGE("largest condition number " << largest << ", worst relative difference "
                                                   << worst);
    BOOST_TEST(largest > 1e4); // the sweep reaches the ill-conditioned range it is about
}
