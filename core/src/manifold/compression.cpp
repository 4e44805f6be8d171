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
    if (chromaStep < 1 || chromaStep > 4)
        throw InputError("compression: the chroma step must be 1..4 pixels, got " +
                         std::to_string(chromaStep));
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

// L per pixel; the position of the nearest manifold point and the relative chroma (which the
// residual pass overwrites with the residual) per chroma block; and the spans of L, t1, t2 (a
// block counts as masked in when any of its pixels is).
struct Analysis {
    FloatBuffer L, t1, t2, c0, c1;
    std::vector<uint8_t> blockIn;  // per block, non-zero = in the range mask (empty: all)
    Spans spans;
};

Lab finiteLab(const float rgb[3], const float lab[3]) {
    const bool finite = std::isfinite(rgb[0]) && std::isfinite(rgb[1]) && std::isfinite(rgb[2]) &&
                        std::isfinite(lab[0]) && std::isfinite(lab[1]) && std::isfinite(lab[2]);
    return finite ? Lab{lab[0], lab[1], lab[2]} : Lab{0, 0, 0};
}

Analysis analyse(ConstImageView img, const ChromaCoordinates& coords, std::span<const uint8_t> mask,
                 int step, int nthreads) {
    checkColour(img);
    const size_t n = size_t(img.width) * size_t(img.height);
    checkMask(mask, n);
    const int cw = (img.width + step - 1) / step, ch = (img.height + step - 1) / step;
    const size_t m = size_t(cw) * size_t(ch);
    Analysis a;
    a.L.allocate(n), a.t1.allocate(m), a.c0.allocate(m), a.c1.allocate(m);
    if (coords.dim() == 2) a.t2.allocate(m);
    if (!mask.empty()) a.blockIn.assign(m, 0);
    // A row of blocks at a time, through a small CIELAB buffer (a whole-image one would be 144 MB
    // at 12 MPixel).
    std::mutex mutex;
    parallelForRange(
        0, ch,
        [&](int64_t by0, int64_t by1) {
            Spans sp;
            Image rowLab(img.width, 1, 3);
            const size_t blocks = size_t(cw);
            std::vector<double> sumA(blocks), sumB(blocks), weight(blocks);
            for (int64_t by = by0; by < by1; ++by) {
                std::fill(sumA.begin(), sumA.end(), 0.0), std::fill(sumB.begin(), sumB.end(), 0.0);
                std::fill(weight.begin(), weight.end(), 0.0);
                const size_t block0 = size_t(by) * size_t(cw);
                const int yEnd = std::min(img.height, int(by + 1) * step);
                for (int y = int(by) * step; y < yEnd; ++y) {
                    const ConstImageView row = img.region(0, y, img.width, 1);
                    linearRgbToLabImage(row, rowLab.view(), 1);
                    for (int x = 0; x < img.width; ++x) {
                        const size_t i = size_t(y) * size_t(img.width) + size_t(x);
                        const Lab lab = finiteLab(row.pixel(x, 0), rowLab.data() + 3 * size_t(x));
                        const RelativeChroma q = relativeChroma(lab);
                        const double s = relativeChromaScale(lab.L), w = s * s;
                        const size_t bx = size_t(x / step);
                        sumA[bx] += w * q.a, sumB[bx] += w * q.b, weight[bx] += w;
                        a.L[i] = float(lab.L);
                        const bool in = inRange(mask, i);
                        sp.of[kCodeLightness].add(a.L[i], in);
                        if (in && !a.blockIn.empty()) a.blockIn[block0 + bx] = 1;
                    }
                }
                for (size_t bx = 0; bx < blocks; ++bx) {
                    const size_t j = block0 + bx;
                    // weight >= 1 per pixel: relativeChromaScale is at least 1.
                    const RelativeChroma q{sumA[bx] / weight[bx], sumB[bx] / weight[bx]};
                    double t[2] = {0, 0};
                    coords.nearest(q, t);
                    a.t1[j] = float(t[0]), a.c0[j] = float(q.a), a.c1[j] = float(q.b);
                    const bool in = a.blockIn.empty() || a.blockIn[j] != 0;
                    sp.of[kCodeT1].add(a.t1[j], in);
                    if (!a.t2.empty()) a.t2[j] = float(t[1]), sp.of[kCodeT2].add(a.t2[j], in);
                }
            }
            const std::lock_guard<std::mutex> lock(mutex);
            a.spans.merge(sp);
        },
        nthreads, 1);
    return a;
}

