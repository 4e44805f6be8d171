#include <appear/util/statistics.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

double mean(const std::vector<double>& v) {
    if (v.empty()) return 0;
    return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

double weightedMean(const std::vector<double>& v, const std::vector<double>& w) {
    APPEAR_CHECK_EQ(v.size(), w.size());  // one weight per value: the caller pairs them
    double sw = 0, s = 0;
    for (size_t i = 0; i < v.size(); ++i) sw += w[i], s += w[i] * v[i];
    return sw > 0 ? s / sw : mean(v);
}

double weightedQuantile(std::vector<double> v, std::vector<double> w, double q) {
    APPEAR_CHECK_EQ(v.size(), w.size());
    if (v.empty()) return 0;
    std::vector<size_t> order(v.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    double total = std::accumulate(w.begin(), w.end(), 0.0);
    if (!(total > 0)) std::fill(w.begin(), w.end(), 1.0), total = double(w.size());
    const double target = std::clamp(q, 0.0, 1.0) * total;
    double acc = 0;
    for (size_t i : order) {
        acc += w[i];
        if (acc >= target) return v[i];
    }
    return v[order.back()];
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
    APPEAR_CHECK_EQ(x.size(), y.size());
    const double mx = mean(x), my = mean(y);
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    if (!(sxx > 0) || !(syy > 0)) return 0;
    return sxy / std::sqrt(sxx * syy);
}

std::vector<double> ranks(const std::vector<double>& v) {
    std::vector<size_t> order(v.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (size_t i = 0; i < order.size();) {
        size_t j = i;
        while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
        const double avg = 0.5 * double(i + j) + 1.0;
        for (size_t k = i; k <= j; ++k) r[order[k]] = avg;
        i = j + 1;
    }
    return r;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
    return pearson(ranks(x), ranks(y));
}

}  // namespace appear
