#pragma once

// A frame by radiance caching (issue 18, `appear render --method prc|ic|rc`): the direct term
// (emission and direct light, the `direct` reference method with its samples) plus one bounce of
// indirect light from caches placed on the scene's surfaces, filled by ray casting, then
// pre-convolved (prc, ic) or projected onto spherical harmonics (rc), and gathered per pixel
// from the frame's G-buffer (cache_shading.h). The caches are view-independent: a caller
// rendering several cameras builds them once (buildSceneCaches).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <appear/radiance/cache_densify.h>
#include <appear/radiance/cache_fill.h>
#include <appear/radiance/cache_placement.h>
#include <appear/radiance/cache_shading.h>
#include <appear/radiance/preconvolution.h>
#include <appear/render/render_frame.h>

namespace appear {

struct CachedRenderParams {
    CacheMethod method = CacheMethod::Preconvolved;
    // The direct term's: samples per pixel, light samples, seed, time budget, plan (its method
    // and bounces are set here: direct, one reflection).
    RenderParams direct;
    // Indirect bounces through the caches, [1, 16]; the effect plan keeps fewer where the
    // scene's albedo leaves no energy for them (effect_plan.h; direct.ignorePlan keeps all).
    int bounces = 1;
    CachePlacementParams placement;
    // Extra caches where the cameras' G-buffers show geometric detail (cache_densify.h); off
    // by default (extra 0).
    CacheDensifyParams densify;
    // fill.width 0: from the plan, 32, or 64 where a lobe is sharper than 32² maps resolve
    // (g > 128); a width given is kept.
    CacheFillParams fill{0};
    PreconvolutionParams preconvolution;
    int shOrder = 8;  // rc: bands n (n² coefficients), in [1, 24]
    // α = alphaRadii × r, r the placement's packing radius (neighbouring caches lie about 2r
    // apart, so 3 reaches about 8 caches on a flat surface); the shading's own alpha is ignored.
    double alphaRadii = 3.0;
    CacheShadingParams shading;
    void validate() const;
};

struct CacheRenderStats {
    double placeSeconds = 0, fillSeconds = 0, convolveSeconds = 0, shadeSeconds = 0;
    // Per bounce after the first: shading the texels' surfaces from the caches and re-filtering.
    std::vector<double> bounceSeconds;
    int width = 0, bounces = 1;  // the maps' resolution and the bounces, as built
    uint64_t fillRays = 0;
    size_t cacheCount = 0, cacheBytes = 0, convolvedBytes = 0;  // maps; chains or SH
    size_t densifiedCount = 0;  // of cacheCount, added where the G-buffers show detail
    double placementRadius = 0, alpha = 0;
    CacheShadingStats shading;
    double bytesPerCache() const {
        return cacheCount > 0 ? double(cacheBytes + convolvedBytes) / double(cacheCount) : 0.0;
    }
};

// A scene's caches, view-independent: placed, filled (with the light the surfaces reflect only:
// emitters and the environment are the direct term's) and pre-convolved or projected as the
// method needs.
struct SceneCaches {
    SceneCaches() = default;
    // Movable, not copyable: the pre-convolution reads level 0 from `filled`'s buffer, which a
    // move keeps and a copy would not.
    SceneCaches(SceneCaches&&) = default;
    SceneCaches& operator=(SceneCaches&&) = default;
    SceneCaches(const SceneCaches&) = delete;
    SceneCaches& operator=(const SceneCaches&) = delete;
    CacheMethod method = CacheMethod::Preconvolved;
    RadianceCaches filled;
    PreconvolvedCaches preconvolved;  // prc, ic
    ShCaches sh;                      // rc
    CacheRenderStats stats;           // the building stages'
    EffectPlan plan;                  // for the direct reflection and the cached bounces
};

struct CachedRenderResult {
    RenderResult render;  // beauty = emitted + direct + the caches' indirect diffuse and glossy
    CacheRenderStats caches;
};

// The caches of `scene` for params.method; `tracer` is the scene's. With densification, the
// `cameras` whose G-buffers say where (the caches then depend on them).
SceneCaches buildSceneCaches(const Scene& scene, const RayTracer& tracer,
                             const CachedRenderParams& params,
                             const ProgressCallback& progress = {}, int nthreads = 0,
                             const std::vector<Camera>& cameras = {});

// One camera's frame from caches built for the scene by the same parameters.
CachedRenderResult renderWithCaches(const Scene& scene, const RayTracer& tracer,
                                    const Camera& camera, const SceneCaches& caches,
                                    const CachedRenderParams& params,
                                    const ProgressCallback& progress = {}, int nthreads = 0);

// The same, building the tracer and the caches for this frame alone.
CachedRenderResult renderWithCaches(const Scene& scene, const Camera& camera,
                                    const CachedRenderParams& params,
                                    const ProgressCallback& progress = {}, int nthreads = 0);

}  // namespace appear
