#include <appear/radiance/cached_render.h>

#include <cmath>
#include <utility>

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

}  // namespace

void CachedRenderParams::validate() const {
    direct.validate();
    placement.validate();
    fill.validate();
    shading.validate();
    if (shOrder < 1 || shOrder > kMaxShOrder)
        throw InputError(concat("radiance caching: the SH order must be in [1, ", kMaxShOrder,
                                "], not ", shOrder));
    if (!(alphaRadii > 0) || !std::isfinite(alphaRadii))
        throw InputError(
            concat("radiance caching: alpha must be a positive multiple of the cache radius, not ",
                   alphaRadii));
}

CachedRenderResult renderWithCaches(const Scene& scene, const Camera& camera,
                                    const CachedRenderParams& params,
                                    const ProgressCallback& progress, int nthreads,
                                    bool keepCaches) {
    params.validate();
    CachedRenderResult out;
    CacheRenderStats& cs = out.caches;
    Timer timer;
    const RayTracer tracer(scene.mesh);
    const double bvhSeconds = timer.seconds();

    RenderParams direct = params.direct;
    direct.method = RenderMethod::Direct;
    GBuffer gbuffer;
    out.render = renderFrame(scene, tracer, camera, direct, progress, nthreads, &gbuffer);
    out.render.stats.bvhSeconds = bvhSeconds;

    timer.restart();
    const CachePlacement placement = placeCaches(scene, params.placement);
    cs.placeSeconds = timer.seconds();
    cs.placementRadius = placement.radius;
    cs.cacheCount = placement.points.size();

    const LightSet lights = collectLights(scene);
    const ParaboloidGrid grid = paraboloidGrid(params.fill.width);
    CacheFillStats fillStats;
    CacheFillParams fill = params.fill;
    fill.reflectedOnly = true;  // emitters and the environment are the direct term's
    RadianceCaches caches = fillCaches(scene, tracer, lights, placement.points, grid, fill,
                                       nthreads, progress, &fillStats);
    cs.fillSeconds = fillStats.seconds, cs.fillRays = fillStats.rays;
    cs.cacheBytes = caches.bytes();

    timer.restart();
    PreconvolvedCaches preconvolved;
    ShCaches sh;
    CacheShadingInput input;
    input.caches = &caches;
    if (params.method == CacheMethod::SphericalHarmonics) {
        sh = projectCaches(caches, grid, params.shOrder, params.preconvolution.solidAngleWeights,
                           params.preconvolution.belowHorizon, nthreads);
        cs.convolvedBytes = sh.bytes();
        input.sh = &sh;
    } else {
        PreconvolutionParams pp = params.preconvolution;
        pp.distances =
            params.method == CacheMethod::Preconvolved && params.shading.recursionSteps > 0;
        preconvolved = preconvolve(caches, grid, pp, nthreads);
        cs.convolvedBytes = preconvolved.bytes();
        input.preconvolved = &preconvolved;
    }
    cs.convolveSeconds = timer.seconds();

    CacheShadingParams shading = params.shading;
    // A scene of one point has no area to place caches on: any positive radius finds none.
    shading.alpha = placement.radius > 0 ? params.alphaRadii * placement.radius : 1.0;
    cs.alpha = shading.alpha;
    const IndirectLight light =
        shadeFromCaches(gbuffer, camera.eye, params.method, input, shading, nthreads, &cs.shading);
    cs.shadeSeconds = cs.shading.seconds;
    addIndirect(light, out.render.layers);
    if (keepCaches) out.filled = std::move(caches);
    return out;
}

}  // namespace appear
