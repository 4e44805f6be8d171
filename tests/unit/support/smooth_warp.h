#pragma once

// Known deformations for the alignment tests: if b = warpByFlow(a, Δ) then the true flow
// from b to a is Δ.

#include <cmath>
#include <cstdint>
#include <random>

#include <appear/subspace/flow.h>

namespace appear::test {

// The same displacement everywhere.
inline Flow constantFlow(int w, int h, float dx, float dy) {
    Flow f(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) f.set(x, y, dx, dy);
    return f;
}

// A sum of a few low-frequency sinusoids per axis, at most `amplitude` pixels.
inline Flow smoothWarp(int w, int h, double amplitude, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double fx[3][4], fy[3][4];
    for (auto& t : fx)
        t[0] = u(rng) * 1.5, t[1] = u(rng) * 1.5, t[2] = u(rng) * 6.3, t[3] = 2 * u(rng) - 1;
    for (auto& t : fy)
        t[0] = u(rng) * 1.5, t[1] = u(rng) * 1.5, t[2] = u(rng) * 6.3, t[3] = 2 * u(rng) - 1;
    Flow f(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double X = (x + 0.5) / w * 6.2831853, Y = (y + 0.5) / h * 6.2831853;
            double dx = 0, dy = 0;
            for (auto& t : fx) dx += t[3] * std::sin(t[0] * X + t[1] * Y + t[2]);
            for (auto& t : fy) dy += t[3] * std::sin(t[0] * X + t[1] * Y + t[2]);
            f.set(x, y, float(amplitude * dx / 3), float(amplitude * dy / 3));
        }
    return f;
}

}  // namespace appear::test
