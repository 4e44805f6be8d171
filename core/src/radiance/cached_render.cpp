#include <appear/radiance/cached_render.h>

#include <algorithm>
#include <cmath>

#include <appear/radiance/cache_bounces.h>
#include <appear/radiance/paraboloid.h>
#include <appear/radiance/sh_caches.h>
#include <appear/radiance/spherical_harmonics.h>
#include <appear/render/lights.h>
#include <appear/util/error.h>
#include <appear/util/text.h>
#include <appear/util/timer.h>

namespace appear {
namespace {

// Adds the indirect light to the layers: indirect diffuse and glossy, and the beauty.
void addIndirect(const IndirectLight& light, RenderLayers& l) {
    const int w = l.beauty.width(), h = l.beauty.height();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t p = size_t(y) * size_t(w) + size_t(x);
            const Rgb &d = light.diffuse[p], &g = light.glossy[p];
            const double parts[2][3] = {{d.r, d.g, d.b}, {g.r, g.g, g.b}};
            for (int c = 0; c < 3; ++c) {
                l.indirectDiffuse.at(x, y, c) = float(parts[0][c]);
                l.indirectGlossy.at(x, y, c) = float(parts[1][c]);
                l.beauty.at(x, y, c) += float(parts[0][c] + parts[1][c]);
            }
        }
}

// What the effect plan makes of a request: one direct reflection, then the cached bounces while
// energy remains; the map resolution from the sharpest lobe (unless one is asked for); no
// specular chain for a diffuse scene.
struct CacheChoices {
    EffectPlan plan;
    int width = 32, bounces = 1;
    bool specular = true;
};

CacheChoices chooseCaches(const Scene& scene, const CachedRenderParams& params) {
    CacheChoices c;
    EffectPlanParams planParams = params.direct.plan;
    c.width = params.fill.width;
    if (c.width == 0) {
        planParams.mapResolution = 32;
        c.width = planEffects(scene, 1 + params.bounces, planParams).sharperThanMaps ? 64 : 32;
    }
    planParams.mapResolution = c.width;
    c.plan = planEffects(scene, 1 + params.bounces, planParams);
    const bool all = params.direct.ignorePlan;
    c.bounces = all ? params.bounces : std::max(1, c.plan.bounces - 1);
    c.specular = all || c.plan.glossy;
    return c;
}

// The blue-noise placement and the caches densification adds for the cameras' views (`added`).
CachePlacement placeSceneCaches(const Scene& scene, const RayTracer& tracer,
                                const CachedRenderParams& params,
                                const std::vector<Camera>& cameras, int nthreads, size_t& added) {
    CachePlacement placement = placeCaches(scene, params.placement);
    added = 0;
    if (params.densify.extra == 0) return placement;
    std::vector<GBuffer> views;
    for (const Camera& camera : cameras)
        views.push_back(renderGBuffer(scene, tracer, camera, {}, nthreads));
    const std::vector<CachePoint> more = densifyCaches(scene, views, placement, params.densify);
    placement.points.insert(placement.points.end(), more.begin(), more.end());
    added = more.size();
    return placement;
}

}  // namespace

void CachedRenderParams::validate() const {
    direct.validate();
    placement.validate();
    densify.validate();
    if (fill.width != 0) fill.validate();
    if (bounces < 1 || bounces > 16)
        throw InputError(concat("radiance caching: bounces must be in [1, 16], not ", bounces));
    shading.validate();
    if (shOrder < 1 || shOrder > kMaxShOrder)
        throw InputError(concat("radiance caching: the SH order must be in [1, ", kMaxShOrder,
                                "], not ", shOrder));
    if (!(alphaRadii > 0) || !std::isfinite(alphaRadii))
        throw InputError(
            concat("radiance caching: alpha must be a positive multiple of the cache radius, not ",
                   alphaRadii));
}

