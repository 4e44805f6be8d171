#include <appear/image/tonemap.h>

#include <algorithm>
#include <cmath>

#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

void reinhardTonemap(ImageView image, double exposure, int nthreads) {
    requireChannels(image, 3, "tone mapping");
    // Log-average of Rec.709 luminance; the offset keeps black pixels out of log(0).
    constexpr double kOffset = 1e-4;
    double logSum = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* p = image.pixel(x, y);
            const double lum = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            logSum += std::log(kOffset + std::max(0.0, lum));
        }
    const double key = std::exp(logSum / double(image.pixelCount()));
    const float e = float(exposure / std::max(key, kOffset));
    parallelFor(
        0, image.height,
        [&](int64_t y) {
            for (int x = 0; x < image.width; ++x) {
                float* p = image.pixel(x, int(y));
                for (int c = 0; c < 3; ++c) {
                    const float v = std::max(0.0f, p[c]) * e;
                    p[c] = v / (1.0f + v);
                }
            }
        },
        nthreads);
}

Image exposedForDisplay(ConstImageView linear, double stops) {
    Image out(linear.width, linear.height, linear.channels);
    const float k = float(std::exp2(stops));
    for (int y = 0; y < linear.height; ++y)
        for (int x = 0; x < linear.width; ++x)
            for (int c = 0; c < linear.channels; ++c)
                out.at(x, y, c) = std::clamp(linear.at(x, y, c) * k, 0.0f, 1.0f);
    return out;
}

}  // namespace appear
