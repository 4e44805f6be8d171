#include <appear/balance/baselines.h>

#include <algorithm>
#include <cmath>

#include <appear/image/gaussian_blur.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {
namespace {

const char* kNames[] = {"grey-world",     "white-patch", "robust-white-patch",
                        "shades-of-grey", "grey-edge-1", "grey-edge-2"};

// Rec.709 luminance weights: the normalisation that keeps grey's brightness.
double luminance(const Rgb& c) {
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

std::vector<uint8_t> usableMask(ConstImageView img, const std::vector<uint8_t>& mask,
                                const BaselineParams& bp) {
    std::vector<uint8_t> use(size_t(img.width) * size_t(img.height));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const size_t i = size_t(y) * size_t(img.width) + size_t(x);
            use[i] =
                (mask.empty() || mask[i]) && usableForIlluminant(img.pixel(x, y), bp.clip, bp.dark)
                    ? 1
                    : 0;
        }
    return use;
}

IlluminantEstimate finish(const double e[3], int64_t used) {
    IlluminantEstimate out;
    out.usedPixels = used;
    const Rgb l{e[0], e[1], e[2]};
    if (used == 0 || !(luminance(l) > 0) || !std::isfinite(luminance(l))) {
        out.fallback = true;
        return out;
    }
    out.illuminant = normaliseIlluminant(l);
    return out;
}

// Minkowski p-norm mean of per-channel values v (three per used pixel): (mean v^p)^(1/p).
void minkowski(const std::vector<float>& v, double p, double e[3]) {
    double s[3] = {0, 0, 0};
    const size_t n = v.size() / 3;
    // Scaled by the channel maximum first so that v^p cannot overflow for p up to 20.
    double vmax[3] = {0, 0, 0};
    for (size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) vmax[k] = std::max(vmax[k], double(v[3 * i + size_t(k)]));
    for (size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k)
            if (vmax[k] > 0) s[k] += std::pow(double(v[3 * i + size_t(k)]) / vmax[k], p);
    for (int k = 0; k < 3; ++k)
        e[k] = n > 0 && vmax[k] > 0 ? vmax[k] * std::pow(s[k] / double(n), 1.0 / p) : 0.0;
}

}  // namespace

bool usableForIlluminant(const float* p, double clip, double dark) {
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(p[k]) || p[k] >= clip) return false;
    return p[0] > dark || p[1] > dark || p[2] > dark;
}

const char* toString(BaselineMethod m) {
    return kNames[int(m)];
}

BaselineMethod parseBaselineMethod(const std::string& text) {
    for (int i = 0; i < 6; ++i)
        if (text == kNames[i]) return BaselineMethod(i);
    throw InputError("unknown white-balance method '" + text +
                     "' (expected grey-world, white-patch, robust-white-patch, shades-of-grey, "
                     "grey-edge-1 or grey-edge-2)");
}

void BaselineParams::validate() const {
    if (!(percentile > 0 && percentile <= 1))
        throw InputError("white balance: the percentile must be in (0, 1]");
    if (!(minkowski >= 1 && minkowski <= 20))
        throw InputError("white balance: the Minkowski p must be in [1, 20]");
    if (!(edgeSigma >= 0 && edgeSigma <= 50))
        throw InputError("white balance: the edge sigma must be in [0, 50] pixels");
    if (!(clip > dark && dark >= 0)) throw InputError("white balance: need 0 <= dark < clip");
}

Rgb normaliseIlluminant(const Rgb& l) {
    double c[3] = {l.r, l.g, l.b};
    double mx = 0;
    for (double& v : c) {
        if (!std::isfinite(v) || v < 0) v = 0;
        mx = std::max(mx, v);
    }
    if (!(mx > 0)) return {1, 1, 1};
    for (double& v : c) v = std::max(v, 1e-6 * mx);
    const double y = luminance({c[0], c[1], c[2]});
    return {c[0] / y, c[1] / y, c[2] / y};
}

Rgb correctionGains(const Rgb& illuminant) {
    const Rgb l = normaliseIlluminant(illuminant);
    return {1 / l.r, 1 / l.g, 1 / l.b};
}

void correctIlluminant(ImageView img, const Rgb& illuminant, int nthreads) {
    const Rgb gains = correctionGains(illuminant);
    const float g[3] = {float(gains.r), float(gains.g), float(gains.b)};
    parallelFor(
        0, img.height,
        [&](int64_t y) {
            for (int x = 0; x < img.width; ++x) {
                float* p = img.pixel(x, int(y));
                for (int k = 0; k < 3; ++k) p[k] *= g[k];
            }
        },
        nthreads);
}

