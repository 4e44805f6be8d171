#pragma once

#include <vector>

namespace appear {

// Small statistics over samples, in double. Empty input gives 0 (documented, never NaN).

double mean(const std::vector<double>& v);
// Weighted mean; weights >= 0, all-zero weights fall back to the plain mean.
double weightedMean(const std::vector<double>& v, const std::vector<double>& w);
// Weighted quantile q in [0, 1]: the smallest value whose cumulative weight reaches q.
double weightedQuantile(std::vector<double> v, std::vector<double> w, double q);
// Pearson correlation; 0 if either side has no variance.
double pearson(const std::vector<double>& x, const std::vector<double>& y);
// Spearman rank correlation (average ranks for ties); 0 if either side is constant.
double spearman(const std::vector<double>& x, const std::vector<double>& y);
// Ranks 1..n with ties averaged.
std::vector<double> ranks(const std::vector<double>& v);

}  // namespace appear
