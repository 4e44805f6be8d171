#pragma once

// What the manifold coder (compression.cpp) and the CIELAB and sRGB baselines
// (compression_baselines.cpp) share: the uniform quantiser, range tracking, the CIELAB
// conversion with non-finite pixels as black, and the training samples of class coders.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include <appear/color/convert_image.h>
#include <appear/image/image.h>
#include <appear/manifold/chroma_coords.h>
#include <appear/manifold/codebook.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear::compression_detail {

// Uniform quantiser of [lo, hi] onto 2^bits levels, the end points being levels (mid-tread, so a
// constant coordinate is reproduced exactly). Values outside are clamped; NaN codes as lo.
struct Quantizer {
    double lo = 0, hi = 1;
    int bits = 0;
    double levels() const { return double((1u << bits) - 1); }
    uint16_t code(double v) const {
        const double u =
            std::isfinite(v) ? std::clamp((v - lo) * (levels() / (hi - lo)), 0.0, levels()) : 0.0;
        return uint16_t(u + 0.5);  // u >= 0: truncation rounds to nearest
    }
    double value(uint16_t q) const { return lo + (hi - lo) * double(q) / levels(); }
    double round(double v) const { return value(code(v)); }
};

inline void checkBits(int b, const char* what) {
    if (b < 0 || b > 16)
        throw InputError(std::string("compression: ") + what + " bits must be in [0, 16], got " +
                         std::to_string(b));
}

inline void checkColour(ConstImageView img) {
    if (img.channels < 3) throw InputError("compression: the image needs three colour channels");
}

inline bool inRange(std::span<const uint8_t> mask, size_t i) {
    return mask.empty() || mask[i] != 0;
}

inline void checkMask(std::span<const uint8_t> mask, size_t n) {
    if (!mask.empty() && mask.size() != n)
        throw InputError("compression: the range mask has " + std::to_string(mask.size()) +
                         " entries for " + std::to_string(n) + " pixels");
}

// A running range of finite values, kept twice: over the mask's pixels and over all pixels
// (used when the mask selects none).
struct Span2 {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    void add(double v, bool in) {
        if (!std::isfinite(v)) return;
        lo[1] = std::min(lo[1], v), hi[1] = std::max(hi[1], v);
        if (in) lo[0] = std::min(lo[0], v), hi[0] = std::max(hi[0], v);
    }
    void merge(const Span2& o) {
        for (int k = 0; k < 2; ++k)
            lo[k] = std::min(lo[k], o.lo[k]), hi[k] = std::max(hi[k], o.hi[k]);
    }
    // A constant coordinate gets a tiny positive width so that the quantiser's division stays
    // defined; no finite value at all gives [0, 1e-9].
    Quantizer quantizer(int bits) const {
        const int k = lo[0] <= hi[0] ? 0 : 1;
        double a = lo[k], b = hi[k];
        if (a > b) a = b = 0;
        if (!(b > a)) b = a + 1e-9;
        return {a, b, bits};
    }
};

// A quantiser covering [lo, hi] that has 0 as one of its levels: what a residual needs, whose
// values gather around 0. An end-point quantiser over a lopsided range can put its levels on
// either side of 0 and add half a step of error to most pixels; here the step is the smallest
// that covers the range with 0 on the grid, k steps below it and 2^bits - 1 - k above (k chosen
// for the smallest step). A range not straddling 0 is returned as it is.
inline Quantizer zeroAnchored(const Quantizer& q) {
    const int steps = (1 << q.bits) - 1;
    if (!(q.lo < 0 && q.hi > 0) || steps < 2) return q;
    double best = 1e300;
    int bestK = 1;
    for (int k = 1; k < steps; ++k) {
        const double step = std::max(-q.lo / k, q.hi / (steps - k));
        if (step < best) best = step, bestK = k;
    }
    return {-bestK * best, (steps - bestK) * best, q.bits};
}

// Spans of the five coordinates, merged over the chunks of a parallel loop.
struct Spans {
    Span2 of[kChromaCoordinates];
    void merge(const Spans& o) {
        for (int k = 0; k < kChromaCoordinates; ++k) of[k].merge(o.of[k]);
    }
};

