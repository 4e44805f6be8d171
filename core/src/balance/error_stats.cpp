#include <appear/balance/error_stats.h>

#include <algorithm>
#include <cmath>

namespace appear {
namespace {

// Linear-interpolated quantile of sorted values.
double quantile(const std::vector<double>& s, double q) {
    const double x = q * double(s.size() - 1);
    const size_t i = size_t(std::floor(x));
    const size_t j = std::min(i + 1, s.size() - 1);
    return s[i] + (x - double(i)) * (s[j] - s[i]);
}

}  // namespace

AngularErrorStats summarizeAngularErrors(std::vector<double> e) {
    AngularErrorStats st;
    e.erase(std::remove_if(e.begin(), e.end(), [](double v) { return !std::isfinite(v); }),
            e.end());
    if (e.empty()) return st;
    std::sort(e.begin(), e.end());
    st.count = int(e.size());
    double sum = 0;
    for (double v : e) sum += v;
    st.mean = sum / double(e.size());
    st.median = quantile(e, 0.5);
    st.trimean = 0.25 * (quantile(e, 0.25) + 2 * st.median + quantile(e, 0.75));
    // Best / worst quarter: at least one value each.
    const size_t q = std::max<size_t>(1, e.size() / 4);
    double b = 0, w = 0;
    for (size_t i = 0; i < q; ++i) b += e[i], w += e[e.size() - 1 - i];
    st.best25 = b / double(q), st.worst25 = w / double(q);
    st.max = e.back();
    return st;
}

}  // namespace appear
