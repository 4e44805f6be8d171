#include <appear/manifold/compression.h>

#include <algorithm>
#include <cmath>

#include <appear/color/srgb.h>

#include "compression_internal.h"

// The baselines the manifold coder is measured against: CIELAB with uniform quantisers (over an
// image's ranges, a class's or a fixed one) or trained codebooks, and uniform sRGB.

namespace appear {

using namespace compression_detail;

ConditionalCodebooks fitLabCodebooks(const std::vector<ConstImageView>& images,
                                     const std::vector<std::span<const uint8_t>>& masks, int bitsA,
                                     int bitsB, int nthreads, double uniformShare,
                                     size_t maxSamples) {
    checkBits(bitsA, "a"), checkBits(bitsB, "b");
    if (bitsA == 0) throw InputError("compression: a needs at least one bit");
    checkTraining(images, masks);
    Samples s;
    forSamples(images, masks, nullptr, strideFor(maskedCount(images, masks), maxSamples), nthreads,
               [&](float, float a, float b, const RelativeChroma&, const double*) {
                   s.a.push_back(a), s.b.push_back(b);
               });
    CodebookPrior prior;
    prior.uniformShare = uniformShare;
    ConditionalCodebooks cb;
    cb.first = ScalarCodebook::fit(s.a, {}, bitsA, prior);
    if (bitsB > 0)
        cb.given[0] = fitGiven(codesOf(cb.first, s.a), int(cb.first.levels().size()), s.b, {},
                               bitsB, prior, CellPrior::PooledRange);
    return cb;
}

Image quantizeLabTrained(ConstImageView img, const ConditionalCodebooks& cb, int nthreads) {
    if (cb.empty()) throw InputError("compression: no CIELAB codebooks");
    checkColour(img);
    Image lab = toLab(img, nthreads);
    const bool hasB = !cb.given[0].empty();
    parallelForRange(
        0, lab.pixelCount(),
        [&](int64_t b, int64_t e) {
            for (int64_t i = b; i < e; ++i) {
                float* p = lab.data() + 3 * i;
                const uint16_t ca = cb.first.code(p[1]);
                p[1] = float(cb.first.value(ca));
                p[2] = hasB ? float(cb.given[0][ca].value(cb.given[0][ca].code(p[2]))) : 0.0f;
            }
        },
        nthreads, 16384);
    return labToFiniteLinearRgb(lab.view(), nthreads);
}

namespace {

// The spans of L, a and b over an image's masked pixels (in of[0..2]).
Spans labSpans(const Image& lab, std::span<const uint8_t> mask, int nthreads) {
    return parallelSpans(lab.pixelCount(), nthreads, [&](int64_t b, int64_t e, Spans& sp) {
        for (int64_t i = b; i < e; ++i)
            for (int c = 0; c < 3; ++c)
                sp.of[c].add(lab.data()[3 * i + c], inRange(mask, size_t(i)));
    });
}

}  // namespace

LabRanges fitLabRanges(const std::vector<ConstImageView>& images,
                       const std::vector<std::span<const uint8_t>>& masks, int nthreads) {
    checkTraining(images, masks);
    Spans all;
    for (size_t k = 0; k < images.size(); ++k) {
        checkColour(images[k]);
        checkMask(masks[k], size_t(images[k].width) * size_t(images[k].height));
        all.merge(labSpans(toLab(images[k], nthreads), masks[k], nthreads));
    }
    LabRanges r;
    for (int c = 0; c < 3; ++c) {
        const Quantizer q = all.of[c].quantizer(1);
        r.lo[c] = q.lo, r.hi[c] = q.hi;
    }
    return r;
}

Image quantizeLabChroma(ConstImageView img, int lightnessBits, int bitsA, int bitsB,
                        std::span<const uint8_t> mask, int nthreads, const LabRanges* fixed) {
    checkBits(lightnessBits, "lightness"), checkBits(bitsA, "a"), checkBits(bitsB, "b");
    checkColour(img);
    checkMask(mask, size_t(img.width) * size_t(img.height));
    Image lab = toLab(img, nthreads);
    const int bits[3] = {lightnessBits, bitsA, bitsB};
    const Spans spans = fixed ? Spans{} : labSpans(lab, mask, nthreads);
    Quantizer qz[3];
    for (int k = 0; k < 3; ++k) {
        qz[k] = spans.of[k].quantizer(std::max(bits[k], 1));
        if (fixed) {
            if (!(std::isfinite(fixed->lo[k]) && std::isfinite(fixed->hi[k]) &&
                  fixed->hi[k] > fixed->lo[k]))
                throw InputError("compression: a fixed CIELAB range is empty or not finite");
            qz[k].lo = fixed->lo[k], qz[k].hi = fixed->hi[k];
        }
    }
    parallelForRange(
        0, lab.pixelCount(),
        [&](int64_t b, int64_t e) {
            for (int64_t i = b; i < e; ++i)
                for (int k = 0; k < 3; ++k) {
                    if (k == 0 && bits[0] == 0) continue;  // lightness kept
                    float& v = lab.data()[3 * i + k];
                    v = float(bits[k] > 0 ? qz[k].round(v)
                                          : 0.5 * (qz[k].lo + qz[k].hi));  // 0 bits: the middle
                }
        },
        nthreads, 16384);
    return labToFiniteLinearRgb(lab.view(), nthreads);
}

Image quantizeSrgb(ConstImageView img, int bitsPerChannel, int nthreads) {
    checkBits(bitsPerChannel, "RGB");
    if (bitsPerChannel == 0)
        throw InputError("compression: RGB needs at least one bit per channel");
    checkColour(img);
    const Quantizer qz{0.0, 1.0, bitsPerChannel};
    Image out(img.width, img.height, 3);
    parallelFor(
        0, img.height,
        [&](int64_t y) {
            for (int x = 0; x < img.width; ++x) {
                const float* p = img.pixel(x, int(y));
                float* o = out.data() + 3 * (size_t(y) * size_t(img.width) + size_t(x));
                for (int k = 0; k < 3; ++k)
                    o[k] = float(srgbDecode(qz.round(srgbEncode(double(p[k])))));
            }
        },
        nthreads);
    return out;
}

}  // namespace appear
