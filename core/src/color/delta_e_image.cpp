#include <appear/color/delta_e_image.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <appear/color/convert_image.h>
#include <appear/color/delta_e.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

Image deltaE2000Map(ConstImageView a, ConstImageView b, int nthreads) {
    requireChannels(a, 3, "delta E map (first image)");
    requireChannels(b, 3, "delta E map (second image)");
    requireSameSize(a, b, "delta E map");
    Image labA(a.width, a.height, 3), labB(b.width, b.height, 3);
    linearRgbToLabImage(a, labA, nthreads);
    linearRgbToLabImage(b, labB, nthreads);
    Image map(a.width, a.height, 1);
    parallelFor(
        0, a.height,
        [&](int64_t y) {
            for (int x = 0; x < a.width; ++x) {
                const float* p = labA.pixel(x, int(y));
                const float* q = labB.pixel(x, int(y));
                map.at(x, int(y), 0) = float(deltaE2000({p[0], p[1], p[2]}, {q[0], q[1], q[2]}));
            }
        },
        nthreads);
    return map;
}

DeltaEStats summarizeDeltaE(ConstImageView map, std::span<const uint8_t> mask) {
    if (!mask.empty()) APPEAR_CHECK_EQ(mask.size(), size_t(map.pixelCount()));
    std::vector<float> v;
    v.reserve(size_t(map.pixelCount()));
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x)
            if ((mask.empty() || mask[size_t(y) * size_t(map.width) + size_t(x)]) &&
                std::isfinite(map.at(x, y, 0)))
                v.push_back(map.at(x, y, 0));
    DeltaEStats s;
    if (v.empty()) return s;
    double sum = 0;
    for (float e : v) sum += e;
    s.mean = sum / double(v.size());
    const size_t k = std::min(v.size() - 1, size_t(std::ceil(0.95 * double(v.size()))) - 1);
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    s.p95 = v[k];
    s.max = *std::max_element(v.begin(), v.end());
    return s;
}

}  // namespace appear
