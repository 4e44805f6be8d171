#include <appear/manifold/compression.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <appear/color/lab.h>
#include <appear/color/srgb.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {
namespace {

// Uniform quantiser of [lo, hi] onto 2^bits levels (the end points are levels).
uint16_t quantize(double v, double lo, double hi, int bits) {
    const double levels = double((1u << bits) - 1);
    const double u = std::isfinite(v) ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.0;
    return uint16_t(std::lround(u * levels));
}
double dequantize(uint16_t q, double lo, double hi, int bits) {
    const double levels = double((1u << bits) - 1);
    return lo + (hi - lo) * double(q) / levels;
}

void checkBits(int b, const char* what) {
    if (b < 0 || b > 16) throw InputError(std::string("compression: ") + what + " bits must be in [0, 16], got " + std::to_string(b));
}

}  // namespace

void ChromaBits::validate(int dim) const {
    checkBits(t[0], "t1"), checkBits(t[1], "t2"), checkBits(residual[0], "residual"), checkBits(residual[1], "residual");
    if (t[0] == 0) throw InputError("compression: t1 needs at least one bit");
    if (dim == 1 && t[1] != 0) throw InputError("compression: a curve has no t2");
}

namespace {

// CIELAB chroma relative to lightness, (a, b) / (L + 16): under pure shading of a colour (a
// scale of its linear RGB) L + 16, a and b all scale by the same cube root, so this is what a
// class's colours share at every lightness.
constexpr double kLightnessOffset = 16.0;

struct Normalised {
    double a, b;
};
Normalised normalise(const Lab& c) {
    const double s = 1.0 / std::max(c.L + kLightnessOffset, 1.0);
    return {c.a * s, c.b * s};
}

// The manifold's dense samples in normalised chroma, and their coordinates.
struct ChromaSamples {
    std::vector<Normalised> chroma;
    std::vector<double> t1, t2;
    explicit ChromaSamples(const Manifold& m) {
        const int per = m.dim() == 1 ? 8 : 2;
        const int w = (m.width() - 1) * per + 1, h = m.dim() == 1 ? 1 : (m.height() - 1) * per + 1;
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                const double u = double(i) / double(w - 1), v = h > 1 ? double(j) / double(h - 1) : 0.0;
                chroma.push_back(normalise(m.evaluateLab(u, v)));
                t1.push_back(u), t2.push_back(v);
            }
    }
    size_t nearest(const Normalised& q) const {
        size_t best = 0;
        double bd = 1e300;
        for (size_t k = 0; k < chroma.size(); ++k) {
            const double da = chroma[k].a - q.a, db = chroma[k].b - q.b, d = da * da + db * db;
            if (d < bd) bd = d, best = k;
        }
        return best;
    }
};

}  // namespace