// The position as the decoder sees it, and the residual against the manifold there in the local
// frame: overwrites a.c0, a.c1 (per block) and returns their spans. Fills the position codes on
// the way when `codes` is given.
Spans residuals(Analysis& a, const ChromaCoordinates& coords, const Quantizer quant[],
                ChromaCodes* codes, int nthreads) {
    return parallelSpans(int64_t(a.t1.size()), nthreads, [&](int64_t b, int64_t e, Spans& sp) {
        for (int64_t jj = b; jj < e; ++jj) {
            const size_t j = size_t(jj);
            const uint16_t c1 = quant[kCodeT1].code(a.t1[j]);
            const uint16_t c2 = quant[kCodeT2].bits > 0 ? quant[kCodeT2].code(a.t2[j]) : 0;
            if (codes) {
                codes->codes[kCodeT1][j] = c1;
                if (quant[kCodeT2].bits > 0) codes->codes[kCodeT2][j] = c2;
            }
            const double tq[2] = {quant[kCodeT1].value(c1),
                                  quant[kCodeT2].bits > 0 ? quant[kCodeT2].value(c2) : 0.0};
            double r0, r1;
            residualAt(coords, tq, a.c0[j], a.c1[j], r0, r1);
            a.c0[j] = float(r0), a.c1[j] = float(r1);
            const bool in = a.blockIn.empty() || a.blockIn[j] != 0;
            sp.of[kCodeResidual0].add(a.c0[j], in), sp.of[kCodeResidual1].add(a.c1[j], in);
        }
    });
}

// The lightness codes (or the kept floats) of every pixel.
void codeLightness(const Analysis& a, const Quantizer& q, ChromaCodes& out, int nthreads) {
    if (q.bits == 0) {
        out.lightness.assign(a.L.begin(), a.L.end());
        return;
    }
    out.codes[kCodeLightness].resize(a.L.size());
    parallelForRange(
        0, int64_t(a.L.size()),
        [&](int64_t b, int64_t e) {
            for (int64_t i = b; i < e; ++i)
                out.codes[kCodeLightness][size_t(i)] = q.code(a.L[size_t(i)]);
        },
        nthreads, 16384);
}

// Sized codes for these bits: per pixel for lightness, per block for the chroma (none for a 0-bit
// coordinate; lightness's are filled by codeLightness).
ChromaCodes sizedCodes(ConstImageView img, const ChromaBits& bits) {
    ChromaCodes out;
    out.width = img.width, out.height = img.height, out.bits = bits;
    for (int k = kCodeT1; k < kChromaCoordinates; ++k)
        if (out.bitsOf(k) > 0) out.codes[k].resize(out.samplesOf(k));
    return out;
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
        first.merge(analyse(images[k], coords, masks[k], bits.chromaStep, nthreads).spans);
    Quantizer q[kChromaCoordinates];
    for (int k = 0; k < 3; ++k) q[k] = first.of[k].quantizer(std::max(bits.of(k), 1));
    q[kCodeT2].bits = bits.t[1];
    Spans second;
    for (size_t k = 0; k < images.size(); ++k) {
        Analysis a = analyse(images[k], coords, masks[k], bits.chromaStep, nthreads);
        second.merge(residuals(a, coords, q, nullptr, nthreads));
    }
    // The residuals' ranges keep 0 on their grid, as an image's own do (encodeChroma).
    for (int k = 3; k < kChromaCoordinates; ++k)
        q[k] = zeroAnchored(second.of[k].quantizer(std::max(bits.of(k), 1)));
    ChromaRanges r;
    for (int k = 0; k < kChromaCoordinates; ++k) r.lo[k] = q[k].lo, r.hi[k] = q[k].hi;
    return r;
}

