#include <appear/image/domain_transform.h>

#include <cmath>
#include <vector>

#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

void DomainTransformParams::validate() const {
    if (!(std::isfinite(sigmaSpatial) && sigmaSpatial > 0))
        throw InputError("domain transform: σ_s must be finite and > 0");
    if (!(std::isfinite(sigmaRange) && sigmaRange > 0))
        throw InputError("domain transform: σ_r must be finite and > 0");
    if (iterations < 1 || iterations > 10)
        throw InputError("domain transform: iterations must be in [1, 10]");
}

namespace {

// One recursive pass over a line of n samples (stride between samples, c channels), with the
// per-step distances d (n − 1 values): forward then backward.
void filterLine(float* line, std::ptrdiff_t stride, int n, int c, const float* d, double a) {
    for (int i = 1; i < n; ++i) {
        const float w = float(std::pow(a, double(d[i - 1])));
        float* cur = line + i * stride;
        const float* prev = cur - stride;
        for (int k = 0; k < c; ++k) cur[k] = (1 - w) * cur[k] + w * prev[k];
    }
    for (int i = n - 2; i >= 0; --i) {
        const float w = float(std::pow(a, double(d[i])));
        float* cur = line + i * stride;
        const float* next = cur + stride;
        for (int k = 0; k < c; ++k) cur[k] = (1 - w) * cur[k] + w * next[k];
    }
}

}  // namespace

Image domainTransformFilter(ConstImageView src, ConstImageView guide,
                            const DomainTransformParams& p, int nthreads) {
    p.validate();
    APPEAR_CHECK_EQ(src.width, guide.width);
    APPEAR_CHECK_EQ(src.height, guide.height);
    const int w = src.width, h = src.height, c = src.channels;
    Image out = Image::copyOf(src);
    // The transformed domain's step lengths: 1 + σ_s/σ_r Σ|∂guide| between neighbours.
    std::vector<float> dx(size_t(w) * size_t(h), 1.0f), dy(size_t(w) * size_t(h), 1.0f);
    const double ratio = p.sigmaSpatial / p.sigmaRange;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double sx = 0, sy = 0;
            for (int k = 0; k < guide.channels; ++k) {
                const float g = guide.pixel(x, y)[k];
                if (x + 1 < w) sx += std::abs(double(guide.pixel(x + 1, y)[k]) - g);
                if (y + 1 < h) sy += std::abs(double(guide.pixel(x, y + 1)[k]) - g);
            }
            dx[size_t(y) * size_t(w) + size_t(x)] =
                float(1 + ratio * (std::isfinite(sx) ? sx : 0.0));
            dy[size_t(x) * size_t(h) + size_t(y)] =
                float(1 + ratio * (std::isfinite(sy) ? sy : 0.0));
        }
    const int N = p.iterations;
    for (int i = 0; i < N; ++i) {
        const double sigmaH = p.sigmaSpatial * std::sqrt(3.0) * std::pow(2.0, N - (i + 1)) /
                              std::sqrt(std::pow(4.0, N) - 1);
        const double a = std::exp(-std::sqrt(2.0) / sigmaH);
        parallelFor(
            0, h,
            [&](int64_t y) {
                filterLine(out.pixel(0, int(y)), c, w, c, dx.data() + size_t(y) * size_t(w), a);
            },
            nthreads, 8);
        parallelFor(
            0, w,
            [&](int64_t x) {
                filterLine(out.pixel(int(x), 0), std::ptrdiff_t(w) * c, h, c,
                           dy.data() + size_t(x) * size_t(h), a);
            },
            nthreads, 8);
    }
    return out;
}

}  // namespace appear
