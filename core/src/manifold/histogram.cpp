#include <appear/manifold/histogram.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include <appear/color/lab.h>
#include <appear/color/srgb.h>
#include <appear/util/error.h>

namespace appear {

const char* toString(SourceSpace s) {
    switch (s) {
        case SourceSpace::LinearRgb:
            return "linear";
        case SourceSpace::SrgbEncoded:
            return "srgb";
        case SourceSpace::Lab:
            return "lab";
    }
    return "?";
}

SourceSpace parseSourceSpace(const std::string& text) {
    if (text == "linear") return SourceSpace::LinearRgb;
    if (text == "srgb") return SourceSpace::SrgbEncoded;
    if (text == "lab") return SourceSpace::Lab;
    throw InputError("unknown source space '" + text + "' (expected linear, srgb or lab)");
}

void sourceSpaceBounds(SourceSpace s, double lo[3], double hi[3]) {
    if (s == SourceSpace::Lab) {
        lo[0] = 0, hi[0] = 100;
        lo[1] = lo[2] = -128;
        hi[1] = hi[2] = 128;
        return;
    }
    for (int c = 0; c < 3; ++c) lo[c] = 0, hi[c] = 1;
}

Rgb toSourceSpace(SourceSpace s, const Rgb& c) {
    switch (s) {
        case SourceSpace::LinearRgb:
            return c;
        case SourceSpace::SrgbEncoded:
            return srgbEncode(c);
        case SourceSpace::Lab: {
            const Lab l = linearRgbToLab(c);
            return {l.L, l.a, l.b};
        }
    }
    return c;
}

Rgb fromSourceSpace(SourceSpace s, const Rgb& c) {
    switch (s) {
        case SourceSpace::LinearRgb:
            return c;
        case SourceSpace::SrgbEncoded:
            return srgbDecode(c);
        case SourceSpace::Lab:
            return labToLinearRgb({c.r, c.g, c.b});
    }
    return c;
}

Histogram3::Histogram3(SourceSpace space, int bins) : m_space(space), m_bins(bins) {
    if (bins < 8 || bins > 64)
        throw InputError("histogram: bins per axis must be in [8, 64], got " +
                         std::to_string(bins));
    sourceSpaceBounds(space, m_lo, m_hi);
    const size_t n = size_t(bins) * size_t(bins) * size_t(bins);
    m_weight.assign(n, 0.0);
    m_sum.assign(3 * n, 0.0);
}

void Histogram3::add(const Rgb& c, double w) {
    if (!(w > 0) || !std::isfinite(w))
        throw InputError("histogram: sample weight must be > 0 and finite");
    const double v[3] = {c.r, c.g, c.b};
    int idx[3];
    for (int a = 0; a < 3; ++a) {
        const double t = (v[a] - m_lo[a]) / (m_hi[a] - m_lo[a]);
        // NaN fails both comparisons and is counted as out of range.
        if (!(t >= 0.0 && t <= 1.0)) {
            m_outOfRange += w;
            return;
        }
        idx[a] = std::min(m_bins - 1, int(t * m_bins));  // t = 1 belongs to the last bin
    }
    const size_t i = index(idx[0], idx[1], idx[2]);
    m_weight[i] += w;
    for (int a = 0; a < 3; ++a) m_sum[3 * i + size_t(a)] += w * v[a];
    m_total += w;
}

void Histogram3::merge(const Histogram3& o) {
    if (o.m_space != m_space || o.m_bins != m_bins)
        throw InputError(std::string("histogram merge: lattices differ (") +
                         appear::toString(m_space) + " " + std::to_string(m_bins) + "^3 vs " +
                         appear::toString(o.m_space) + " " + std::to_string(o.m_bins) + "^3)");
    for (size_t i = 0; i < m_weight.size(); ++i) m_weight[i] += o.m_weight[i];
    for (size_t i = 0; i < m_sum.size(); ++i) m_sum[i] += o.m_sum[i];
    m_total += o.m_total;
    m_outOfRange += o.m_outOfRange;
}

Rgb Histogram3::binCentre(int i, int j, int k) const {
    auto at = [&](int a, int n) { return m_lo[a] + (m_hi[a] - m_lo[a]) * (n + 0.5) / m_bins; };
    return {at(0, i), at(1, j), at(2, k)};
}

Rgb Histogram3::binMean(int i, int j, int k) const {
    const size_t n = index(i, j, k);
    const double w = m_weight[n];
    if (!(w > 0)) return binCentre(i, j, k);
    return {m_sum[3 * n] / w, m_sum[3 * n + 1] / w, m_sum[3 * n + 2] / w};
}

Histogram3 Histogram3::fromRaw(SourceSpace space, int bins, std::vector<double> weights,
                               std::vector<double> sums, double outOfRange) {
    Histogram3 h(space, bins);
    if (weights.size() != h.m_weight.size() || sums.size() != h.m_sum.size())
        throw InputError("histogram: raw data has the wrong size for " + std::to_string(bins) +
                         "^3 bins");
    if (!(outOfRange >= 0) || !std::isfinite(outOfRange))
        throw InputError("histogram: out-of-range weight must be finite and >= 0");
    double total = 0;
    for (double w : weights) {
        if (!(w >= 0) || !std::isfinite(w))
            throw InputError("histogram: bin weights must be finite and >= 0");
        total += w;
    }
    for (double s : sums)
        if (!std::isfinite(s)) throw InputError("histogram: bin sums must be finite");
    h.m_weight = std::move(weights);
    h.m_sum = std::move(sums);
    h.m_total = total;
    h.m_outOfRange = outOfRange;
    return h;
}

void DensityParams::validate() const {
    if (!(keepFraction > 0 && keepFraction <= 1))
        throw InputError("density: keep fraction must be in (0, 1], got " +
                         std::to_string(keepFraction));
    if (!(clampLow >= 0 && clampHigh >= clampLow && std::isfinite(clampHigh)))
        throw InputError("density: need 0 <= clampLow <= clampHigh, finite");
}

std::string DensityParams::toString() const {
    std::ostringstream os;
    os << "density(keep=" << keepFraction * 100 << "%, clamp=[" << clampLow << ", " << clampHigh
       << "] x mean)";
    return os.str();
}

CompactColors compactColors(const Histogram3& h, const DensityParams& p) {
    p.validate();
    if (!(h.totalWeight() > 0))
        throw InputError("density: the histogram is empty (no samples in range)");
    const int n = h.bins();
    std::vector<size_t> filled;
    for (size_t i = 0; i < h.weights().size(); ++i)
        if (h.weights()[i] > 0) filled.push_back(i);
    // Densest first; equal weights keep lattice order (stable), so results are deterministic.
    std::stable_sort(filled.begin(), filled.end(),
                     [&](size_t a, size_t b) { return h.weights()[a] > h.weights()[b]; });
    const size_t keep =
        std::max<size_t>(1, size_t(std::ceil(p.keepFraction * double(filled.size()))));
    filled.resize(std::min(keep, filled.size()));
    std::sort(filled.begin(), filled.end());

    CompactColors out;
    out.space = h.space();
    out.bins = n;
    double sum = 0;
    for (size_t idx : filled) sum += h.weights()[idx];
    const double mean = sum / double(filled.size());
    for (size_t idx : filled) {
        const int i = int(idx % size_t(n)), j = int(idx / size_t(n) % size_t(n)),
                  k = int(idx / (size_t(n) * size_t(n)));
        out.cells.push_back({i, j, k});
        out.points.push_back(h.binMean(i, j, k));
        // Normalised to mean 1, then clamped: no bin dominates or vanishes (thesis §7.2.2).
        out.density.push_back(std::clamp(h.weights()[idx] / mean, p.clampLow, p.clampHigh));
    }
    return out;
}

}  // namespace appear
