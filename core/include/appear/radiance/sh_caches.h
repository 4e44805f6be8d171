#pragma once

// The SH radiance-caching baseline's per-cache work (Křivánek et al. 2005; thesis Fig. 3.2,
// second row): each cache's incident radiance projected onto real spherical harmonics of order n
// (n² coefficients per channel), in world space so that a pixel needs no rotation, from the same
// paraboloid maps the pre-convolution reads: L_lm = Σ_texels L(ω) Y_lm(ω) Ω(ω) over the texels
// whose centre is inside the disk, and with `belowHorizon` the rim's radiance continued below the
// horizon as the pre-convolution does (preconvolution.h; 64 x 8 cells), so that both methods see
// the same light. Without it the light below is zero, and the cut rings at low orders.

#include <cstddef>
#include <vector>

#include <appear/util/memory.h>

#include <appear/radiance/cache_fill.h>
#include <appear/radiance/paraboloid.h>

namespace appear {

struct ShCaches {
    int order = 0;                   // n: bands l < n
    BulkVector<float> coefficients;  // count x n² x 3, coefficient-major (L_lm's r, g, b)
    size_t coefficientsPerCache() const { return size_t(order) * size_t(order); }
    const float* of(size_t cache) const {
        return coefficients.data() + cache * coefficientsPerCache() * 3;
    }
    size_t bytes() const { return coefficients.size() * sizeof(float); }
};

// The caches' projections; `grid` is theirs (paraboloidGrid(width)); with `solidAngleWeights` off
// every inside texel weighs the same (the thesis's equal solid angles). Order in [1, 24].
ShCaches projectCaches(const RadianceCaches& caches, const ParaboloidGrid& grid, int order,
                       bool solidAngleWeights = true, bool belowHorizon = true, int nthreads = 0);

}  // namespace appear
