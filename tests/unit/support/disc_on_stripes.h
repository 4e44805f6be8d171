#pragma once

// Test support: a textured disc on a backdrop of two colours in diagonal-ish stripes (a room,
// foliage), every stripe touching the border: what no flood fill from the border separates and
// colour models do. Colours in any 3-channel space; uniform noise of `noise` on every channel.

#include <algorithm>
#include <cstdint>
#include <vector>

#include <appear/image/image.h>
#include <appear/util/rng.h>

namespace appear::test {

struct DiscOnStripes {
    Image image;
    std::vector<uint8_t> truth;  // 1 inside the disc (radius 0.3 of the short side)
};

inline DiscOnStripes discOnStripes(int w, int h, const float (&disc)[3], const float (&stripeA)[3],
                                   const float (&stripeB)[3], float noise, uint64_t seed = 5) {
    DiscOnStripes s{Image(w, h, 3), std::vector<uint8_t>(size_t(w) * size_t(h), 0)};
    Rng rng(seed);
    const double r = 0.3 * std::min(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double dx = x - w / 2.0, dy = y - h / 2.0;
            const bool inside = dx * dx + dy * dy < r * r;
            s.truth[size_t(y) * size_t(w) + size_t(x)] = inside;
            const float* colour = inside ? disc : ((x / 6 + y / 9) % 2 == 0 ? stripeA : stripeB);
            const float n = noise * rng.uniformFloat();
            for (int c = 0; c < 3; ++c) s.image.at(x, y, c) = colour[c] + n;
        }
    return s;
}

}  // namespace appear::test
