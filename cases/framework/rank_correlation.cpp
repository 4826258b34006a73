// Spearman's rank correlation (cases/framework/rank_correlation.hpp).
#include "cases/framework/rank_correlation.hpp"

#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace demefg::cases {

double rank_correlation(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size()) throw std::invalid_argument("rank_correlation: unequal sizes");
    std::vector<double> a, b;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isnan(x[i]) && !std::isnan(y[i])) {
            a.push_back(x[i]);
            b.push_back(y[i]);
        }
    if (a.size() < 3) return std::numeric_limits<double>::quiet_NaN();
    std::vector<double> work(2 * a.size());
    return gsl_stats_spearman(a.data(), 1, b.data(), 1, a.size(), work.data());
}

} // namespace demefg::cases