IlluminantEstimate estimateBaseline(ConstImageView img, const std::vector<uint8_t>& mask,
                                    BaselineMethod method, const BaselineParams& bp, int nthreads) {
    bp.validate();
    if (img.channels < 3) throw InputError("white balance: the image needs three colour channels");
    if (!mask.empty() && mask.size() != size_t(img.width) * size_t(img.height))
        throw InputError("white balance: the mask's size does not match the image's");
    const std::vector<uint8_t> use = usableMask(img, mask, bp);
    std::vector<float> values;  // three per used pixel
    double e[3] = {0, 0, 0};

    if (method == BaselineMethod::GreyEdge1 || method == BaselineMethod::GreyEdge2) {
        const Image blurred = gaussianBlur(img, bp.edgeSigma, nthreads);
        const int w = img.width, h = img.height;
        auto at = [&](int x, int y, int k) {
            return double(blurred.data()[(size_t(std::clamp(y, 0, h - 1)) * size_t(w) +
                                          size_t(std::clamp(x, 0, w - 1))) *
                                             size_t(blurred.channels()) +
                                         size_t(k)]);
        };
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (!use[size_t(y) * size_t(w) + size_t(x)]) continue;
                for (int k = 0; k < 3; ++k) {
                    double m;
                    if (method == BaselineMethod::GreyEdge1) {
                        const double dx = 0.5 * (at(x + 1, y, k) - at(x - 1, y, k));
                        const double dy = 0.5 * (at(x, y + 1, k) - at(x, y - 1, k));
                        m = std::sqrt(dx * dx + dy * dy);
                    } else {
                        const double c = at(x, y, k);
                        const double dxx = at(x + 1, y, k) - 2 * c + at(x - 1, y, k);
                        const double dyy = at(x, y + 1, k) - 2 * c + at(x, y - 1, k);
                        const double dxy = 0.25 * (at(x + 1, y + 1, k) - at(x + 1, y - 1, k) -
                                                   at(x - 1, y + 1, k) + at(x - 1, y - 1, k));
                        m = std::sqrt(dxx * dxx + dyy * dyy + 2 * dxy * dxy);
                    }
                    values.push_back(float(m));
                }
            }
        minkowski(values, bp.minkowski, e);
        // A flat image has no edges: nothing to estimate from.
        const bool flat = !(e[0] > 0 || e[1] > 0 || e[2] > 0);
        return finish(e, flat ? 0 : int64_t(values.size() / 3));
    }

    if (method == BaselineMethod::RobustWhitePatch) {
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x)
                if (use[size_t(y) * size_t(img.width) + size_t(x)]) {
                    const float* p = img.pixel(x, y);
                    values.insert(values.end(), {std::max(p[0], 0.0f), std::max(p[1], 0.0f),
                                                 std::max(p[2], 0.0f)});
                }
        const size_t n = values.size() / 3;
        if (n == 0) return finish(e, 0);
        std::vector<float> ch(n);
        for (int k = 0; k < 3; ++k) {
            for (size_t i = 0; i < n; ++i) ch[i] = values[3 * i + size_t(k)];
            const size_t at = std::min(n - 1, size_t(bp.percentile * double(n - 1) + 0.5));
            std::nth_element(ch.begin(), ch.begin() + long(at), ch.end());
            e[k] = ch[at];
        }
        return finish(e, int64_t(n));
    }
    // Grey world, white patch, shades of grey: one pass per row in parallel (sums in double),
    // rows combined in order so the result does not depend on the thread count. Shades of grey
    // divides by the channel maxima first (a second pass) so that v^p cannot overflow.
    struct Row {
        double sum[3] = {0, 0, 0}, max[3] = {0, 0, 0};
        int64_t n = 0;
    };
    std::vector<Row> rows(size_t(img.height));
    auto pass = [&](const double* scale) {
        parallelFor(
            0, img.height,
            [&](int64_t y) {
                Row r;
                for (int x = 0; x < img.width; ++x) {
                    if (!use[size_t(y) * size_t(img.width) + size_t(x)]) continue;
                    const float* p = img.pixel(x, int(y));
                    ++r.n;
                    for (int k = 0; k < 3; ++k) {
                        const double v = std::max(double(p[k]), 0.0);
                        r.max[k] = std::max(r.max[k], v);
                        r.sum[k] +=
                            scale ? (scale[k] > 0 ? std::pow(v / scale[k], bp.minkowski) : 0.0) : v;
                    }
                }
                rows[size_t(y)] = r;
            },
            nthreads, 16);
    };
    auto total = [&](Row& t) {
        t = Row{};
        for (const Row& r : rows) {
            t.n += r.n;
            for (int k = 0; k < 3; ++k)
                t.sum[k] += r.sum[k], t.max[k] = std::max(t.max[k], r.max[k]);
        }
    };
    Row t;
    pass(nullptr);
    total(t);
    const int64_t n = t.n;
    if (n == 0) return finish(e, 0);
    if (method == BaselineMethod::GreyWorld) {
        for (int k = 0; k < 3; ++k) e[k] = t.sum[k] / double(n);
    } else if (method == BaselineMethod::WhitePatch) {
        for (int k = 0; k < 3; ++k) e[k] = t.max[k];
    } else {
        const double vmax[3] = {t.max[0], t.max[1], t.max[2]};
        pass(vmax);
        total(t);
        for (int k = 0; k < 3; ++k)
            e[k] = vmax[k] > 0 ? vmax[k] * std::pow(t.sum[k] / double(n), 1.0 / bp.minkowski) : 0.0;
    }
    return finish(e, int64_t(n));
}

}  // namespace appear
