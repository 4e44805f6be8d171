#pragma once

// Further bounces by iterating over the caches (issue 18, point 2): the caches filled with the
// light the surfaces reflect directly hold one bounce; the surfaces their texels see, shaded from
// those caches (each seen from its cache, by the frame's method), add the second, and so on:
// L_k = L_1 + T(L_{k−1}), T the cached indirect light at the texels' hits. Each bounce re-filters
// the caches (pre-convolution or SH projection) before the next reads them.

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include <appear/radiance/cache_fill.h>
#include <appear/radiance/cache_shading.h>
#include <appear/radiance/paraboloid.h>
#include <appear/render/gbuffer.h>
#include <appear/render/ray_tracer.h>
#include <appear/scene/scene.h>

namespace appear {

// The surfaces the caches' texels see, as a G-buffer of one row (a sample per texel that hits
// something), each with the position of the cache that sees it, and the texel it belongs to.
struct TexelSurfaces {
    GBuffer points;
    std::vector<glm::vec3> viewers;
    std::vector<size_t> texel;  // index into the caches' texels (cache x width² + t)
};

// From fillCaches's hits (same caches, same grid).
TexelSurfaces texelSurfaces(const Scene& scene, const RadianceCaches& caches,
                            const ParaboloidGrid& grid, const std::vector<Hit>& hits);

// The caches' radiance for the next bounce: `first` (the one-bounce radiance, count x width² x 3)
// plus each hit texel's indirect light (`light`, per TexelSurfaces sample: diffuse + glossy);
// texels outside the disk copy their source's. Finite and non-negative.
BulkVector<float> nextBounce(const BulkVector<float>& first, const TexelSurfaces& surfaces,
                             const IndirectLight& light, const ParaboloidGrid& grid, size_t caches);

}  // namespace appear
