#include <appear/radiance/cache_fill.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

#include <appear/render/direct_light.h>
#include <appear/render/surface.h>
#include <appear/scene/phong.h>
#include <appear/util/error.h>
#include <appear/util/memory.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>
#include <appear/util/timer.h>

namespace appear {

void CacheFillParams::validate() const {
    if (width < 4 || width > 256)
        throw InputError("cache filling: width " + std::to_string(width) + ", must be in [4, 256]");
    if (lightSamples < 1 || lightSamples > 64)
        throw InputError("cache filling: " + std::to_string(lightSamples) +
                         " light samples, must be in [1, 64]");
}

float storedRadiance(double v) {
    return std::isfinite(v) && v > 0 ? float(std::min(v, double(std::numeric_limits<float>::max())))
                                     : 0.0f;
}

RadianceCaches fillCaches(const Scene& scene, const RayTracer& tracer, const LightSet& lights,
                          const std::vector<CachePoint>& points, const ParaboloidGrid& grid,
                          const CacheFillParams& params, int nthreads,
                          const ProgressCallback& progress, CacheFillStats* stats,
                          std::vector<Hit>* hits) {
    params.validate();
    if (grid.width != params.width)
        throw InputError("cache filling: a paraboloid grid of width " + std::to_string(grid.width) +
                         " for caches of width " + std::to_string(params.width));
    const Timer timer;
    RadianceCaches c;
    c.width = params.width;
    c.points = points;
    const size_t n = points.size(), texels = c.texelsPerCache();
    c.tangents.resize(n), c.bitangents.resize(n);
    // Every texel is written below (inside ones traced, outside ones copied), by the thread
    // that fills its cache: no serial zero-fill of the tens of MB first.
    c.radiance.resize(n * texels * 3);
    c.distance.resize(n * texels);
    adviseHugePages(c.radiance.data(), c.radiance.size() * sizeof(float));
    if (hits) hits->assign(n * texels, Hit{});
    DirectLightParams direct;
    direct.areaSamples = params.lightSamples;
    std::atomic<uint64_t> rays{0};
    ProgressCounter counter(progress, "filling caches", int64_t(n));
    parallelFor(
        0, int64_t(n),
        [&](int64_t ii) {
            const size_t i = size_t(ii);
            const uint64_t before = raysCastOnThisThread();
            const CachePoint& p = points[i];
            orthonormalBasis(p.normal, c.tangents[i], c.bitangents[i]);
            Rng rng(params.seed, uint64_t(i));
            float* L = c.radiance.data() + i * texels * 3;
            float* d = c.distance.data() + i * texels;
            for (size_t t = 0; t < texels; ++t) {
                if (!grid.inside(int(t))) continue;
                const Ray ray = texelRay(c, grid, i, t);
                const glm::dvec3 dir = glm::normalize(glm::dvec3(ray.direction));
                const Hit hit = tracer.intersect(ray);
                if (hits) (*hits)[i * texels + t] = hit;
                Rgb in;
                d[t] = std::numeric_limits<float>::infinity();
                if (!hit.hit()) {
                    if (!params.reflectedOnly) in = escapedRadiance(scene, dir);
                } else {
                    const SurfacePoint s = surfaceAt(scene, hit, ray);
                    const glm::dvec3 wo = -dir;
                    in = directLight(tracer, lights, s, wo, direct, rng);
                    if (!params.reflectedOnly) in += emittedRadiance(s.emission, s.frontNormal, wo);
                    // Positive, as the caches promise, even for a hit at the origin's rounding.
                    d[t] = std::max(float(glm::length(s.position - p.position)),
                                    std::numeric_limits<float>::min());
                }
                L[3 * t] = storedRadiance(in.r), L[3 * t + 1] = storedRadiance(in.g),
                      L[3 * t + 2] = storedRadiance(in.b);
            }
            copyFromSources(grid, L, 3), copyFromSources(grid, d, 1);
            rays += raysCastOnThisThread() - before;
            counter.add();
        },
        nthreads);
    counter.finish();
    if (stats) stats->rays = rays.load(), stats->seconds = timer.seconds();
    return c;
}

Ray texelRay(const RadianceCaches& c, const ParaboloidGrid& grid, size_t cache, size_t texel) {
    const CachePoint& p = c.points[cache];
    // The cache as a surface point, for pushing its rays off the surface it sits on.
    SurfacePoint origin;
    origin.position = p.position;
    origin.geometricNormal = origin.shadingNormal = origin.frontNormal = p.normal;
    const glm::dvec3& local = grid.directions[texel];
    return spawnRay(
        origin, local.x * c.tangents[cache] + local.y * c.bitangents[cache] + local.z * p.normal);
}

}  // namespace appear
