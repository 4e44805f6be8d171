#pragma once

// Planar, edge-padded CIELAB images for the patch-matching kernels: each channel a separate
// float plane with `pad` replicated pixels on every side, so that the inner loops over a patch
// row read contiguous memory with no clamping.

#include <algorithm>
#include <cmath>
#include <vector>

#include <appear/image/image.h>

namespace appear::detail {

struct PaddedPlanes {
    int width = 0, height = 0, pad = 0, stride = 0;
    std::vector<float> plane[3];

    PaddedPlanes(ConstImageView lab, int padding)
        : width(lab.width), height(lab.height), pad(padding), stride(lab.width + 2 * padding) {
        const int rows = height + 2 * pad;
        for (auto& p : plane) p.resize(size_t(stride) * size_t(rows));
        for (int y = -pad; y < height + pad; ++y)
            for (int x = -pad; x < width + pad; ++x) {
                const float* px =
                    lab.pixel(std::clamp(x, 0, width - 1), std::clamp(y, 0, height - 1));
                for (int c = 0; c < 3; ++c)
                    plane[c][size_t(y + pad) * size_t(stride) + size_t(x + pad)] = px[c];
            }
    }
    // Pointer to (x, y) of channel c; x and y may lie in [-pad, size + pad).
    const float* at(int c, int x, int y) const {
        return plane[c].data() + size_t(y + pad) * size_t(stride) + size_t(x + pad);
    }
};

// The 1D factor of the patch weight w_s(z) = exp(−σ_s ‖z‖² / (2 l²)), z in [-l, l].
inline std::vector<float> patchWeights(int l, double sigma) {
    std::vector<float> w(size_t(2 * l + 1));
    const double denom = 2.0 * std::max(l, 1) * std::max(l, 1);
    for (int z = -l; z <= l; ++z)
        w[size_t(z + l)] = float(std::exp(-sigma * double(z) * z / denom));
    return w;
}

}  // namespace appear::detail
