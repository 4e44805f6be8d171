#include <appear/render/render_frame.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include <appear/render/camera_rays.h>
#include <appear/render/direct_light.h>
#include <appear/render/gbuffer.h>
#include <appear/render/lights.h>
#include <appear/render/path_tracer.h>
#include <appear/render/primary_rays.h>
#include <appear/render/ray_tracer.h>
#include <appear/render/surface.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>
#include <appear/util/text.h>
#include <appear/util/timer.h>

namespace appear {
namespace {

// A pixel's running sums over its samples: the four parts of the radiance, and the luminance and
// its square for the variance.
struct PixelSums {
    std::array<Rgb, 4> parts;  // emitted, direct, indirect diffuse, indirect glossy
    double luminance = 0, luminance2 = 0;
    uint64_t rays = 0;
    void add(const PathRadiance& r) {
        parts[0] += r.emitted, parts[1] += r.direct, parts[2] += r.indirectDiffuse,
            parts[3] += r.indirectGlossy;
        const Rgb t = r.total();
        const double y = 0.2126 * t.r + 0.7152 * t.g + 0.0722 * t.b;
        luminance += y, luminance2 += y * y;
    }
};

// Reflections the method simulates for a request: the path tracer's are its bounces, the gather's
// the direct one and its indirect ones, direct light's one.
int requestedReflections(const RenderParams& p) {
    if (p.method == RenderMethod::Direct) return 1;
    if (p.method == RenderMethod::Gather) return p.bounces + 1;
    return p.bounces;
}

// The estimated relative RMSE of the mean image after n samples (the header's formula); −1 when
// it cannot be estimated (fewer than 2 samples, or a black image).
double estimatedRelativeError(const std::vector<PixelSums>& sums, int n) {
    if (n < 2 || sums.empty()) return -1;
    double variance = 0, mean = 0;
    for (const PixelSums& s : sums) {
        const double m = s.luminance / n;
        variance += std::max(0.0, (s.luminance2 - n * m * m) / (n - 1)) / n;
        mean += m;
    }
    variance /= double(sums.size()), mean /= double(sums.size());
    return mean > 0 ? std::sqrt(variance) / mean : -1;
}

void storeLayers(const std::vector<PixelSums>& sums, int n, RenderLayers& l) {
    Image* parts[4] = {&l.emitted, &l.direct, &l.indirectDiffuse, &l.indirectGlossy};
    const int w = l.beauty.width(), h = l.beauty.height();
    const double k = 1.0 / std::max(1, n);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const PixelSums& s = sums[size_t(y) * size_t(w) + size_t(x)];
            Rgb total;
            for (int i = 0; i < 4; ++i) {
                const Rgb v = s.parts[size_t(i)] * k;
                total += v;
                parts[i]->at(x, y, 0) = float(v.r), parts[i]->at(x, y, 1) = float(v.g),
                                   parts[i]->at(x, y, 2) = float(v.b);
            }
            l.beauty.at(x, y, 0) = float(total.r), l.beauty.at(x, y, 1) = float(total.g),
                              l.beauty.at(x, y, 2) = float(total.b);
        }
}

void storeGBufferLayers(const GBuffer& gb, RenderLayers& l) {
    for (int y = 0; y < gb.height; ++y)
        for (int x = 0; x < gb.width; ++x) {
            const size_t p = gb.index(x, y);
            l.objectId.at(x, y, 0) = float(gb.object[p]);
            if (gb.object[p] < 0) continue;
            l.albedo.at(x, y, 0) = float(gb.kd[p].r), l.albedo.at(x, y, 1) = float(gb.kd[p].g),
                              l.albedo.at(x, y, 2) = float(gb.kd[p].b);
            for (int c = 0; c < 3; ++c) l.normal.at(x, y, c) = gb.normal[p][c];
            l.depth.at(x, y, 0) = gb.depth[p];
        }
}

// The frame's state across passes: every pixel's sums, random stream and the random offset of its
// jitter sequence.
struct Accumulation {
    std::vector<PixelSums> sums;
    std::vector<Rng> rngs;
    std::vector<std::array<double, 2>> jitterOffsets;
};

// Sample k's point in its pixel: the R2 sequence (Roberts 2018, additive recurrence by the
// powers of the plastic number's inverse), rotated by the pixel's own random offset (Cranley and
// Patterson 1976). Low-discrepancy for every prefix, so it suits progressive passes; against
// independent jitter it cut the Cornell box's error at 1024 spp, set by the light's edge pixels,
// several times (docs/rendering.md).
std::array<double, 2> pixelJitter(const std::array<double, 2>& offset, int k) {
    constexpr double a1 = 0.75487766624669276005, a2 = 0.56984029099805326591;
    const double x = offset[0] + a1 * k, y = offset[1] + a2 * k;
    return {x - std::floor(x), y - std::floor(y)};
}

// `count` more samples for every pixel by `method`.
void renderPass(const Scene& scene, const RayTracer& tracer, const LightSet& lights,
                const CameraFrame& frame, const RenderParams& params, int reflections, int first,
                int count, Accumulation& acc, ProgressCounter& progress, int nthreads) {
    const int w = frame.width, h = frame.height;
    if (params.method == RenderMethod::Direct) {
        DirectLightParams dp;
        dp.areaSamples = params.lightSamples;
        forEachPrimaryRay(
            tracer, frame, w, h, 1.0,
            [&](int x, int y, const Ray& ray, const Hit& hit) {
                const size_t p = size_t(y) * size_t(w) + size_t(x);
                PixelSums& sums = acc.sums[p];
                sums.rays += 1;    // its share of the packet
                if (!hit.hit()) {  // the environment seen directly, as the path tracer sees it
                    const Rgb seen =
                        escapedRadiance(scene, glm::normalize(glm::dvec3(ray.direction)));
                    for (int k = 0; k < count; ++k) sums.add({seen, {}, {}, {}});
                    return;
                }
                const uint64_t before = raysCastOnThisThread();
                const SurfacePoint s = surfaceAt(scene, hit, ray);
                const glm::dvec3 wo = -glm::dvec3(ray.direction);
                const Rgb emitted = emittedRadiance(s.emission, s.frontNormal, wo);
                for (int k = 0; k < count; ++k)
                    sums.add(
                        {emitted, directLight(tracer, lights, s, wo, dp, acc.rngs[p]), {}, {}});
                sums.rays += raysCastOnThisThread() - before;
                if (x == w - 1 && y % 2 == 1) progress.add(2 * int64_t(count));
            },
            nthreads);
        return;
    }
    PathTracerParams pp;
    pp.maxBounces = reflections;
    pp.rouletteDepth = params.method == RenderMethod::Gather ? 0 : pp.rouletteDepth;
    const bool jitter = params.method == RenderMethod::Path;
    parallelFor(
        0, int64_t(h),
        [&](int64_t yy) {
            prepareThreadForTracing();
            const int y = int(yy);
            for (int x = 0; x < w; ++x) {
                const size_t p = size_t(y) * size_t(w) + size_t(x);
                Rng& rng = acc.rngs[p];
                const uint64_t before = raysCastOnThisThread();
                for (int k = 0; k < count; ++k) {
                    const std::array<double, 2> j =
                        jitter ? pixelJitter(acc.jitterOffsets[p], first + k)
                               : std::array<double, 2>{0.5, 0.5};
                    const double px = x + j[0], py = y + j[1];
                    acc.sums[p].add(
                        tracePathParts(scene, tracer, lights, primaryRay(frame, px, py), pp, rng));
                }
                acc.sums[p].rays += raysCastOnThisThread() - before;
            }
            progress.add(count);
        },
        nthreads, 1);
}

}  // namespace

