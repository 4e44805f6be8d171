#pragma once

// Pre-convolution of the radiance caches (thesis §3.2.1; issue 18, point 3): per cache a
// specular chain of its paraboloid map, each level from the one below by a binomial filter
// (1 3 3 1) / 8 per axis weighted by the texels' solid angles (repeated, it approaches a
// Gaussian; `boxFilter` gives the plain 2 x 2 MIP map), and a diffuse lattice holding the
// irradiance D(n) = ∫ L ⟨n, ω⟩⁺ dω. A pixel then costs two lookups: D at its normal, and the
// lobe-weighted mean radiance at the reflected direction from the level whose filter spreads as
// far as its Phong lobe (phongLevel), which times the lobe's integral 2π / (g + 1) is S(ωr, g).
// With `solidAngleWeights` off, the thesis's version: unweighted means and equal texel solid
// angles.

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include <appear/util/memory.h>

#include <appear/color/types.h>
#include <appear/radiance/cache_fill.h>
#include <appear/radiance/paraboloid.h>

namespace appear {

struct PreconvolutionParams {
    bool solidAngleWeights = true;  // the paraboloid's Jacobian in every sum (false: the thesis)
    // The irradiance is summed from this level of the MIP chain (the thesis: "a suitable higher
    // MIP level, e.g. 8 x 8"), or from the full map when it is not coarser. 16 x 16: against the
    // gather on the Cornell box 8 x 8 added 0.0035 to PRC's relative RMSE of 0.0225 (the chain's
    // blur, integrated against the cosine), 32 x 32 saves 0.0004 more at 4 times the cost
    // (tests/bench/sweep_radiance.cpp, family prc-diffuse-source).
    int diffuseSourceWidth = 16;
    // Cells per side of the diffuse lattice, in [1, 64]. The thesis's 4 x 4 ("similar to nine SH
    // coefficients") interpolates a sky with a sun 13% off at worst; 8 x 8 4% (tests/unit/
    // radiance/preconvolution_test.cpp), at the same lookup cost.
    int diffuseWidth = 8;
    // Each level from the one below by a 2 x 2 box (the plain MIP map) instead of the binomial
    // 4 x 4 (1 3 3 1) / 8 per axis, whose repeated use approaches a Gaussian.
    bool boxFilter = false;
    // The irradiance of a normal tilted from the cache's takes in the directions below the
    // cache's horizon, continuing the rim's radiance there (paraboloid.h's rimTexel): without it
    // a pixel on a curved surface loses the sliver its hemisphere has beyond the cache's (2.5%
    // of a furnace sphere's bounce at 256 caches; tests/unit/radiance/cache_shading_test.cpp).
    bool belowHorizon = true;
    // The distance chain for the recursive lookups (cache_shading.h); off when nothing recurses.
    bool distances = true;
    // The specular chain; off for a scene without glossy materials (the effect plan's call):
    // only the levels the irradiance is summed from are computed, and not kept.
    bool specular = true;
};

struct PreconvolvedCaches {
    int width = 0;   // of level 0
    int levels = 0;  // width, width / 2, ..., 1
    int diffuseWidth = 8;
    bool solidAngleWeights = true;
    bool boxFilter = false;
    size_t caches = 0;
    // Floats from level 0's first to each level's first in a whole chain of 3 per texel
    // (level 0 at 0), and a whole chain's floats.
    std::vector<size_t> levelOffsets;
    size_t floatsPerCache = 0;
    // Level 0 is the caches' own maps (RadianceCaches::radiance, count x width² x 3), which must
    // outlive these: the chain adds a third to them (the MIP map's 1/4 + 1/16 + ...), not
    // another copy. `specular` holds levels 1 .. levels − 1, count x (floatsPerCache − width² x 3).
    const float* maps = nullptr;
    bool hasSpecular = true;  // false: built without the chain (no glossy lookups possible)
    BulkVector<float> specular;
    // count x (d + 1)² x 3: D(n) for the normal through each vertex of a d x d lattice over the
    // map (the centre, the cache's own normal, among them: a 4 x 4 lattice of texel centres has
    // none there, and interpolating four normals 39° off cost 11% of a uniform sky's D).
    BulkVector<float> diffuse;
    // count x floatsPerCache / 3 (empty without `distances`), whole chains from level 0: 1 /
    // distance to what each texel sees (0 for the environment), filtered like the radiance, so
    // that a level holds the harmonic mean distance over the directions its texels span.
    BulkVector<float> inverseDistance;
    size_t count() const { return caches; }
    size_t upperFloatsPerCache() const {
        return floatsPerCache - size_t(width) * size_t(width) * 3;
    }
    // Level `level` of cache `cache`'s chain, texels of 3 floats.
    const float* level(size_t cache, int level) const {
        return level == 0 ? maps + cache * size_t(width) * size_t(width) * 3
                          : specular.data() + cache * upperFloatsPerCache() +
                                (levelOffsets[size_t(level)] - levelOffsets[1]);
    }
    size_t bytes() const {
        return (specular.size() + diffuse.size() + inverseDistance.size()) * sizeof(float);
    }
};

// The caches' chains and diffuse levels; `grid` is the caches' own (paraboloidGrid(width)). The
// result reads level 0 from `caches`, which must outlive it.
PreconvolvedCaches preconvolve(const RadianceCaches& caches, const ParaboloidGrid& grid,
                               const PreconvolutionParams& params = {}, int nthreads = 0);

// The MIP level (fractional, clamped to the chain) whose texels span the solid angle of a Phong
// lobe of exponent g, 2π / (g + 1), at the point of the map the lobe's axis falls on: a texel of
// level 0 there spans (2 / w)² times the Jacobian 4 / (1 + r²)², or, without solid-angle
// weights, the disk's mean (the hemisphere's 2π over its π w² / 4 texels).
double phongLevel(const PreconvolvedCaches& caches, double g, const glm::dvec3& localDirection);

// The mean radiance over the directions round `localDirection` (unit, in the cache's frame) a
// texel of `level` spans: bilinear within the two nearest levels, linear between them.
Rgb lookupSpecular(const PreconvolvedCaches& caches, size_t cache, const glm::dvec3& localDirection,
                   double level);
// lookupSpecular at phongLevel(g) of the same direction, mapping it once: the per-pixel PRC call.
Rgb lookupPhong(const PreconvolvedCaches& caches, size_t cache, const glm::dvec3& localDirection,
                double g);
// 1 / distance to what the cache sees round `localDirection` at `level` (0: infinitely far), as
// lookupSpecular interpolates; the caches must have their distance chain.
double lookupInverseDistance(const PreconvolvedCaches& caches, size_t cache,
                             const glm::dvec3& localDirection, double level);
// D(n) for a normal in the cache's frame, bilinear in the diffuse level.
Rgb lookupDiffuse(const PreconvolvedCaches& caches, size_t cache, const glm::dvec3& localNormal);

}  // namespace appear
