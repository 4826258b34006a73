// Spearman's rank correlation of two samples (GSL gsl_stats_spearman: Pearson's correlation of
// the ranks, ties given their mean rank): +1 or -1 for a strictly monotonic relation, near 0
// for none. Pairs with a NaN on either side are left out; NaN if fewer than 3 pairs remain.
#pragma once

#include <vector>

namespace demefg::cases {

double rank_correlation(const std::vector<double>& x, const std::vector<double>& y);

} // namespace demefg::cases
