#include <algorithm>
#include <vector>

#include <appear/util/parallel.h>

#include "bilateral_internal.h"
#include "permutohedral.h"

namespace appear::detail {

void bilateralLattice(ConstImageView src, ConstImageView guide, ImageView dst,
                      const BilateralParams& p, int nthreads) {
    const int w = src.width, h = src.height, ch = src.channels;
    const int gc = std::min(3, guide.channels);
    const int d = 2 + gc;
    const int64_t n = int64_t(w) * h;
    std::vector<float> positions(size_t(n) * size_t(d));
    std::vector<float> values(size_t(n) * size_t(ch));
    std::vector<float> out(values.size());
    const float invS = float(1.0 / p.sigmaSpatial), invR = float(1.0 / p.sigmaRange);
    parallelFor(
        0, h,
        [&](int64_t y) {
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * size_t(w) + size_t(x);
                float* pos = &positions[i * size_t(d)];
                pos[0] = float(x) * invS;
                pos[1] = float(y) * invS;
                const float* g = guide.pixel(x, int(y));
                for (int c = 0; c < gc; ++c) pos[2 + c] = g[c] * invR;
                const float* s = src.pixel(x, int(y));
                for (int c = 0; c < ch; ++c) values[i * size_t(ch) + size_t(c)] = s[c];
            }
        },
        nthreads);
    PermutohedralLattice::filter(positions.data(), d, values.data(), ch, n, out.data(), nthreads);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < ch; ++c)
                dst.at(x, y, c) = out[(size_t(y) * size_t(w) + size_t(x)) * size_t(ch) + size_t(c)];
}

}  // namespace appear::detail
