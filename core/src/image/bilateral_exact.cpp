#include <algorithm>
#include <cmath>
#include <vector>

#include <appear/util/parallel.h>

#include "bilateral_internal.h"

namespace appear::detail {

void bilateralExact(ConstImageView src, ConstImageView guide, ImageView dst,
                    const BilateralParams& p, int nthreads) {
    const int w = src.width, h = src.height, ch = src.channels;
    const int gc = std::min(3, guide.channels);
    const int r = std::max(1, int(std::ceil(p.truncate * p.sigmaSpatial)));
    const float invRange = float(-0.5 / (p.sigmaRange * p.sigmaRange));
    std::vector<float> spatial(static_cast<size_t>(2 * r + 1));
    for (int i = -r; i <= r; ++i)
        spatial[size_t(i + r)] = float(std::exp(-0.5 * i * i / (p.sigmaSpatial * p.sigmaSpatial)));
    parallelFor(
        0, h,
        [&](int64_t yy) {
            const int y = int(yy);
            std::vector<double> acc(static_cast<size_t>(ch));
            for (int x = 0; x < w; ++x) {
                const float* g0 = guide.pixel(x, y);
                std::fill(acc.begin(), acc.end(), 0.0);
                double wsum = 0;
                for (int j = std::max(0, y - r); j <= std::min(h - 1, y + r); ++j) {
                    const float wy = spatial[size_t(j - y + r)];
                    for (int i = std::max(0, x - r); i <= std::min(w - 1, x + r); ++i) {
                        const float* g = guide.pixel(i, j);
                        float d2 = 0;
                        for (int c = 0; c < gc; ++c) d2 += (g[c] - g0[c]) * (g[c] - g0[c]);
                        const float wt = wy * spatial[size_t(i - x + r)] * std::exp(d2 * invRange);
                        const float* s = src.pixel(i, j);
                        for (int c = 0; c < ch; ++c) acc[size_t(c)] += double(wt) * s[c];
                        wsum += wt;
                    }
                }
                // wsum >= 1 (the centre pixel has weight 1), so the division is safe.
                float* out = dst.pixel(x, y);
                for (int c = 0; c < ch; ++c) out[c] = float(acc[size_t(c)] / wsum);
            }
        },
        nthreads);
}

}  // namespace appear::detail
