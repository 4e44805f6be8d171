#pragma once

// Where radiance caches go (thesis §3.2.4, "a blue-noise distribution on the surface in world
// space"): Yuksel's weighted sample elimination (2015). Candidates are drawn on the triangles in
// proportion to their area, `candidateFactor` times as many as wanted; each weighs
// Σ (1 − d̂/2r)^8 over its neighbours within 2r, r = sqrt(A / (2√3 N)) the radius of N discs
// packed hexagonally on the area A, d̂ = max(d, r_min) with r_min = 0.65 r (1 − (N/M)^1.5); the
// heaviest is removed and its neighbours lightened until N remain. Points whose normals face
// apart (the two sides of a thin wall) do not repel: each side keeps its own density. Seeded and
// serial, so the placement does not depend on the thread count.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include <appear/scene/scene.h>

namespace appear {

struct CachePlacementParams {
    int count = 4096;         // N, in [1, 10^6]
    int candidateFactor = 5;  // M = factor N candidates, in [2, 64] (Yuksel: 5 suffices)
    uint64_t seed = 1;
    void validate() const;
};

struct CachePoint {
    glm::dvec3 position{0.0};
    // Unit: the shading normal there (interpolated vertex normals, or the triangle's), on the
    // side of the triangle's winding normal: the hemisphere the cache sees.
    glm::dvec3 normal{0.0, 0.0, 1.0};
    uint32_t triangle = 0;
    int object = 0;
};

struct CachePlacement {
    std::vector<CachePoint> points;
    double radius = 0;       // r, the packing radius the elimination aimed at (scene units)
    double surfaceArea = 0;  // A, of the triangles that can hold a cache
};

// N points (fewer only if the scene has no area at all: then none). Zero-area triangles hold
// none. Throws InputError for bad parameters.
CachePlacement placeCaches(const Scene& scene, const CachePlacementParams& params);

}  // namespace appear
