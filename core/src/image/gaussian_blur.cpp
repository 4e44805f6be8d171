#include <appear/image/gaussian_blur.h>

#include <algorithm>
#include <cmath>

#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

std::vector<float> gaussianKernel(double sigma, double truncate) {
    if (!std::isfinite(sigma) || sigma < 0)
        throw InputError("Gaussian blur: sigma must be finite and >= 0, got " +
                         std::to_string(sigma));
    if (sigma == 0) return {1.0f};
    const int radius = std::max(1, int(std::ceil(truncate * sigma)));
    std::vector<double> w(static_cast<size_t>(2 * radius + 1));
    double sum = 0;
    for (int i = -radius; i <= radius; ++i) {
        w[size_t(i + radius)] = std::exp(-0.5 * (i * i) / (sigma * sigma));
        sum += w[size_t(i + radius)];
    }
    std::vector<float> k(w.size());
    for (size_t i = 0; i < w.size(); ++i) k[i] = float(w[i] / sum);
    return k;
}

void gaussianBlur(ConstImageView src, ImageView dst, double sigma, int nthreads) {
    requireSameSize(src, dst, "Gaussian blur");
    APPEAR_CHECK_EQ(src.channels, dst.channels);
    const std::vector<float> k = gaussianKernel(sigma);
    const int r = int(k.size() / 2);
    const int w = src.width, h = src.height, ch = src.channels;
    Image tmp(w, h, ch);
    parallelFor(
        0, h,
        [&](int64_t y) {
            for (int x = 0; x < w; ++x) {
                float* out = tmp.pixel(x, int(y));
                for (int c = 0; c < ch; ++c) out[c] = 0;
                for (int i = -r; i <= r; ++i) {
                    const float* p = src.pixel(std::clamp(x + i, 0, w - 1), int(y));
                    const float wt = k[size_t(i + r)];
                    for (int c = 0; c < ch; ++c) out[c] += wt * p[c];
                }
            }
        },
        nthreads);
    parallelFor(
        0, h,
        [&](int64_t y) {
            std::vector<float> row(size_t(w) * size_t(ch), 0.0f);
            for (int i = -r; i <= r; ++i) {
                const float* p = tmp.pixel(0, std::clamp(int(y) + i, 0, h - 1));
                const float wt = k[size_t(i + r)];
                for (size_t j = 0; j < row.size(); ++j) row[j] += wt * p[j];
            }
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < ch; ++c) dst.at(x, int(y), c) = row[size_t(x) * ch + c];
        },
        nthreads);
}

Image gaussianBlur(ConstImageView src, double sigma, int nthreads) {
    Image out(src.width, src.height, src.channels);
    gaussianBlur(src, out, sigma, nthreads);
    return out;
}

}  // namespace appear
