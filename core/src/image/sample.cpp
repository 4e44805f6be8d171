#include <appear/image/sample.h>

#include <algorithm>
#include <cmath>

namespace appear {

namespace {
inline int clampIndex(int i, int n) {
    return i < 0 ? 0 : (i >= n ? n - 1 : i);
}
// Guards NaN coordinates: they sample pixel 0 rather than index garbage.
inline double finiteOr0(double v) {
    return std::isfinite(v) ? v : 0.0;
}
// Bilinear blend of the pixels at columns xa, xb and rows ya, yb with weights tx, ty.
void blend(ConstImageView img, int xa, int xb, int ya, int yb, double tx, double ty, float* out) {
    const float* p00 = img.pixel(xa, ya);
    const float* p10 = img.pixel(xb, ya);
    const float* p01 = img.pixel(xa, yb);
    const float* p11 = img.pixel(xb, yb);
    for (int c = 0; c < img.channels; ++c) {
        const double top = p00[c] + tx * (p10[c] - p00[c]);
        const double bottom = p01[c] + tx * (p11[c] - p01[c]);
        out[c] = float(top + ty * (bottom - top));
    }
}

}  // namespace

double keysCubic(double t) {
    constexpr double a = -0.5;
    t = std::fabs(t);
    if (t <= 1.0) return ((a + 2.0) * t - (a + 3.0)) * t * t + 1.0;
    if (t < 2.0) return ((a * t - 5.0 * a) * t + 8.0 * a) * t - 4.0 * a;
    return 0.0;
}

void sampleBilinearWrapped(ConstImageView img, double x, double y, float* out) {
    auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    const double fx = finiteOr0(x) - 0.5, fy = finiteOr0(y) - 0.5;
    const double x0f = std::floor(fx), y0f = std::floor(fy);
    const double tx = fx - x0f, ty = fy - y0f;
    // Modulo before converting: a huge coordinate must not overflow int.
    const int x0 = int(std::fmod(x0f, double(img.width))),
              y0 = int(std::fmod(y0f, double(img.height)));
    blend(img, wrap(x0, img.width), wrap(x0 + 1, img.width), wrap(y0, img.height),
          wrap(y0 + 1, img.height), tx, ty, out);
}

void sampleBilinear(ConstImageView img, double x, double y, float* out) {
    const double fx = std::clamp(finiteOr0(x) - 0.5, -1.0, double(img.width));
    const double fy = std::clamp(finiteOr0(y) - 0.5, -1.0, double(img.height));
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    blend(img, clampIndex(x0, img.width), clampIndex(x0 + 1, img.width), clampIndex(y0, img.height),
          clampIndex(y0 + 1, img.height), fx - x0, fy - y0, out);
}

void sampleBicubic(ConstImageView img, double x, double y, float* out) {
    const double fx = std::clamp(finiteOr0(x) - 0.5, -2.0, double(img.width) + 1.0);
    const double fy = std::clamp(finiteOr0(y) - 0.5, -2.0, double(img.height) + 1.0);
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    double wx[4], wy[4];
    for (int k = 0; k < 4; ++k) {
        wx[k] = keysCubic(fx - (x0 - 1 + k));
        wy[k] = keysCubic(fy - (y0 - 1 + k));
    }
    constexpr int kMaxChannels = 64;
    double acc[kMaxChannels] = {};
    for (int j = 0; j < 4; ++j) {
        const int yy = clampIndex(y0 - 1 + j, img.height);
        for (int i = 0; i < 4; ++i) {
            const float* p = img.pixel(clampIndex(x0 - 1 + i, img.width), yy);
            const double w = wx[i] * wy[j];
            for (int c = 0; c < img.channels; ++c) acc[c] += w * p[c];
        }
    }
    for (int c = 0; c < img.channels; ++c) out[c] = float(acc[c]);
}

}  // namespace appear