ChromaCodes encodeChroma(ConstImageView img, const ChromaCoordinates& coords,
                         const ChromaBits& bits, std::span<const uint8_t> mask, int nthreads,
                         const ChromaRanges* fixed) {
    bits.validate(coords.dim());
    Analysis a = analyse(img, coords, mask, bits.chromaStep, nthreads);
    ChromaCodes out = sizedCodes(img, bits);
    auto quantizerFor = [&](int k, const Span2& span) {
        if (!fixed) return span.quantizer(out.bitsOf(k));
        const bool ok = std::isfinite(fixed->lo[k]) && std::isfinite(fixed->hi[k]) &&
                        fixed->hi[k] > fixed->lo[k];
        if (!ok) throw InputError("compression: a fixed range is empty or not finite");
        return Quantizer{fixed->lo[k], fixed->hi[k], out.bitsOf(k)};
    };
    // Lightness and positions first; then the residual against the manifold at the quantised
    // position, which is what the decoder will see.
    Quantizer quant[kChromaCoordinates];
    for (int k = 0; k < 3; ++k)
        if (out.bitsOf(k) > 0) quant[k] = quantizerFor(k, a.spans.of[k]);
    codeLightness(a, quant[kCodeLightness], out, nthreads);
    const Spans second = residuals(a, coords, quant, &out, nthreads);
    const int c0 = kCodeResidual0, c1 = kCodeResidual1;
    // The image's own residual ranges keep 0 on their grid (zeroAnchored); fixed ones are the
    // caller's.
    for (const int k : {c0, c1})
        if (out.bitsOf(k) > 0)
            quant[k] =
                fixed ? quantizerFor(k, second.of[k]) : zeroAnchored(quantizerFor(k, second.of[k]));
    if (out.bitsOf(c0) > 0 || out.bitsOf(c1) > 0)
        parallelForRange(
            0, int64_t(a.c0.size()),
            [&](int64_t b, int64_t e) {
                for (int64_t j = b; j < e; ++j) {
                    if (out.bitsOf(c0) > 0)
                        out.codes[c0][size_t(j)] = quant[c0].code(a.c0[size_t(j)]);
                    if (out.bitsOf(c1) > 0)
                        out.codes[c1][size_t(j)] = quant[c1].code(a.c1[size_t(j)]);
                }
            },
            nthreads, 16384);
    for (int k = 0; k < kChromaCoordinates; ++k)
        out.ranges.lo[k] = quant[k].lo, out.ranges.hi[k] = quant[k].hi;
    return out;
}

namespace {

// Where pixel x falls between the chroma samples, whose centres are at (k + 0.5) * step - 0.5:
// the left sample, the right one (clamped at the edges) and the fraction towards it.
struct Between {
    size_t k0, k1;
    double f;
};
Between between(int x, int step, int samples) {
    const double u = (double(x) + 0.5) / double(step) - 0.5;
    const double k = std::floor(u);
    const int k0 = std::clamp(int(k), 0, samples - 1), k1 = std::min(k0 + 1, samples - 1);
    return {size_t(k0), size_t(k1), u < 0 ? 0.0 : std::min(u - k, 1.0)};
}

// The mean lightness of block j's pixels (at most step x step of them).
double blockMean(const std::vector<float>& L, int width, int height, int step, size_t j,
                 size_t blocksPerRow) {
    const int bx = int(j % blocksPerRow), by = int(j / blocksPerRow);
    const int x1 = std::min(width, (bx + 1) * step), y1 = std::min(height, (by + 1) * step);
    double sum = 0;
    int count = 0;
    for (int y = by * step; y < y1; ++y)
        for (int x = bx * step; x < x1; ++x)
            sum += L[size_t(y) * size_t(width) + size_t(x)], ++count;
    return sum / std::max(count, 1);
}

// How much a pixel of lightness L takes the chroma of a block of mean lightness blockL: joint
// bilateral upsampling (Kopf et al. 2007) with the decoded lightness as the guide, so a pixel on
// an object's edge takes the chroma of the blocks on its own side. The width (kLightnessSigma,
// in CIELAB L) is wider than lightness's texture within an object and narrower than the steps
// between objects; the floor keeps every weight positive, so a pixel unlike all four blocks
// falls back to plain bilinear interpolation.
constexpr double kLightnessSigma = 6.0;
inline double lightnessAffinity(double L, double blockL) {
    const double d = (L - blockL) / kLightnessSigma;
    return std::exp(-0.5 * d * d) + 1e-6;
}

}  // namespace

