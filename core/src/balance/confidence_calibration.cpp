#include <appear/balance/confidence_calibration.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <appear/util/error.h>

namespace appear {
namespace {

void checkScenes(std::span<const double> c, std::span<const double> om,
                 std::span<const double> base) {
    if (c.empty() || c.size() != om.size() || c.size() != base.size())
        throw InputError("confidence calibration: need one confidence and two errors per scene");
    for (size_t i = 0; i < c.size(); ++i)
        if (!std::isfinite(c[i]) || !std::isfinite(om[i]) || !std::isfinite(base[i]))
            throw InputError("confidence calibration: a confidence or an error is not finite");
}

double mean(std::span<const double> v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

}  // namespace

std::vector<double> errorsWithFallback(std::span<const double> c, std::span<const double> om,
                                       std::span<const double> base, double threshold) {
    checkScenes(c, om, base);
    std::vector<double> e(c.size());
    for (size_t i = 0; i < c.size(); ++i) e[i] = c[i] < threshold ? base[i] : om[i];
    return e;
}

ConfidenceThreshold calibrateConfidence(std::span<const double> c, std::span<const double> om,
                                        std::span<const double> base, double goodDegrees) {
    checkScenes(c, om, base);
    if (!(goodDegrees > 0)) throw InputError("confidence calibration: need a positive good error");
    ConfidenceThreshold best;
    best.goodDegrees = goodDegrees;
    for (double e : om) (e <= goodDegrees ? best.good : best.bad)++;
    // Sweep the thresholds in ascending order of confidence; scenes of equal confidence move
    // below the threshold together.
    std::vector<size_t> order(c.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return c[a] < c[b]; });
    int goodBelow = 0, badBelow = 0;
    if (best.good > 0 && best.bad > 0)
        for (size_t k = 0; k < order.size();) {
            const double t = c[order[k]];
            for (; k < order.size() && c[order[k]] == t; ++k)
                (om[order[k]] <= goodDegrees ? goodBelow : badBelow)++;
            const double j = double(badBelow) / best.bad - double(goodBelow) / best.good;
            if (j > best.separation + 1e-12) {
                best.separation = j;
                // Just above t: the next confidence (or past the last one).
                best.threshold = k < order.size() ? c[order[k]] : std::nextafter(t, 2.0);
            }
        }
    const std::vector<double> with = errorsWithFallback(c, om, base, best.threshold);
    best.meanOnManifold = mean(om), best.meanBaseline = mean(base);
    best.meanWithFallback = mean(with);
    best.fallbackShare =
        double(std::count_if(c.begin(), c.end(), [&](double v) { return v < best.threshold; })) /
        double(c.size());
    return best;
}

}  // namespace appear
