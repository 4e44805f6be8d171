#include <appear/manifold/compression.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include <appear/color/convert_image.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

#include "compression_internal.h"

namespace appear {
namespace {

using namespace compression_detail;

// One first codebook of firstBits, and per dependent coordinate either none (0 bits) or one per
// first level, each of that coordinate's bits.
void checkShape(const ConditionalCodebooks& cb, const int firstBits, const int givenBits[],
                int nGiven) {
    auto bad = [] { throw InputError("compression: the trained codebooks do not match the bits"); };
    if (cb.first.bits() != firstBits) bad();
    const size_t levels = cb.first.levels().size();
    for (int k = 0; k < nGiven; ++k) {
        if (givenBits[k] == 0) {
            if (!cb.given[k].empty()) bad();
            continue;
        }
        if (cb.given[k].size() != levels) bad();
        for (const ScalarCodebook& g : cb.given[k])
            if (g.bits() != givenBits[k]) bad();
    }
}

constexpr int kGivenT2 = 0, kGivenResidual0 = 1, kGivenResidual1 = 2;

}  // namespace

void checkChromaCodebooks(const ConditionalCodebooks& cb, const ChromaBits& bits) {
    const int given[3] = {bits.t[1], bits.residual[0], bits.residual[1]};
    checkShape(cb, bits.t[0], given, 3);
}

void ChromaBits::validate(int dim) const {
    checkBits(lightness, "lightness"), checkBits(t[0], "t1"), checkBits(t[1], "t2");
    checkBits(residual[0], "residual"), checkBits(residual[1], "residual");
    if (t[0] == 0) throw InputError("compression: t1 needs at least one bit");
    if (dim == 1 && t[1] != 0) throw InputError("compression: a curve has no t2 (give t2 0 bits)");
}

int ChromaBits::of(int k) const {
    const int all[kChromaCoordinates] = {lightness, t[0], t[1], residual[0], residual[1]};
    return k >= 0 && k < kChromaCoordinates ? all[k] : 0;
}

namespace {

// One image's coordinates before quantisation, per pixel (floats: 12 MPixel images): lightness,
// the position of its nearest manifold point, and its relative chroma, which the residual pass
// overwrites with the residual. Plus the spans of L, t1, t2.
// Uninitialised floats: every element is written before it is read, and zero-filling 5 x 48 MB
// per 12 MPixel image was a tenth of the encoder's time.
struct FloatBuffer {
    std::unique_ptr<float[]> data;
    size_t n = 0;
    void allocate(size_t count) {
        data = std::make_unique_for_overwrite<float[]>(count), n = count;
    }
    float& operator[](size_t i) { return data[i]; }
    const float& operator[](size_t i) const { return data[i]; }
    size_t size() const { return n; }
    bool empty() const { return n == 0; }
    const float* begin() const { return data.get(); }
    const float* end() const { return data.get() + n; }
};

struct Analysis {
    FloatBuffer L, t1, t2, c0, c1;
    Spans spans;
};

Analysis analyse(ConstImageView img, const ChromaCoordinates& coords, std::span<const uint8_t> mask,
                 int nthreads) {
    checkColour(img);
    const size_t n = size_t(img.width) * size_t(img.height);
    checkMask(mask, n);
    Analysis a;
    a.L.allocate(n), a.t1.allocate(n), a.c0.allocate(n), a.c1.allocate(n);
    if (coords.dim() == 2) a.t2.allocate(n);
    // Row by row, through a small CIELAB buffer (a whole-image one would be 144 MB at 12 MPixel).
    std::mutex m;
    parallelForRange(
        0, img.height,
        [&](int64_t y0, int64_t y1) {
            Spans sp;
            Image rowLab(img.width, 1, 3);
            for (int64_t y = y0; y < y1; ++y) {
                const ConstImageView row = img.region(0, int(y), img.width, 1);
                linearRgbToLabImage(row, rowLab.view(), 1);
                for (int x = 0; x < img.width; ++x) {
                    const size_t i = size_t(y) * size_t(img.width) + size_t(x);
                    const PixelChroma c =
                        pixelChroma(row.pixel(x, 0), rowLab.data() + 3 * size_t(x), coords);
                    const bool in = inRange(mask, i);
                    a.L[i] = float(c.lab.L), a.t1[i] = float(c.t[0]), a.c0[i] = float(c.q.a),
                    a.c1[i] = float(c.q.b);
                    sp.of[kCodeLightness].add(a.L[i], in), sp.of[kCodeT1].add(a.t1[i], in);
                    if (!a.t2.empty()) a.t2[i] = float(c.t[1]), sp.of[kCodeT2].add(a.t2[i], in);
                }
            }
            const std::lock_guard<std::mutex> lock(m);
            a.spans.merge(sp);
        },
        nthreads, 8);
    return a;
}

// The position as the decoder sees it, and the residual against the manifold there in the local
// frame: overwrites a.c0, a.c1 and returns their spans. Fills the L and position codes on the
// way when `codes` is given.
Spans residuals(Analysis& a, const ChromaCoordinates& coords, const Quantizer quant[],
                std::span<const uint8_t> mask, ChromaCodes* codes, int nthreads) {
    return parallelSpans(int64_t(a.L.size()), nthreads, [&](int64_t b, int64_t e, Spans& sp) {
        for (int64_t ii = b; ii < e; ++ii) {
            const size_t i = size_t(ii);
            const uint16_t c1 = quant[kCodeT1].code(a.t1[i]);
            const uint16_t c2 = quant[kCodeT2].bits > 0 ? quant[kCodeT2].code(a.t2[i]) : 0;
            if (codes) {
                if (quant[kCodeLightness].bits > 0)
                    codes->codes[kCodeLightness][i] = quant[kCodeLightness].code(a.L[i]);
                codes->codes[kCodeT1][i] = c1;
                if (quant[kCodeT2].bits > 0) codes->codes[kCodeT2][i] = c2;
            }
            const double tq[2] = {quant[kCodeT1].value(c1),
                                  quant[kCodeT2].bits > 0 ? quant[kCodeT2].value(c2) : 0.0};
            double r0, r1;
            residualAt(coords, tq, a.c0[i], a.c1[i], r0, r1);
            a.c0[i] = float(r0), a.c1[i] = float(r1);
            const bool in = inRange(mask, i);
            sp.of[kCodeResidual0].add(a.c0[i], in), sp.of[kCodeResidual1].add(a.c1[i], in);
        }
    });
}

}  // namespace

ChromaRanges fitChromaRanges(const std::vector<ConstImageView>& images,
                             const std::vector<std::span<const uint8_t>>& masks,
                             const ChromaCoordinates& coords, const ChromaBits& bits,
                             int nthreads) {
    bits.validate(coords.dim());
    checkTraining(images, masks);
    // Positions over all images first: the residuals depend on the quantised positions.
    Spans first;
    for (size_t k = 0; k < images.size(); ++k)
        first.merge(analyse(images[k], coords, masks[k], nthreads).spans);
    Quantizer q[kChromaCoordinates];
    for (int k = 0; k < 3; ++k) q[k] = first.of[k].quantizer(std::max(bits.of(k), 1));
    q[kCodeT2].bits = bits.t[1];
    Spans second;
    for (size_t k = 0; k < images.size(); ++k) {
        Analysis a = analyse(images[k], coords, masks[k], nthreads);
        second.merge(residuals(a, coords, q, masks[k], nullptr, nthreads));
    }
    for (int k = 3; k < kChromaCoordinates; ++k) q[k] = second.of[k].quantizer(1);
    ChromaRanges r;
    for (int k = 0; k < kChromaCoordinates; ++k) r.lo[k] = q[k].lo, r.hi[k] = q[k].hi;
    return r;
}

ChromaCodes encodeChroma(ConstImageView img, const ChromaCoordinates& coords,
                         const ChromaBits& bits, std::span<const uint8_t> mask, int nthreads,
                         const ChromaRanges* fixed) {
    bits.validate(coords.dim());
    Analysis a = analyse(img, coords, mask, nthreads);
    const size_t n = a.L.size();
    ChromaCodes out;
    out.width = img.width, out.height = img.height, out.bits = bits;
    for (int k = 0; k < kChromaCoordinates; ++k)
        if (out.bitsOf(k) > 0) out.codes[k].resize(n);
    auto quantizerFor = [&](int k, const Span2& span) {
        if (!fixed) return span.quantizer(out.bitsOf(k));
        const bool ok = std::isfinite(fixed->lo[k]) && std::isfinite(fixed->hi[k]) &&
                        fixed->hi[k] > fixed->lo[k];
        if (!ok) throw InputError("compression: a fixed range is empty or not finite");
        return Quantizer{fixed->lo[k], fixed->hi[k], out.bitsOf(k)};
    };
    // Lightness and positions first; then the residual against the manifold at the quantised
    // position, which is what the decoder will see.
    if (bits.lightness == 0) out.lightness.assign(a.L.begin(), a.L.end());
    Quantizer quant[kChromaCoordinates];
    for (int k = 0; k < 3; ++k)
        if (out.bitsOf(k) > 0) quant[k] = quantizerFor(k, a.spans.of[k]);
    const Spans second = residuals(a, coords, quant, mask, &out, nthreads);
    const int c0 = kCodeResidual0, c1 = kCodeResidual1;
    if (out.bitsOf(c0) > 0) quant[c0] = quantizerFor(c0, second.of[c0]);
    if (out.bitsOf(c1) > 0) quant[c1] = quantizerFor(c1, second.of[c1]);
    if (out.bitsOf(c0) > 0 || out.bitsOf(c1) > 0)
        parallelForRange(
            0, int64_t(n),
            [&](int64_t b, int64_t e) {
                for (int64_t i = b; i < e; ++i) {
                    if (out.bitsOf(c0) > 0)
                        out.codes[c0][size_t(i)] = quant[c0].code(a.c0[size_t(i)]);
                    if (out.bitsOf(c1) > 0)
                        out.codes[c1][size_t(i)] = quant[c1].code(a.c1[size_t(i)]);
                }
            },
            nthreads, 16384);
    for (int k = 0; k < kChromaCoordinates; ++k)
        out.ranges.lo[k] = quant[k].lo, out.ranges.hi[k] = quant[k].hi;
    return out;
}

Image decodeChroma(const ChromaCodes& codes, const ChromaCoordinates& coords, int nthreads) {
    codes.bits.validate(coords.dim());
    const size_t n = size_t(codes.width) * size_t(codes.height);
    for (int k = 0; k < kChromaCoordinates; ++k) {
        const size_t expected = codes.bitsOf(k) > 0 ? n : 0;
        if (codes.codes[k].size() != expected)
            throw InputError("compression: the codes do not match the image size");
    }
    if (codes.bits.lightness == 0 && codes.lightness.size() != n)
        throw InputError("compression: the lightness does not match the image size");
    Quantizer quant[kChromaCoordinates];
    for (int k = 0; k < kChromaCoordinates; ++k) {
        const double lo = codes.ranges.lo[k], hi = codes.ranges.hi[k];
        const bool ok = std::isfinite(lo) && std::isfinite(hi) && hi > lo;
        quant[k] = {ok ? lo : 0.0, ok ? hi : 1.0, codes.bitsOf(k)};
    }
    const ConditionalCodebooks& cb = codes.codebooks;
    const bool trained = !cb.empty();
    if (trained) checkChromaCodebooks(cb, codes.bits);
    // A coordinate's value: uniform over its range, or from the trained codebook (the dependent
    // ones chosen by the pixel's t1 code).
    auto value = [&](int k, size_t i) {
        if (codes.bitsOf(k) == 0) return 0.0;
        const uint16_t c = codes.codes[k][i];
        if (!trained || k == kCodeLightness) return quant[k].value(c);
        if (k == kCodeT1) return cb.first.value(c);
        const size_t c1 = std::min<size_t>(codes.codes[kCodeT1][i], cb.first.levels().size() - 1);
        return cb.given[k - kCodeT2][c1].value(c);
    };
    Image lab(codes.width, codes.height, 3);
    parallelFor(
        0, int64_t(n),
        [&](int64_t ii) {
            const size_t i = size_t(ii);
            const double Lraw =
                codes.bits.lightness > 0 ? value(kCodeLightness, i) : double(codes.lightness[i]);
            const double L = std::isfinite(Lraw) ? Lraw : 0.0;
            const double tq[2] = {value(kCodeT1, i), value(kCodeT2, i)};
            RelativeChroma e0, e1;
            const RelativeChroma on = coords.atWithFrame(tq, e0, e1);
            const double r0 = value(kCodeResidual0, i), r1 = value(kCodeResidual1, i);
            const double s = relativeChromaScale(L);
            float* p = lab.data() + 3 * i;
            p[0] = float(L), p[1] = float((on.a + r0 * e0.a + r1 * e1.a) * s),
            p[2] = float((on.b + r0 * e0.b + r1 * e1.b) * s);
        },
        nthreads, 4096);
    return labToFiniteLinearRgb(lab.view(), nthreads);
}

ConditionalCodebooks fitChromaCodebooks(const std::vector<ConstImageView>& images,
                                        const std::vector<std::span<const uint8_t>>& masks,
                                        const ChromaCoordinates& coords, const ChromaBits& bits,
                                        int nthreads, double uniformShare, size_t maxSamples) {
    bits.validate(coords.dim());
    checkTraining(images, masks);
    Samples s;
    forSamples(images, masks, &coords, strideFor(maskedCount(images, masks), maxSamples), nthreads,
               [&](float L, float, float, const RelativeChroma& q, const double t[2]) {
                   const double scale = relativeChromaScale(L);
                   s.a.push_back(float(q.a)), s.b.push_back(float(q.b));
                   s.t1.push_back(float(t[0])), s.t2.push_back(float(t[1])),
                       s.weight.push_back(float(scale * scale));
               });
    CodebookPrior prior;
    prior.uniformShare = uniformShare;
    ConditionalCodebooks cb;
    cb.first = ScalarCodebook::fit(s.t1, s.weight, bits.t[0], prior);
    const std::vector<uint16_t> c1 = codesOf(cb.first, s.t1);
    const int levels = int(cb.first.levels().size());
    if (bits.t[1] > 0) cb.given[kGivenT2] = fitGiven(c1, levels, s.t2, s.weight, bits.t[1], prior);
    // The residuals against the manifold at the quantised position, as the encoder takes them.
    std::vector<float> r0(s.t1.size()), r1(s.t1.size());
    for (size_t i = 0; i < s.t1.size(); ++i) {
        double tq[2] = {cb.first.value(c1[i]), 0.0};
        if (bits.t[1] > 0)
            tq[1] = cb.given[kGivenT2][c1[i]].value(cb.given[kGivenT2][c1[i]].code(s.t2[i]));
        double d0, d1;
        residualAt(coords, tq, s.a[i], s.b[i], d0, d1);
        r0[i] = float(d0), r1[i] = float(d1);
    }
    if (bits.residual[0] > 0)
        cb.given[kGivenResidual0] = fitGiven(c1, levels, r0, s.weight, bits.residual[0], prior);
    if (bits.residual[1] > 0)
        cb.given[kGivenResidual1] = fitGiven(c1, levels, r1, s.weight, bits.residual[1], prior);
    return cb;
}

ChromaCodes encodeChromaTrained(ConstImageView img, const ChromaCoordinates& coords,
                                const ChromaBits& bits, const ConditionalCodebooks& cb,
                                int nthreads) {
    bits.validate(coords.dim());
    checkChromaCodebooks(cb, bits);
    Analysis a = analyse(img, coords, {}, nthreads);
    const size_t n = a.L.size();
    ChromaCodes out;
    out.width = img.width, out.height = img.height, out.bits = bits, out.codebooks = cb;
    for (int k = 0; k < kChromaCoordinates; ++k)
        if (out.bitsOf(k) > 0) out.codes[k].resize(n);
    if (bits.lightness == 0) out.lightness.assign(a.L.begin(), a.L.end());
    // Lightness keeps the image's range; the chroma coordinates' ranges are unused.
    const Quantizer qL = a.spans.of[kCodeLightness].quantizer(std::max(bits.lightness, 1));
    out.ranges.lo[kCodeLightness] = qL.lo, out.ranges.hi[kCodeLightness] = qL.hi;
    for (int k = 1; k < kChromaCoordinates; ++k) out.ranges.lo[k] = 0, out.ranges.hi[k] = 1;
    parallelForRange(
        0, int64_t(n),
        [&](int64_t b, int64_t e) {
            for (int64_t ii = b; ii < e; ++ii) {
                const size_t i = size_t(ii);
                if (bits.lightness > 0) out.codes[kCodeLightness][i] = qL.code(a.L[i]);
                const uint16_t c1 = cb.first.code(a.t1[i]);
                out.codes[kCodeT1][i] = c1;
                double tq[2] = {cb.first.value(c1), 0.0};
                if (bits.t[1] > 0) {
                    const ScalarCodebook& g = cb.given[kGivenT2][c1];
                    const uint16_t c2 = g.code(a.t2[i]);
                    out.codes[kCodeT2][i] = c2, tq[1] = g.value(c2);
                }
                double r0, r1;
                residualAt(coords, tq, a.c0[i], a.c1[i], r0, r1);
                if (bits.residual[0] > 0)
                    out.codes[kCodeResidual0][i] = cb.given[kGivenResidual0][c1].code(r0);
                if (bits.residual[1] > 0)
                    out.codes[kCodeResidual1][i] = cb.given[kGivenResidual1][c1].code(r1);
            }
        },
        nthreads, 16384);
    return out;
}

}  // namespace appear