std::string renderMethodName(RenderMethod m) {
    switch (m) {
        case RenderMethod::Direct:
            return "direct";
        case RenderMethod::Path:
            return "path";
        case RenderMethod::Gather:
            return "gather";
    }
    return "?";
}

RenderMethod parseRenderMethod(const std::string& name) {
    for (RenderMethod m : {RenderMethod::Direct, RenderMethod::Path, RenderMethod::Gather})
        if (renderMethodName(m) == name) return m;
    throw InputError("render method '" + name + "': choose direct, path or gather");
}

void RenderParams::validate() const {
    if (samplesPerPixel < 1 || samplesPerPixel > (1 << 20))
        throw InputError(
            concat("render: samples per pixel must be in [1, 1048576], not ", samplesPerPixel));
    if (bounces < 0 || bounces > 1024)
        throw InputError(concat("render: bounces must be in [0, 1024], not ", bounces));
    if (lightSamples < 1 || lightSamples > 4096)
        throw InputError(concat("render: light samples must be in [1, 4096], not ", lightSamples));
    if (!(timeBudgetSeconds >= 0) || !std::isfinite(timeBudgetSeconds))
        throw InputError(
            concat("render: the time budget must be a finite number of seconds >= 0, not ",
                   timeBudgetSeconds));
    plan.validate();
}

