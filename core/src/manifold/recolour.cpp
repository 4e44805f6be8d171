#include <appear/manifold/recolour.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <appear/color/convert_image.h>
#include <appear/image/components.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>

namespace appear {

namespace {

constexpr double kMaxScale = 8.0;  // the largest chroma scale one shift may apply

size_t pixelsOf(const ChromaLayers& l) {
    return size_t(l.width) * size_t(l.height);
}

void checkSize(size_t got, size_t n, const char* what) {
    if (got != 0 && got != n)
        throw InputError(std::string("recolour: ") + what + " has " + std::to_string(got) +
                         " entries for " + std::to_string(n) + " pixels");
}

}  // namespace

ChromaLayers analyseChroma(ConstImageView img, const ChromaCoordinates& coords, int nthreads) {
    if (img.channels < 3) throw InputError("recolour: the image needs three colour channels");
    ChromaLayers l;
    l.width = img.width, l.height = img.height;
    const size_t n = pixelsOf(l);
    l.L.resize(n), l.t1.resize(n), l.t2.resize(n), l.qa.resize(n), l.qb.resize(n);
    parallelForRange(
        0, img.height,
        [&](int64_t y0, int64_t y1) {
            Image lab(img.width, 1, 3);
            for (int64_t y = y0; y < y1; ++y) {
                const ConstImageView row = img.region(0, int(y), img.width, 1);
                linearRgbToLabImage(row, lab.view(), 1);
                for (int x = 0; x < img.width; ++x) {
                    const PixelChroma c =
                        pixelChroma(row.pixel(x, 0), lab.data() + 3 * size_t(x), coords);
                    const size_t i = size_t(y) * size_t(img.width) + size_t(x);
                    l.L[i] = float(c.lab.L), l.t1[i] = float(c.t[0]), l.t2[i] = float(c.t[1]);
                    l.qa[i] = float(c.q.a), l.qb[i] = float(c.q.b);
                }
            }
        },
        nthreads, 8);
    return l;
}

Image recolour(const ChromaLayers& l, const ChromaCoordinates& coords, const Moves& moves,
               int nthreads) {
    const size_t n = pixelsOf(l);
    checkSize(moves.from.size(), n, "the moves");
    APPEAR_CHECK_EQ(moves.from.size(), moves.to.size());
    Image lab(l.width, l.height, 3);
    parallelForRange(
        0, int64_t(n),
        [&](int64_t b, int64_t e) {
            for (int64_t ii = b; ii < e; ++ii) {
                const size_t i = size_t(ii);
                double qa = l.qa[i], qb = l.qb[i];
                const bool moved = !moves.from.empty() && std::isfinite(moves.from[i]) &&
                                   std::isfinite(moves.to[i]) && moves.from[i] != moves.to[i];
                if (moved) {
                    const double from[2] = {moves.from[i],
                                            l.t2[i]};  // as found, even beyond the ends
                    const double to[2] = {std::clamp(double(moves.to[i]), 0.0, 1.0), l.t2[i]};
                    const RelativeChroma c0 = coords.at(from), c1 = coords.at(to);
                    const double n0 = c0.a * c0.a + c0.b * c0.b;
                    if (n0 > 1e-6) {
                        // z1 / z0 as complex numbers, its modulus clamped to kMaxScale.
                        double ra = (c1.a * c0.a + c1.b * c0.b) / n0,
                               rb = (c1.b * c0.a - c1.a * c0.b) / n0;
                        const double m = std::sqrt(ra * ra + rb * rb);
                        if (m > kMaxScale) ra *= kMaxScale / m, rb *= kMaxScale / m;
                        const double na = qa * ra - qb * rb, nb = qa * rb + qb * ra;
                        qa = na, qb = nb;
                    } else {
                        qa += c1.a - c0.a, qb += c1.b - c0.b;
                    }
                }
                const double k = relativeChromaScale(l.L[i]);
                float* p = lab.data() + 3 * i;
                p[0] = l.L[i], p[1] = float(qa * k), p[2] = float(qb * k);
            }
        },
        nthreads, 16384);
    return labToFiniteLinearRgb(lab.view(), nthreads);
}

double medianPosition(const ChromaLayers& l, std::span<const float> weight) {
    checkSize(weight.size(), pixelsOf(l), "the weight");
    std::vector<float> t;
    for (size_t i = 0; i < l.t1.size(); ++i)
        if ((weight.empty() || weight[i] >= 0.5f) && std::isfinite(l.t1[i])) t.push_back(l.t1[i]);
    if (t.empty())
        for (float v : l.t1)
            if (std::isfinite(v)) t.push_back(v);
    if (t.empty()) return 0.5;  // an empty image: the manifold's middle
    std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(t.size() / 2), t.end());
    return t[t.size() / 2];
}

std::vector<double> galleryPositions(int n) {
    if (n < 1 || n > 1024)
        throw InputError("recolour: a gallery has 1..1024 recolourings, got " + std::to_string(n));
    std::vector<double> p;
    for (int k = 0; k < n; ++k) p.push_back((k + 0.5) / n);
    return p;
}

Moves regionMoves(const ChromaLayers& l, std::span<const float> weight, double target) {
    checkSize(weight.size(), pixelsOf(l), "the weight");
    if (!std::isfinite(target)) throw InputError("recolour: the target position is not finite");
    const float from = float(medianPosition(l, weight));
    Moves m{std::vector<float>(pixelsOf(l), from), std::vector<float>(pixelsOf(l), from)};
    for (size_t i = 0; i < m.to.size(); ++i) {
        const double w =
            weight.empty()
                ? 1.0
                : std::clamp(std::isfinite(weight[i]) ? double(weight[i]) : 0.0, 0.0, 1.0);
        m.to[i] = float(from + w * (target - from));
    }
    return m;
}

