#include <appear/manifold/codebook.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {
namespace {

int bitsOfCount(size_t n) {
    for (int b = 1; b <= 16; ++b)
        if (size_t(1) << b == n) return b;
    return -1;
}

std::vector<double> midpoints(const std::vector<double>& levels) {
    std::vector<double> t(levels.size() - 1);
    for (size_t i = 0; i + 1 < levels.size(); ++i) t[i] = 0.5 * (levels[i] + levels[i + 1]);
    return t;
}

}  // namespace

ScalarCodebook::ScalarCodebook(std::vector<double> levels) : m_levels(std::move(levels)) {
    m_bits = bitsOfCount(m_levels.size());
    if (m_bits < 0)
        throw InputError("codebook: " + std::to_string(m_levels.size()) +
                         " levels; a codebook has 2^bits levels, bits 1..16");
    for (size_t i = 0; i < m_levels.size(); ++i) {
        if (!std::isfinite(m_levels[i]))
            throw InputError("codebook: level " + std::to_string(i) + " is not finite");
        if (i > 0 && m_levels[i] < m_levels[i - 1])
            throw InputError("codebook: the levels do not ascend at " + std::to_string(i));
    }
    m_thresholds = midpoints(m_levels);
    // The grid for code(): 4 cells per level over [first, last threshold]; cell g starts with
    // the number of thresholds at or below its left edge. Degenerate spans get one cell.
    const double lo = m_thresholds.front(), span = m_thresholds.back() - lo;
    const size_t cells = span > 0 ? 4 * m_levels.size() : 1;
    m_gridScale = span > 0 ? double(cells) / span : 0.0;
    m_grid.resize(cells);
    size_t c = 0;
    for (size_t g = 0; g < cells; ++g) {
        const double edge = lo + double(g) / (span > 0 ? m_gridScale : 1.0);
        while (c < m_thresholds.size() && edge >= m_thresholds[c]) ++c;
        m_grid[g] = uint16_t(std::min(c, m_thresholds.size() - 1));
    }
}

ScalarCodebook ScalarCodebook::fit(std::span<const float> values, std::span<const float> weights,
                                   int bits, const CodebookPrior& prior) {
    if (bits < 1 || bits > 16)
        throw InputError("codebook: bits must be in [1, 16], got " + std::to_string(bits));
    if (!weights.empty()) APPEAR_CHECK_EQ(weights.size(), values.size());  // one per value
    const size_t levels = size_t(1) << bits;
    // Usable samples, sorted by value, with prefix sums of weight and weight x value in double
    // (hundreds of thousands of terms).
    std::vector<std::pair<float, float>> s;
    s.reserve(values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        const float w = weights.empty() ? 1.0f : weights[i];
        if (std::isfinite(values[i]) && std::isfinite(w) && w > 0.0f) s.emplace_back(values[i], w);
    }
    if (s.empty()) return ScalarCodebook(std::vector<double>(levels, 0.0));
    std::sort(s.begin(), s.end());
    // The prior: uniformShare of the total weight spread evenly over [lo, hi] as a comb of
    // points, dense enough (>= 4 per level) that Lloyd sees it as a density.
    if (prior.uniformShare > 0.0) {
        double tw = 0;
        for (const auto& p : s) tw += double(p.second);
        const double share = std::min(prior.uniformShare, 0.95);
        const double lo = std::isfinite(prior.lo) ? prior.lo : double(s.front().first);
        const double hi = std::isfinite(prior.hi) ? prior.hi : double(s.back().first);
        const size_t m = std::max<size_t>(64, 4 * levels);
        const float w = float(share / (1.0 - share) * tw / double(m));
        for (size_t k = 0; k < m; ++k)
            s.emplace_back(float(lo + (hi - lo) * (double(k) + 0.5) / double(m)), w);
        std::sort(s.begin(), s.end());
    }
    std::vector<double> x(s.size()), W(s.size() + 1, 0.0), WX(s.size() + 1, 0.0);
    for (size_t i = 0; i < s.size(); ++i)
        x[i] = s[i].first, W[i + 1] = W[i] + s[i].second,
        WX[i + 1] = WX[i] + double(s[i].second) * x[i];
    const double total = W.back(), range = x.back() - x.front();
    // Start at the weighted quantiles (cell centres of equal mass), then Lloyd iterations: each
    // level moves to its cell's centroid. Stops when no level moves by 1e-9 of the range.
    std::vector<double> level(levels);
    for (size_t k = 0; k < levels; ++k) {
        const double target = (double(k) + 0.5) / double(levels) * total;
        const size_t i = size_t(std::lower_bound(W.begin() + 1, W.end(), target) - (W.begin() + 1));
        level[k] = x[std::min(i, x.size() - 1)];
    }
    for (int iter = 0; iter < 300; ++iter) {
        const std::vector<double> thr = midpoints(level);
        double moved = 0;
        size_t begin = 0;
        for (size_t k = 0; k < levels; ++k) {
            const size_t end =
                k + 1 < levels
                    ? size_t(std::upper_bound(x.begin() + long(begin), x.end(), thr[k]) - x.begin())
                    : x.size();
            const double w = W[end] - W[begin];
            if (w > 0) {
                const double c = (WX[end] - WX[begin]) / w;
                moved = std::max(moved, std::abs(c - level[k]));
                level[k] = c;
            }
            begin = end;
        }
        // Centroids of ordered cells ascend, but guard against rounding reordering equal ones.
        std::sort(level.begin(), level.end());
        if (!(moved > 1e-9 * range)) break;
    }
    return ScalarCodebook(std::move(level));
}

std::vector<ScalarCodebook> fitGiven(std::span<const uint16_t> firstCodes, int firstLevels,
                                     std::span<const float> values, std::span<const float> weights,
                                     int bits, const CodebookPrior& prior, CellPrior cellRange) {
    APPEAR_CHECK_EQ(firstCodes.size(), values.size());  // one first code per value
    if (!weights.empty()) APPEAR_CHECK_EQ(weights.size(), values.size());
    const ScalarCodebook pooled = ScalarCodebook::fit(values, weights, bits, prior);
    CodebookPrior cellPrior = prior;
    if (cellRange == CellPrior::PooledRange &&
        !(std::isfinite(cellPrior.lo) && std::isfinite(cellPrior.hi))) {
        double lo = 1e300, hi = -1e300;
        for (size_t i = 0; i < values.size(); ++i)
            if (std::isfinite(values[i]))
                lo = std::min(lo, double(values[i])), hi = std::max(hi, double(values[i]));
        if (lo <= hi) cellPrior.lo = lo, cellPrior.hi = hi;
    }
    const size_t cells = size_t(firstLevels);
    std::vector<std::vector<float>> v(cells), w(cells);
    for (size_t i = 0; i < values.size(); ++i) {
        const size_t c = std::min<size_t>(firstCodes[i], size_t(firstLevels) - 1);
        v[c].push_back(values[i]), w[c].push_back(weights.empty() ? 1.0f : weights[i]);
    }
    std::vector<ScalarCodebook> out(size_t(firstLevels), pooled);
    const size_t needed = size_t(kMinSamplesPerLevel) << bits;
    for (size_t c = 0; c < out.size(); ++c)
        if (v[c].size() >= needed) out[c] = ScalarCodebook::fit(v[c], w[c], bits, cellPrior);
    return out;
}

}  // namespace appear
