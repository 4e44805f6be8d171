#include <appear/subspace/flow.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <appear/image/resize.h>
#include <appear/image/sample.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

Image warpByFlow(ConstImageView src, const Flow& flow, int nthreads) {
    APPEAR_CHECK_EQ(src.width, flow.width());  // a flow on the image's grid
    APPEAR_CHECK_EQ(src.height, flow.height());
    Image out(flow.width(), flow.height(), src.channels);
    parallelFor(
        0, flow.height(),
        [&](int64_t y) {
            for (int x = 0; x < flow.width(); ++x)
                sampleBilinear(src, x + 0.5 + flow.dx(x, int(y)),
                               double(y) + 0.5 + flow.dy(x, int(y)), out.pixel(x, int(y)));
        },
        nthreads, 8);
    return out;
}

Image warpRgbaByFlow(ConstImageView rgba, const Flow& flow, int nthreads) {
    requireChannels(rgba, 4, "warp: the image");
    Image pre = asRgba(rgba);
    for (std::ptrdiff_t p = 0; p < pre.pixelCount(); ++p) {
        float* v = pre.data() + 4 * p;
        for (int k = 0; k < 3; ++k) v[k] *= v[3];
    }
    Image out = warpByFlow(pre.view(), flow, nthreads);
    for (std::ptrdiff_t p = 0; p < out.pixelCount(); ++p) {
        float* v = out.data() + 4 * p;
        for (int k = 0; k < 3; ++k)
            v[k] = v[3] > 1e-6f ? std::min(v[k] / v[3], 1e6f) : 0.0f;  // guarded; bounded for HDR
    }
    return out;
}

Flow composeFlows(const Flow& first, const Flow& second, int nthreads) {
    APPEAR_CHECK(!first.empty() && !second.empty());
    Flow out(first.width(), first.height());
    const ConstImageView s = second.field.view();
    parallelFor(
        0, first.height(),
        [&](int64_t y) {
            for (int x = 0; x < first.width(); ++x) {
                const double dx = first.dx(x, int(y)), dy = first.dy(x, int(y));
                float d2[2];
                sampleBilinear(s, x + 0.5 + dx, double(y) + 0.5 + dy, d2);
                out.set(x, int(y), float(dx + d2[0]), float(dy + d2[1]));
            }
        },
        nthreads, 8);
    return out;
}

Flow invertFlow(const Flow& flow, int iterations, int nthreads) {
    APPEAR_CHECK(!flow.empty());
    Flow out(flow.width(), flow.height());
    const ConstImageView f = flow.field.view();
    parallelFor(
        0, flow.height(),
        [&](int64_t yy) {
            for (int x = 0; x < flow.width(); ++x) {
                const double px = x + 0.5, py = double(yy) + 0.5;
                double qx = px, qy = py;
                for (int it = 0; it < iterations; ++it) {
                    float d[2];
                    sampleBilinear(f, qx, qy, d);
                    qx = px - d[0], qy = py - d[1];
                }
                out.set(x, int(yy), float(qx - px), float(qy - py));
            }
        },
        nthreads, 8);
    return out;
}

Flow resizeFlow(const Flow& flow, int width, int height, int nthreads) {
    APPEAR_CHECK(!flow.empty());
    Flow out;
    out.field = resize(flow.field.view(), width, height, nthreads);
    const float sx = float(width) / float(flow.width()), sy = float(height) / float(flow.height());
    float* v = out.field.data();
    for (int64_t i = 0; i < out.field.pixelCount(); ++i) v[2 * i] *= sx, v[2 * i + 1] *= sy;
    return out;
}

double meanEndPointError(const Flow& a, const Flow& b, std::span<const uint8_t> mask) {
    APPEAR_CHECK_EQ(a.width(), b.width());  // two flows of one image
    APPEAR_CHECK_EQ(a.height(), b.height());
    const int64_t n = a.field.pixelCount();
    if (!mask.empty()) APPEAR_CHECK_EQ(int64_t(mask.size()), n);  // one mask value per pixel
    double sum = 0;
    int64_t count = 0;
    for (int64_t i = 0; i < n; ++i) {
        if (!mask.empty() && !mask[size_t(i)]) continue;
        const double dx = double(a.field.data()[2 * i]) - b.field.data()[2 * i];
        const double dy = double(a.field.data()[2 * i + 1]) - b.field.data()[2 * i + 1];
        sum += std::sqrt(dx * dx + dy * dy), ++count;
    }
    return count ? sum / double(count) : 0.0;
}

}  // namespace appear
