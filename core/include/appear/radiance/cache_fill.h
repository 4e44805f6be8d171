#pragma once

// Filling the radiance caches (thesis §3.2.4; issue 18, point 2): per cache, the incident
// radiance through each texel of a w x w paraboloid map in the cache's local frame (tangent,
// bitangent, normal), by a ray through the texel's direction and, where it hits, the light that
// surface sends back: its emission plus its direct light (shadow rays). A ray that escapes sees
// the environment. So the caches hold one bounce of indirect light for the pixels that look them
// up; further bounces iterate over the caches (later). The distance to what each texel sees is
// kept for the recursive lookups.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include <appear/util/memory.h>

#include <appear/radiance/cache_placement.h>
#include <appear/radiance/paraboloid.h>
#include <appear/render/lights.h>
#include <appear/render/ray_tracer.h>
#include <appear/scene/scene.h>
#include <appear/util/progress.h>

namespace appear {

struct CacheFillParams {
    int width = 32;        // w, texels per side of each map, in [4, 256]
    int lightSamples = 1;  // area-light samples (shadow rays) per hit, in [1, 64]
    // Only the light the surfaces a texel sees reflect (their direct light): no emission and no
    // environment, which a renderer's direct term samples per pixel itself (cached_render.h).
    // Off, a texel holds all the radiance arriving through it.
    bool reflectedOnly = false;
    uint64_t seed = 1;
    void validate() const;
};

struct RadianceCaches {
    int width = 0;
    std::vector<CachePoint> points;
    std::vector<glm::dvec3> tangents, bitangents;  // with points[i].normal the local frame
    // Per cache width² texels in ParaboloidGrid order, 3 floats each (linear RGB, W / (sr m²)):
    // the radiance arriving from the texel's direction; texels outside the disk hold their
    // source's value. Finite and non-negative.
    BulkVector<float> radiance;
    // Per cache width² floats: the distance along the texel's ray to what it sees, +infinity
    // where it sees the environment or nothing.
    BulkVector<float> distance;

    size_t count() const { return points.size(); }
    size_t texelsPerCache() const { return size_t(width) * size_t(width); }
    const float* radianceOf(size_t cache) const {
        return radiance.data() + cache * texelsPerCache() * 3;
    }
    size_t bytes() const {
        return radiance.size() * sizeof(float) + distance.size() * sizeof(float);
    }
};

// A radiance as the caches store it: finite, non-negative, within float's range (a NaN from a
// degenerate hit never spreads).
float storedRadiance(double v);

struct CacheFillStats {
    uint64_t rays = 0;  // cast, texel rays and shadow rays
    double seconds = 0;
};

// Fills a cache at each point. `grid` must be paraboloidGrid(params.width). Per cache its own
// random stream of the seed, so the result does not depend on the thread count. With `hits`,
// what each texel's ray hit (count x width², kNoHit for a miss or a texel outside the disk), for
// the further bounces (cache_bounces.h).
RadianceCaches fillCaches(const Scene& scene, const RayTracer& tracer, const LightSet& lights,
                          const std::vector<CachePoint>& points, const ParaboloidGrid& grid,
                          const CacheFillParams& params, int nthreads = 0,
                          const ProgressCallback& progress = {}, CacheFillStats* stats = nullptr,
                          std::vector<Hit>* hits = nullptr);

// The ray cache `cache`'s texel `texel` casts (its direction from the grid, in the cache's frame),
// as fillCaches casts it.
Ray texelRay(const RadianceCaches& caches, const ParaboloidGrid& grid, size_t cache, size_t texel);

}  // namespace appear