ChromaCodes encodeChroma(ConstImageView img, const Manifold& m, const ChromaBits& bits, int nthreads) {
    bits.validate(m.dim());
    if (img.channels < 3) throw InputError("compression: the image needs three colour channels");
    ChromaCodes out;
    out.width = img.width, out.height = img.height, out.bits = bits;
    const size_t n = size_t(img.width) * size_t(img.height);
    out.lightness.resize(n);
    const int b[4] = {bits.t[0], bits.t[1], bits.residual[0], bits.residual[1]};
    out.codes.resize(4);
    for (int k = 0; k < 4; ++k)
        if (b[k] > 0) out.codes[size_t(k)].resize(n);
    const ChromaSamples samples(m);
    // Per pixel: lightness, normalised chroma and the manifold position that predicts it best.
    std::vector<Normalised> q(n);
    std::vector<double> pos[2] = {std::vector<double>(n), std::vector<double>(n)};
    parallelFor(
        0, img.height,
        [&](int64_t y) {
            for (int x = 0; x < img.width; ++x) {
                const float* p = img.pixel(x, int(y));
                Lab lab = linearRgbToLab({p[0], p[1], p[2]});
                if (!std::isfinite(lab.L) || !std::isfinite(lab.a) || !std::isfinite(lab.b)) lab = {0, 0, 0};
                const size_t i = size_t(y) * size_t(img.width) + size_t(x);
                out.lightness[i] = float(lab.L);
                q[i] = normalise(lab);
                const size_t k = samples.nearest(q[i]);
                pos[0][i] = samples.t1[k], pos[1][i] = samples.t2[k];
            }
        },
        nthreads);
    auto range = [&](int k, const std::vector<double>& v) {
        double lo = 1e300, hi = -1e300;
        for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
        if (!(hi > lo)) hi = lo + 1e-9;  // a constant coordinate
        out.lo[k] = lo, out.hi[k] = hi;
    };
    // Positions first; the residual is taken against the manifold's chroma at the *quantised*
    // position, as the decoder sees it (closed loop), so that quantisation error is not lost.
    std::vector<double> tq[2] = {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    for (int k = 0; k < 2; ++k) {
        if (b[k] == 0) continue;
        range(k, pos[k]);
        for (size_t i = 0; i < n; ++i) {
            out.codes[size_t(k)][i] = quantize(pos[k][i], out.lo[k], out.hi[k], b[k]);
            tq[k][i] = dequantize(out.codes[size_t(k)][i], out.lo[k], out.hi[k], b[k]);
        }
    }
    std::vector<double> residual[2] = {std::vector<double>(n), std::vector<double>(n)};
    parallelFor(
        0, int64_t(n),
        [&](int64_t ii) {
            const size_t i = size_t(ii);
            const Normalised on = normalise(m.evaluateLab(tq[0][i], tq[1][i]));
            residual[0][i] = q[i].a - on.a, residual[1][i] = q[i].b - on.b;
        },
        nthreads, 1024);
    for (int k = 2; k < 4; ++k) {
        if (b[k] == 0) continue;
        range(k, residual[k - 2]);
        for (size_t i = 0; i < n; ++i) out.codes[size_t(k)][i] = quantize(residual[k - 2][i], out.lo[k], out.hi[k], b[k]);
    }
    return out;
}

Image decodeChroma(const ChromaCodes& codes, const Manifold& m, int nthreads) {
    Image out(codes.width, codes.height, 3);
    const int b[4] = {codes.bits.t[0], codes.bits.t[1], codes.bits.residual[0], codes.bits.residual[1]};
    parallelFor(
        0, codes.height,
        [&](int64_t y) {
            for (int x = 0; x < codes.width; ++x) {
                const size_t i = size_t(y) * size_t(codes.width) + size_t(x);
                double v[4] = {0, 0, 0, 0};
                for (int k = 0; k < 4; ++k)
                    if (b[k] > 0) v[k] = dequantize(codes.codes[size_t(k)][i], codes.lo[k], codes.hi[k], b[k]);
                const Normalised on = normalise(m.evaluateLab(v[0], v[1]));
                const double L = codes.lightness[i], s = std::max(L + kLightnessOffset, 1.0);
                const Rgb rgb = labToLinearRgb({L, (on.a + v[2]) * s, (on.b + v[3]) * s});
                float* p = out.data() + 3 * i;
                p[0] = float(rgb.r), p[1] = float(rgb.g), p[2] = float(rgb.b);
            }
        },
        nthreads);
    return out;
}

Image quantizeLabChroma(ConstImageView img, int bitsA, int bitsB, int nthreads) {
    checkBits(bitsA, "a"), checkBits(bitsB, "b");
    const size_t n = size_t(img.width) * size_t(img.height);
    std::vector<Lab> lab(n);
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float* p = img.pixel(x, y);
            Lab c = linearRgbToLab({p[0], p[1], p[2]});
            if (!std::isfinite(c.L) || !std::isfinite(c.a) || !std::isfinite(c.b)) c = {0, 0, 0};
            lab[size_t(y) * size_t(img.width) + size_t(x)] = c;
            lo[0] = std::min(lo[0], c.a), hi[0] = std::max(hi[0], c.a), lo[1] = std::min(lo[1], c.b), hi[1] = std::max(hi[1], c.b);
        }
    for (int k = 0; k < 2; ++k)
        if (!(hi[k] > lo[k])) hi[k] = lo[k] + 1;  // a flat channel: any range reproduces it
    Image out(img.width, img.height, 3);
    parallelFor(
        0, int64_t(n),
        [&](int64_t i) {
            Lab c = lab[size_t(i)];
            c.a = bitsA > 0 ? dequantize(quantize(c.a, lo[0], hi[0], bitsA), lo[0], hi[0], bitsA) : 0.5 * (lo[0] + hi[0]);
            c.b = bitsB > 0 ? dequantize(quantize(c.b, lo[1], hi[1], bitsB), lo[1], hi[1], bitsB) : 0.5 * (lo[1] + hi[1]);
            const Rgb rgb = labToLinearRgb(c);
            float* p = out.data() + 3 * size_t(i);
            p[0] = float(rgb.r), p[1] = float(rgb.g), p[2] = float(rgb.b);
        },
        nthreads, 4096);
    return out;
}

Image quantizeSrgb(ConstImageView img, int bitsPerChannel, int nthreads) {
    checkBits(bitsPerChannel, "RGB");
    if (bitsPerChannel == 0) throw InputError("compression: RGB needs at least one bit per channel");
    Image out(img.width, img.height, 3);
    parallelFor(
        0, img.height,
        [&](int64_t y) {
            for (int x = 0; x < img.width; ++x) {
                const float* p = img.pixel(x, int(y));
                float* o = out.data() + 3 * (size_t(y) * size_t(img.width) + size_t(x));
                for (int k = 0; k < 3; ++k)
                    o[k] = float(srgbDecode(dequantize(quantize(srgbEncode(double(p[k])), 0, 1, bitsPerChannel), 0, 1, bitsPerChannel)));
            }
        },
        nthreads);
    return out;
}

}  // namespace appear
