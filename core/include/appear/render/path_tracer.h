#pragma once

// The progressive path tracer (issue 17's reference (a)): unidirectional paths from the camera,
// next-event estimation at every vertex (one light sample; area lights combined with the BSDF's
// own sample by multiple importance sampling, the power heuristic; point lights by their shadow
// ray alone), Russian roulette after `rouletteDepth` bounces, the environment looked up where a
// path leaves the scene. Every pixel's random numbers come from its own stream of the seed, so
// the image does not depend on the thread count, and more samples continue the same sequence.

#include <cstdint>

#include <appear/image/image.h>
#include <appear/render/lights.h>
#include <appear/render/ray_tracer.h>
#include <appear/scene/scene.h>
#include <appear/util/rng.h>

namespace appear {

struct PathTracerParams {
    int samplesPerPixel = 16;
    // Reflections a light path may have (pbrt's maxdepth): 0 sees the emitters only, 1 adds
    // direct lighting, 2 one indirect bounce, and so on.
    int maxBounces = 8;
    // From this bounce on a path continues with probability min(0.95, its throughput's largest
    // channel) and is weighted up by its inverse (unbiased); 0 never stops early.
    int rouletteDepth = 3;
    uint64_t seed = 1;
    void validate() const;
};

// One path's radiance split as the AOVs are: what the first hit emits (or the environment seen
// straight), direct light (one reflection), and indirect light (two or more reflections) split by
// the part of the lobe the path's first reflection sampled. The parts sum to the radiance.
struct PathRadiance {
    Rgb emitted, direct, indirectDiffuse, indirectGlossy;
    Rgb total() const { return emitted + direct + indirectDiffuse + indirectGlossy; }
};

// The radiance (W / (sr m²)) arriving along `ray` (from the camera or any point), estimated by one
// path, by part. Finite for every input.
PathRadiance tracePathParts(const Scene& scene, const RayTracer& tracer, const LightSet& lights,
                            const Ray& ray, const PathTracerParams& params, Rng& rng);
inline Rgb tracePath(const Scene& scene, const RayTracer& tracer, const LightSet& lights,
                     const Ray& ray, const PathTracerParams& params, Rng& rng) {
    return tracePathParts(scene, tracer, lights, ray, params, rng).total();
}

// The camera's image (linear RGB, 3 channels): samplesPerPixel paths per pixel, jittered within
// the pixel (a box filter of one pixel), averaged.
Image renderPath(const Scene& scene, const RayTracer& tracer, const Camera& camera,
                 const PathTracerParams& params, int nthreads = 0);

}  // namespace appear