SceneCaches buildSceneCaches(const Scene& scene, const RayTracer& tracer,
                             const CachedRenderParams& params, const ProgressCallback& progress,
                             int nthreads, const std::vector<Camera>& cameras) {
    params.validate();
    SceneCaches out;
    out.method = params.method;
    CacheRenderStats& cs = out.stats;
    const CacheChoices choice = chooseCaches(scene, params);
    out.plan = choice.plan;
    const int bounces = choice.bounces;
    cs.width = choice.width, cs.bounces = bounces;

    Timer timer;
    const CachePlacement placement =
        placeSceneCaches(scene, tracer, params, cameras, nthreads, cs.densifiedCount);
    cs.placeSeconds = timer.seconds();
    cs.placementRadius = placement.radius;
    cs.cacheCount = placement.points.size();
    // A scene without area has no caches: any positive radius then finds none.
    cs.alpha = placement.radius > 0 ? params.alphaRadii * placement.radius : 1.0;

    const LightSet lights = collectLights(scene);
    const ParaboloidGrid grid = paraboloidGrid(choice.width);
    CacheFillStats fillStats;
    CacheFillParams fill = params.fill;
    fill.width = choice.width;
    fill.reflectedOnly = true;  // emitters and the environment are the direct term's
    std::vector<Hit> hits;
    out.filled = fillCaches(scene, tracer, lights, placement.points, grid, fill, nthreads, progress,
                            &fillStats, bounces > 1 ? &hits : nullptr);
    cs.fillSeconds = fillStats.seconds, cs.fillRays = fillStats.rays;
    cs.cacheBytes = out.filled.bytes();

    // Pre-convolution or SH projection of the caches as they are.
    const auto convolve = [&] {
        if (params.method == CacheMethod::SphericalHarmonics) {
            out.sh = projectCaches(out.filled, grid, params.shOrder,
                                   params.preconvolution.solidAngleWeights,
                                   params.preconvolution.belowHorizon, nthreads);
            cs.convolvedBytes = out.sh.bytes();
        } else {
            PreconvolutionParams pp = params.preconvolution;
            pp.distances =
                params.method == CacheMethod::Preconvolved && params.shading.recursionSteps > 0;
            pp.specular = choice.specular && params.method == CacheMethod::Preconvolved;
            out.preconvolved = preconvolve(out.filled, grid, pp, nthreads);
            cs.convolvedBytes = out.preconvolved.bytes();
        }
    };
    timer.restart();
    convolve();
    cs.convolveSeconds = timer.seconds();

    if (bounces > 1) {
        const TexelSurfaces surfaces = texelSurfaces(scene, out.filled, grid, hits);
        const BulkVector<float> first = out.filled.radiance;
        CacheShadingParams shading = params.shading;
        shading.alpha = cs.alpha;
        for (int b = 2; b <= bounces; ++b) {
            timer.restart();
            const CacheShadingInput input{&out.filled, &out.preconvolved, &out.sh};
            const IndirectLight light = shadeFromCaches(surfaces.points, surfaces.viewers,
                                                        params.method, input, shading, nthreads);
            out.filled.radiance = nextBounce(first, surfaces, light, grid, out.filled.count());
            convolve();
            cs.bounceSeconds.push_back(timer.seconds());
        }
    }
    return out;
}

CachedRenderResult renderWithCaches(const Scene& scene, const RayTracer& tracer,
                                    const Camera& camera, const SceneCaches& caches,
                                    const CachedRenderParams& params,
                                    const ProgressCallback& progress, int nthreads) {
    params.validate();
    if (caches.method != params.method)
        throw InputError("radiance caching: caches built for " + cacheMethodName(caches.method) +
                         ", asked to shade by " + cacheMethodName(params.method));
    CachedRenderResult out;
    RenderParams direct = params.direct;
    direct.method = RenderMethod::Direct;
    GBuffer gbuffer;
    out.render = renderFrame(scene, tracer, camera, direct, progress, nthreads, &gbuffer);

    CacheRenderStats& cs = out.caches;
    cs = caches.stats;
    CacheShadingParams shading = params.shading;
    shading.alpha = cs.alpha;
    const CacheShadingInput input{&caches.filled, &caches.preconvolved, &caches.sh};
    const IndirectLight light =
        shadeFromCaches(gbuffer, camera.eye, params.method, input, shading, nthreads, &cs.shading);
    cs.shadeSeconds = cs.shading.seconds;
    addIndirect(light, out.render.layers);
    out.render.plan = caches.plan;  // the cached bounces and the maps, not the direct pass's
    return out;
}

CachedRenderResult renderWithCaches(const Scene& scene, const Camera& camera,
                                    const CachedRenderParams& params,
                                    const ProgressCallback& progress, int nthreads) {
    params.validate();
    Timer timer;
    const RayTracer tracer(scene.mesh);
    const double bvhSeconds = timer.seconds();
    const SceneCaches caches =
        buildSceneCaches(scene, tracer, params, progress, nthreads, {camera});
    CachedRenderResult out =
        renderWithCaches(scene, tracer, camera, caches, params, progress, nthreads);
    out.render.stats.bvhSeconds = bvhSeconds;
    return out;
}

}  // namespace appear
