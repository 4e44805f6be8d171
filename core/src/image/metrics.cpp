#include <appear/image/metrics.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <appear/image/gaussian_blur.h>
#include <appear/util/error.h>

namespace appear {

namespace {

int colourChannels(ConstImageView a, ConstImageView b, const char* what) {
    requireChannels(a, 1, what);
    requireChannels(b, 1, what);
    requireSameSize(a, b, what);
    const int ca = a.channels >= 3 ? 3 : 1, cb = b.channels >= 3 ? 3 : 1;
    if (ca != cb) throw InputError(std::string(what) + ": one image is grey, the other colour");
    return ca;
}

bool selected(std::span<const uint8_t> mask, int width, int x, int y) {
    return mask.empty() || mask[size_t(y) * size_t(width) + size_t(x)] != 0;
}

void requireMask(std::span<const uint8_t> mask, ConstImageView a, const char* what) {
    if (!mask.empty() && mask.size() != size_t(a.pixelCount()))
        throw InputError(std::string(what) + ": the mask has " + std::to_string(mask.size()) +
                         " values for " + std::to_string(a.pixelCount()) + " pixels");
}

}  // namespace

double meanSquaredError(ConstImageView a, ConstImageView b, std::span<const uint8_t> mask) {
    const int ch = colourChannels(a, b, "mean squared error");
    requireMask(mask, a, "mean squared error");
    double sum = 0;
    size_t n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!selected(mask, a.width, x, y)) continue;
            ++n;
            for (int c = 0; c < ch; ++c) {
                const double d = double(a.at(x, y, c)) - double(b.at(x, y, c));
                sum += d * d;
            }
        }
    return n == 0 ? 0.0 : sum / (double(n) * ch);
}

double psnr(ConstImageView a, ConstImageView b, double peak, std::span<const uint8_t> mask) {
    if (!(peak > 0)) throw InputError("PSNR: peak must be > 0");
    const double mse = meanSquaredError(a, b, mask);
    if (mse == 0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(peak * peak / mse);
}

double ssim(ConstImageView a, ConstImageView b, double peak, int nthreads,
            std::span<const uint8_t> mask) {
    const int ch = colourChannels(a, b, "SSIM");
    requireMask(mask, a, "SSIM");
    if (!(peak > 0)) throw InputError("SSIM: peak must be > 0");
    const double c1 = (0.01 * peak) * (0.01 * peak), c2 = (0.03 * peak) * (0.03 * peak);
    const int w = a.width, h = a.height;
    // Moments per channel: x, y, x², y², xy, each blurred by the Gaussian window.
    Image moments(w, h, 5 * ch);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < ch; ++c) {
                const float u = a.at(x, y, c), v = b.at(x, y, c);
                float* m = moments.pixel(x, y) + 5 * c;
                m[0] = u;
                m[1] = v;
                m[2] = u * u;
                m[3] = v * v;
                m[4] = u * v;
            }
    constexpr double kSigma = 1.5;
    gaussianBlur(moments, moments, kSigma, nthreads);
    double sum = 0;
    size_t n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!selected(mask, w, x, y)) continue;
            ++n;
            for (int c = 0; c < ch; ++c) {
                const float* m = moments.pixel(x, y) + 5 * c;
                const double mx = m[0], my = m[1];
                // Clamped: rounding can make tiny variances negative.
                const double vx = std::max(0.0, double(m[2]) - mx * mx);
                const double vy = std::max(0.0, double(m[3]) - my * my);
                const double cov = double(m[4]) - mx * my;
                sum += ((2 * mx * my + c1) * (2 * cov + c2)) /
                       ((mx * mx + my * my + c1) * (vx + vy + c2));
            }
        }
    return n == 0 ? 1.0 : sum / (double(n) * ch);
}

}  // namespace appear