Image decodeChroma(const ChromaCodes& codes, const ChromaCoordinates& coords, int nthreads) {
    codes.bits.validate(coords.dim());
    const size_t n = size_t(codes.width) * size_t(codes.height);
    for (int k = 0; k < kChromaCoordinates; ++k) {
        const size_t expected = codes.bitsOf(k) > 0 ? codes.samplesOf(k) : 0;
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
    // A coordinate's value at code index i (a pixel for lightness, a block otherwise): uniform
    // over its range, or from the trained codebook (the dependent ones chosen by the block's t1
    // code).
    auto value = [&](int k, size_t i) {
        if (codes.bitsOf(k) == 0) return 0.0;
        const uint16_t c = codes.codes[k][i];
        if (!trained || k == kCodeLightness) return quant[k].value(c);
        if (k == kCodeT1) return cb.first.value(c);
        const size_t c1 = std::min<size_t>(codes.codes[kCodeT1][i], cb.first.levels().size() - 1);
        return cb.given[k - kCodeT2][c1].value(c);
    };
    // Lightness per pixel, then the relative chroma of every block, then per pixel: interpolated
    // between the four nearest blocks and scaled by the pixel's own L + 16.
    std::vector<float> L(n);
    parallelFor(
        0, int64_t(n),
        [&](int64_t ii) {
            const size_t i = size_t(ii);
            const double v =
                codes.bits.lightness > 0 ? value(kCodeLightness, i) : double(codes.lightness[i]);
            L[i] = std::isfinite(v) ? float(v) : 0.0f;
        },
        nthreads, 16384);
    const int cw = codes.chromaWidth(), ch = codes.chromaHeight(), step = codes.bits.chromaStep;
    std::vector<RelativeChroma> q(size_t(cw) * size_t(ch));
    std::vector<float> blockL(q.size());
    parallelFor(
        0, int64_t(q.size()),
        [&](int64_t jj) {
            const size_t j = size_t(jj);
            const double tq[2] = {value(kCodeT1, j), value(kCodeT2, j)};
            RelativeChroma e0, e1;
            const RelativeChroma on = coords.atWithFrame(tq, e0, e1);
            const double r0 = value(kCodeResidual0, j), r1 = value(kCodeResidual1, j);
            q[j] = {on.a + r0 * e0.a + r1 * e1.a, on.b + r0 * e0.b + r1 * e1.b};
            blockL[j] = float(blockMean(L, codes.width, codes.height, step, j, size_t(cw)));
        },
        nthreads, 1024);
    Image lab(codes.width, codes.height, 3);
    parallelFor(
        0, codes.height,
        [&](int64_t y) {
            const Between by = between(int(y), step, ch);
            for (int x = 0; x < codes.width; ++x) {
                const size_t i = size_t(y) * size_t(codes.width) + size_t(x);
                const Between bx = between(x, step, cw);
                const size_t at[4] = {by.k0 * size_t(cw) + bx.k0, by.k0 * size_t(cw) + bx.k1,
                                      by.k1 * size_t(cw) + bx.k0, by.k1 * size_t(cw) + bx.k1};
                const double bilinear[4] = {(1 - bx.f) * (1 - by.f), bx.f * (1 - by.f),
                                            (1 - bx.f) * by.f, bx.f * by.f};
                double wa = 0, wb = 0, wsum = 0;
                for (int k = 0; k < 4; ++k) {
                    const double w = bilinear[k] * lightnessAffinity(L[i], blockL[at[k]]);
                    wa += w * q[at[k]].a, wb += w * q[at[k]].b, wsum += w;
                }
                const double s = relativeChromaScale(L[i]) / wsum;  // wsum > 0: see affinity
                float* p = lab.data() + 3 * i;
                p[0] = L[i], p[1] = float(wa * s), p[2] = float(wb * s);
            }
        },
        nthreads);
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
    Analysis a = analyse(img, coords, {}, bits.chromaStep, nthreads);
    ChromaCodes out = sizedCodes(img, bits);
    out.codebooks = cb;
    // Lightness keeps the image's range; the chroma coordinates' ranges are unused.
    const Quantizer qL = a.spans.of[kCodeLightness].quantizer(bits.lightness);
    codeLightness(a, qL, out, nthreads);
    out.ranges.lo[kCodeLightness] = qL.lo, out.ranges.hi[kCodeLightness] = qL.hi;
    for (int k = 1; k < kChromaCoordinates; ++k) out.ranges.lo[k] = 0, out.ranges.hi[k] = 1;
    parallelForRange(
        0, int64_t(a.t1.size()),
        [&](int64_t b, int64_t e) {
            for (int64_t jj = b; jj < e; ++jj) {
                const size_t j = size_t(jj);
                const uint16_t c1 = cb.first.code(a.t1[j]);
                out.codes[kCodeT1][j] = c1;
                double tq[2] = {cb.first.value(c1), 0.0};
                if (bits.t[1] > 0) {
                    const ScalarCodebook& g = cb.given[kGivenT2][c1];
                    const uint16_t c2 = g.code(a.t2[j]);
                    out.codes[kCodeT2][j] = c2, tq[1] = g.value(c2);
                }
                double r0, r1;
                residualAt(coords, tq, a.c0[j], a.c1[j], r0, r1);
                if (bits.residual[0] > 0)
                    out.codes[kCodeResidual0][j] = cb.given[kGivenResidual0][c1].code(r0);
                if (bits.residual[1] > 0)
                    out.codes[kCodeResidual1][j] = cb.given[kGivenResidual1][c1].code(r1);
            }
        },
        nthreads, 16384);
    return out;
}

}  // namespace appear