Segments segmentsFromLabels(std::span<const float> values, std::span<const uint8_t> mask) {
    checkSize(mask.size(), values.size(), "the mask");
    std::map<float, int32_t> ids;
    Segments s;
    s.labels.assign(values.size(), -1);
    for (size_t i = 0; i < values.size(); ++i) {
        const float v = values[i];
        if (v == 0.0f || !std::isfinite(v) || (!mask.empty() && mask[i] == 0)) continue;
        auto it = ids.find(v);
        if (it == ids.end()) it = ids.emplace(v, s.count++).first;
        s.labels[i] = it->second;
    }
    return s;
}

Segments segmentByPosition(const ChromaLayers& l, std::span<const uint8_t> mask, int bins,
                           double minFraction) {
    const size_t n = pixelsOf(l);
    checkSize(mask.size(), n, "the mask");
    if (bins < 1 || bins > 64)
        throw InputError("recolour: segmentation bins must be in [1, 64], got " +
                         std::to_string(bins));
    auto in = [&](size_t i) { return mask.empty() || mask[i] != 0; };
    // Quantile bin edges of t1 over the masked pixels.
    std::vector<float> sorted;
    for (size_t i = 0; i < n; ++i)
        if (in(i)) sorted.push_back(l.t1[i]);
    Segments s;
    s.labels.assign(n, -1);
    if (sorted.empty()) return s;
    std::sort(sorted.begin(), sorted.end());
    std::vector<float> edges;
    for (int b = 1; b < bins; ++b)
        edges.push_back(sorted[sorted.size() * size_t(b) / size_t(bins)]);
    std::vector<int> bin(n, 0);
    for (size_t i = 0; i < n; ++i)
        bin[i] = int(std::upper_bound(edges.begin(), edges.end(), l.t1[i]) - edges.begin());
    ComponentLabeler labeler(l.width, l.height, Connectivity::Four);
    const Components c =
        labeler.label([&](int64_t i) { return in(size_t(i)); },
                      [&](int64_t i, int64_t j) { return bin[size_t(i)] == bin[size_t(j)]; });
    // Large components are segments of their own; the small ones of each bin share one.
    const double minSize = std::max(1.0, minFraction * double(sorted.size()));
    std::vector<int32_t> segmentOf(size_t(c.count), -1);
    std::map<int, int32_t> binSegment;
    for (size_t i = 0; i < n; ++i) {
        const int32_t comp = c.labels[i];
        if (comp < 0) continue;
        if (segmentOf[size_t(comp)] < 0) {
            if (double(c.sizes[size_t(comp)]) >= minSize)
                segmentOf[size_t(comp)] = s.count++;
            else {
                auto it = binSegment.find(bin[i]);
                if (it == binSegment.end()) it = binSegment.emplace(bin[i], s.count++).first;
                segmentOf[size_t(comp)] = it->second;
            }
        }
        s.labels[i] = segmentOf[size_t(comp)];
    }
    return s;
}

Moves stylizeMoves(const ChromaLayers& l, std::span<const int32_t> labels, int32_t count,
                   uint64_t seed) {
    const size_t n = pixelsOf(l);
    APPEAR_CHECK_EQ(labels.size(), n);  // one label per pixel
    APPEAR_CHECK_GE(count, 0);
    // Each segment's median position, then a new one drawn per segment in label order.
    std::vector<std::vector<float>> positions(static_cast<size_t>(count));
    for (size_t i = 0; i < n; ++i)
        if (labels[i] >= 0) {
            APPEAR_CHECK_LT(labels[i], count);
            positions[size_t(labels[i])].push_back(l.t1[i]);
        }
    Rng rng(seed);
    std::vector<float> from(size_t(count), 0.0f), to(size_t(count), 0.0f);
    for (int32_t k = 0; k < count; ++k) {
        to[size_t(k)] = float(rng.uniformDouble());
        std::vector<float>& p = positions[size_t(k)];
        if (p.empty()) continue;
        std::nth_element(p.begin(), p.begin() + std::ptrdiff_t(p.size() / 2), p.end());
        from[size_t(k)] = p[p.size() / 2];
    }
    Moves m{std::vector<float>(n, 0.0f), std::vector<float>(n, 0.0f)};
    for (size_t i = 0; i < n; ++i)
        if (labels[i] >= 0) m.from[i] = from[size_t(labels[i])], m.to[i] = to[size_t(labels[i])];
    return m;
}

Suggestions suggestRecolourings(ConstImageView linear, const ChromaCoordinates& coords,
                                std::span<const float> weight, const std::vector<double>& targets,
                                int nthreads) {
    const ChromaLayers layers = analyseChroma(linear, coords, nthreads);
    Suggestions s;
    s.regionPosition = medianPosition(layers, weight);
    s.regionPixels = weight.empty() ? int64_t(linear.pixelCount())
                                    : std::count_if(weight.begin(), weight.end(),
                                                    [](float w) { return w >= 0.5f; });
    for (double t : targets)
        s.images.push_back(recolour(layers, coords, regionMoves(layers, weight, t), nthreads));
    return s;
}

Stylized stylizeImage(ConstImageView linear, const ChromaCoordinates& coords,
                      const StylizeParams& p, int nthreads) {
    const ChromaLayers layers = analyseChroma(linear, coords, nthreads);
    const Segments seg = p.labelValues.empty() ? segmentByPosition(layers, p.mask, p.bins)
                                               : segmentsFromLabels(p.labelValues, p.mask);
    Stylized out;
    out.segments = seg.count;
    for (uint64_t seed : p.seeds)
        out.images.push_back(
            recolour(layers, coords, stylizeMoves(layers, seg.labels, seg.count, seed), nthreads));
    return out;
}

}  // namespace appear
