#pragma once

// A CIELAB test image with structure at several scales (a sum of random coloured Gaussian
// blobs on a mid-grey ground), for the alignment tests: patches are distinctive, so the true
// correspondence is the unique best match.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <appear/color/convert_image.h>
#include <appear/image/image.h>

namespace appear::test {

inline Image texturedLab(int w, int h, uint32_t seed, int blobs = 60) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    struct Blob {
        double x, y, r, L, a, b;
    };
    std::vector<Blob> list;
    for (int i = 0; i < blobs; ++i)
        list.push_back({u(rng) * w, u(rng) * h, (0.02 + 0.08 * u(rng)) * w, 40 * (u(rng) - 0.5),
                        60 * (u(rng) - 0.5), 60 * (u(rng) - 0.5)});
    Image img(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double L = 50, a = 0, b = 0;
            for (const Blob& bl : list) {
                const double dx = x + 0.5 - bl.x, dy = y + 0.5 - bl.y;
                const double g = std::exp(-(dx * dx + dy * dy) / (2 * bl.r * bl.r));
                L += bl.L * g, a += bl.a * g, b += bl.b * g;
            }
            float* p = img.pixel(x, y);
            p[0] = float(L), p[1] = float(a), p[2] = float(b);
        }
    return img;
}

// The same as opaque linear RGBA, clamped to [0, 1].
inline Image texturedRgba(int size, uint32_t seed, int blobs = 40) {
    const Image lab = texturedLab(size, size, seed, blobs);
    Image rgb(size, size, 3);
    labToLinearRgbImage(lab.view(), rgb.view(), 1);
    Image out(size, size, 4);
    for (int64_t i = 0; i < rgb.pixelCount(); ++i) {
        for (int c = 0; c < 3; ++c)
            out.data()[4 * i + c] = std::clamp(rgb.data()[3 * i + c], 0.0f, 1.0f);
        out.data()[4 * i + 3] = 1.0f;
    }
    return out;
}

}  // namespace appear::test
