#pragma once

// Test support: a warm class (a ramp of hues from orange to yellow, under shading) and its SOM 1D
// manifold, the on-manifold content the compression, recolouring and photograph-evaluation tests
// share. Its relative chroma is one-dimensional: shading leaves (a, b) / (L + 16) unchanged.

#include <appear/manifold/reduce.h>
#include <appear/util/rng.h>

namespace appear::test {

inline Rgb warmRampColour(double t, double shade) {
    return {shade * (0.6 + 0.3 * t), shade * (0.25 + 0.5 * t), shade * (0.1 + 0.1 * t)};
}

// 20000 colours at random positions and shadings in [0.3, 1], SOM 1D, 2 threads.
inline Manifold warmRampManifold(uint64_t seed = 1) {
    Histogram3 h(SourceSpace::LinearRgb, 16);
    Rng rng(seed);
    for (int i = 0; i < 20000; ++i)
        h.add(warmRampColour(rng.uniformDouble(), 0.3 + 0.7 * rng.uniformDouble()));
    ReductionParams p;
    p.method = ReductionMethod::Som;
    return reduce(compactColors(h, DensityParams{}), p, 2);
}

}  // namespace appear::test