RenderResult renderFrame(const Scene& scene, const Camera& camera, const RenderParams& params,
                         const ProgressCallback& progress, int nthreads) {
    params.validate();
    Timer timer;
    const RayTracer tracer(scene.mesh);
    const double bvhSeconds = timer.seconds();
    RenderResult result = renderFrame(scene, tracer, camera, params, progress, nthreads, nullptr);
    result.stats.bvhSeconds = bvhSeconds;
    return result;
}

RenderResult renderFrame(const Scene& scene, const RayTracer& tracer, const Camera& camera,
                         const RenderParams& params, const ProgressCallback& progress, int nthreads,
                         GBuffer* gbuffer) {
    params.validate();
    RenderResult result;
    RenderStats& stats = result.stats;
    Timer timer;
    stats.bvhBytes = tracer.memoryBytes();

    const int requested = requestedReflections(params);
    result.plan = planEffects(scene, requested, params.plan);
    const int reflections = params.ignorePlan ? requested : result.plan.bounces;

    const int w = camera.width, h = camera.height;
    RenderLayers& l = result.layers;
    for (Image* im : {&l.beauty, &l.emitted, &l.direct, &l.indirectDiffuse, &l.indirectGlossy,
                      &l.albedo, &l.normal})
        *im = Image(w, h, 3, 0.0f);
    l.objectId = Image(w, h, 1, -1.0f), l.depth = Image(w, h, 1, 0.0f);
    timer.restart();
    GBuffer frameBuffer = renderGBuffer(scene, tracer, camera, {}, nthreads);
    storeGBufferLayers(frameBuffer, l);
    if (gbuffer) *gbuffer = std::move(frameBuffer);
    stats.gbufferSeconds = timer.seconds();

    const size_t pixels = size_t(w) * size_t(h);
    Accumulation acc;
    acc.sums.assign(pixels, PixelSums{});
    acc.rngs.reserve(pixels);
    acc.jitterOffsets.resize(pixels);
    for (size_t p = 0; p < pixels; ++p) {
        acc.rngs.emplace_back(params.seed, uint64_t(p));
        // From a stream of its own, so the shading streams stay those of renderDirect.
        Rng offsets(params.seed ^ 0x9e3779b97f4a7c15ULL, uint64_t(p));
        acc.jitterOffsets[p] = {offsets.uniformDouble(), offsets.uniformDouble()};
    }
    stats.bufferBytes =
        pixels * (sizeof(PixelSums) + sizeof(Rng)) + size_t(w) * size_t(h) * 25 * sizeof(float);

    const LightSet lights = collectLights(scene);
    const CameraFrame frame = cameraFrame(camera);
    ProgressCounter counter(progress, renderMethodName(params.method) + " samples",
                            int64_t(params.samplesPerPixel) * h);
    timer.restart();
    int done = 0, next = 1;
    while (done < params.samplesPerPixel) {
        int count = std::min(next, params.samplesPerPixel - done);
        if (params.timeBudgetSeconds > 0 && done > 0) {
            // As many samples as the rate so far fits into what is left of the budget.
            const double perSample = timer.seconds() / done;
            const double left = params.timeBudgetSeconds - timer.seconds();
            const int fits =
                perSample > 0 ? int(std::min(1e9, std::floor(left / perSample))) : count;
            if (fits < 1) {
                stats.stoppedByBudget = true;
                break;
            }
            count = std::min(count, fits);
        }
        renderPass(scene, tracer, lights, frame, params, reflections, done, count, acc, counter,
                   nthreads);
        done += count;
        next = done;  // passes of 1, 1, 2, 4, ...: the estimate doubles its samples each time
        stats.convergence.push_back(
            {done, timer.seconds(), estimatedRelativeError(acc.sums, done)});
    }
    counter.finish();
    stats.renderSeconds = timer.seconds();
    stats.samplesPerPixel = done;
    for (const PixelSums& s : acc.sums) stats.rays += s.rays;
    stats.mraysPerSecond =
        stats.renderSeconds > 0 ? double(stats.rays) / stats.renderSeconds * 1e-6 : 0.0;
    storeLayers(acc.sums, done, l);
    return result;
}

}  // namespace appear
