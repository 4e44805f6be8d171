#include <appear/image/fill_holes.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {
namespace {

struct Level {
    Image colour;  // weight-normalised colour
    std::vector<float> weight;
};

Level halve(const Level& fine) {
    const int w = fine.colour.width(), h = fine.colour.height(), c = fine.colour.channels();
    const int W = (w + 1) / 2, H = (h + 1) / 2;
    Level coarse{Image(W, H, c), std::vector<float>(size_t(W) * H, 0.0f)};
    std::vector<double> sum(static_cast<size_t>(c));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            double wsum = 0;
            std::fill(sum.begin(), sum.end(), 0.0);
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    const int fx = std::min(2 * x + dx, w - 1), fy = std::min(2 * y + dy, h - 1);
                    const double wt = fine.weight[size_t(fy) * w + fx];
                    wsum += wt;
                    for (int k = 0; k < c; ++k) sum[size_t(k)] += wt * fine.colour.at(fx, fy, k);
                }
            coarse.weight[size_t(y) * W + x] = float(std::min(1.0, wsum));
            for (int k = 0; k < c; ++k)
                coarse.colour.at(x, y, k) = wsum > 0 ? float(sum[size_t(k)] / wsum) : 0.0f;
        }
    return coarse;
}

// fine = w·fine + (1 − w)·bilinear(coarse), the coarse pixel centres at 2x + 1 of the fine grid.
void blendUp(Level& fine, const Image& coarse, int nthreads) {
    const int w = fine.colour.width(), h = fine.colour.height(), c = fine.colour.channels();
    const int W = coarse.width(), H = coarse.height();
    parallelFor(
        0, h,
        [&](int64_t yy) {
            const int y = int(yy);
            const double cy = std::clamp((y + 0.5) / 2 - 0.5, 0.0, double(H - 1));
            const int y0 = int(cy), y1 = std::min(y0 + 1, H - 1);
            const double fy = cy - y0;
            for (int x = 0; x < w; ++x) {
                const float wt = fine.weight[size_t(y) * w + x];
                if (wt >= 1) continue;
                const double cx = std::clamp((x + 0.5) / 2 - 0.5, 0.0, double(W - 1));
                const int x0 = int(cx), x1 = std::min(x0 + 1, W - 1);
                const double fx = cx - x0;
                for (int k = 0; k < c; ++k) {
                    const double up =
                        (1 - fy) * ((1 - fx) * coarse.at(x0, y0, k) + fx * coarse.at(x1, y0, k)) +
                        fy * ((1 - fx) * coarse.at(x0, y1, k) + fx * coarse.at(x1, y1, k));
                    fine.colour.at(x, y, k) = float(wt * fine.colour.at(x, y, k) + (1 - wt) * up);
                }
            }
        },
        nthreads);
}

}  // namespace

Image fillHoles(ConstImageView image, std::span<const float> known, int nthreads) {
    if (image.empty()) return Image();
    APPEAR_CHECK_EQ(known.size(), size_t(image.pixelCount()));
    std::vector<Level> pyramid(1);
    pyramid[0].colour = Image::copyOf(image);
    pyramid[0].weight.resize(known.size());
    bool any = false;
    for (size_t i = 0; i < known.size(); ++i) {
        const float k = std::isfinite(known[i]) ? std::clamp(known[i], 0.0f, 1.0f) : 0.0f;
        pyramid[0].weight[i] = k;
        any = any || k > 0;
    }
    if (!any) return pyramid[0].colour;
    while (pyramid.back().colour.width() > 1 || pyramid.back().colour.height() > 1)
        pyramid.push_back(halve(pyramid.back()));
    for (size_t l = pyramid.size() - 1; l-- > 0;)
        blendUp(pyramid[l], pyramid[l + 1].colour, nthreads);
    return std::move(pyramid[0].colour);
}

}  // namespace appear