// Runs body(begin, end, spans) over chunks of [0, n) in parallel and merges the chunks' spans.
template <class Body>
Spans parallelSpans(int64_t n, int nthreads, const Body& body) {
    Spans total;
    std::mutex m;
    parallelForRange(
        0, n,
        [&](int64_t b, int64_t e) {
            Spans local;
            body(b, e, local);
            const std::lock_guard<std::mutex> lock(m);
            total.merge(local);
        },
        nthreads, 16384);
    return total;
}

// Lightness and chroma of every pixel, non-finite ones as black.
inline Image toLab(ConstImageView img, int nthreads) {
    Image lab(img.width, img.height, 3);
    linearRgbToLabImage(img, lab.view(), nthreads);
    parallelFor(
        0, img.height,
        [&](int64_t y) {
            for (int x = 0; x < img.width; ++x) {
                const float* src = img.pixel(x, int(y));
                float* p = lab.data() + 3 * (size_t(y) * size_t(img.width) + size_t(x));
                if (!(std::isfinite(src[0]) && std::isfinite(src[1]) && std::isfinite(src[2]) &&
                      std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
                    p[0] = p[1] = p[2] = 0.0f;
            }
        },
        nthreads);
    return lab;
}

// Training samples of a class coder: the masked pixels of every image, evenly strided so that at
// most `maxSamples` are kept. a, b: relative chroma for the manifold's coder (with t and the
// weight (L + 16)^2), CIELAB a, b for CIELAB's.
struct Samples {
    std::vector<float> t1, t2, a, b, weight;
};

inline size_t maskedCount(const std::vector<ConstImageView>& images,
                          const std::vector<std::span<const uint8_t>>& masks) {
    size_t n = 0;
    for (size_t k = 0; k < images.size(); ++k) {
        const size_t pixels = size_t(images[k].width) * size_t(images[k].height);
        checkMask(masks[k], pixels);
        n += masks[k].empty() ? pixels
                              : size_t(std::count_if(masks[k].begin(), masks[k].end(),
                                                     [](uint8_t m) { return m != 0; }));
    }
    return n;
}

// Calls add(L, a, b, relative chroma, t) for the kept samples (t only with `coords`); `stride`
// keeps every stride-th masked pixel.
template <class Add>
inline void forSamples(const std::vector<ConstImageView>& images,
                       const std::vector<std::span<const uint8_t>>& masks,
                       const ChromaCoordinates* coords, size_t stride, int nthreads,
                       const Add& add) {
    size_t seen = 0;
    for (size_t k = 0; k < images.size(); ++k) {
        checkColour(images[k]);
        const Image lab = toLab(images[k], nthreads);
        for (size_t i = 0; i < size_t(lab.pixelCount()); ++i) {
            if (!inRange(masks[k], i) || seen++ % stride != 0) continue;
            const float* p = lab.data() + 3 * i;
            const RelativeChroma q = relativeChroma(Lab{p[0], p[1], p[2]});
            double t[2] = {0, 0};
            if (coords) coords->nearest(q, t);
            add(p[0], p[1], p[2], q, t);
        }
    }
}

inline size_t strideFor(size_t count, size_t maxSamples) {
    const size_t most = std::max<size_t>(maxSamples, 1);
    return std::max<size_t>(1, (count + most - 1) / most);
}

inline void checkTraining(const std::vector<ConstImageView>& images,
                          const std::vector<std::span<const uint8_t>>& masks) {
    if (images.empty()) throw InputError("compression: fitting needs at least one image");
    APPEAR_CHECK_EQ(masks.size(), images.size());  // one mask per image
}

// The residual of relative chroma (qa, qb) against the manifold at the decoded position tq, in
// the local frame there (across and along a curve; a and b for a patch): what the coders send
// and the class coder's codebooks are fitted on.
inline void residualAt(const ChromaCoordinates& coords, const double tq[2], double qa, double qb,
                       double& r0, double& r1) {
    RelativeChroma e0, e1;
    const RelativeChroma on = coords.atWithFrame(tq, e0, e1);
    const double da = qa - on.a, db = qb - on.b;
    r0 = da * e0.a + db * e0.b, r1 = da * e1.a + db * e1.b;
}

inline std::vector<uint16_t> codesOf(const ScalarCodebook& cb, const std::vector<float>& v) {
    std::vector<uint16_t> c(v.size());
    for (size_t i = 0; i < v.size(); ++i) c[i] = cb.code(v[i]);
    return c;
}

}  // namespace appear::compression_detail
