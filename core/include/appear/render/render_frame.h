#pragma once

// One camera's frame from a scene by one of the reference renderers (issue 17), as `appear render`
// and every later comparison asks for it: the image, its AOVs, the effect plan it followed, and
// what it cost and how far it is estimated to be from converged.
//
// Methods:
//  - direct: emission plus direct light (directLight: point lights, stratified area-light
//    samples), one ray through each pixel's centre; each sample per pixel adds `lightSamples`
//    light samples.
//  - path: the path tracer (path_tracer.h), each sample a path through a jittered point of the
//    pixel (a one-pixel box filter), up to `bounces` reflections (the plan may keep fewer).
//  - gather: the thesis's reference for the caches (§3.5, Fig. 3.9): from the point each pixel's
//    centre sees (the G-buffer's), each sample gathers one direction drawn from the BRDF and the
//    direct light where it lands (with its light sample, MIS-weighted), i.e. the path tracer's
//    estimator with `bounces` indirect reflections after the direct one, no Russian roulette and
//    no pixel jitter: the light transport the caches approximate, sample for sample.
//
// Progressive: samples come in passes of 1, 1, 2, 4, ... per pixel (each pixel's random stream
// continues across passes), so the estimate after each pass is recorded against samples and
// seconds; under a time budget each pass takes as many samples as the rate so far fits into
// what is left, and the frame stops when not one more fits. The estimated error is the relative
// RMSE of the mean image, sqrt(mean over pixels of s²_p / n) / mean luminance, s²_p a pixel's
// sample variance of luminance after n samples: the error against the converged image that the
// noise alone accounts for (bias is what the comparisons against closed forms and Cycles measure).

#include <cstdint>
#include <string>
#include <vector>

#include <appear/image/image.h>
#include <appear/render/effect_plan.h>
#include <appear/render/gbuffer.h>
#include <appear/render/ray_tracer.h>
#include <appear/scene/scene.h>
#include <appear/util/progress.h>

namespace appear {

enum class RenderMethod { Direct, Path, Gather };

// "direct", "path", "gather"; parse throws InputError naming the choices.
std::string renderMethodName(RenderMethod method);
RenderMethod parseRenderMethod(const std::string& name);

struct RenderParams {
    RenderMethod method = RenderMethod::Path;
    int samplesPerPixel = 64;  // at most; a time budget may stop earlier. [1, 2^20]
    // path: reflections a path may have (pbrt's maxdepth: 1 is direct light only); gather:
    // indirect reflections after the direct one (the thesis's reference has 1). [0, 1024]
    int bounces = 8;
    int lightSamples = 4;          // direct: area-light samples per pixel sample. [1, 4096]
    double timeBudgetSeconds = 0;  // stop after the pass that reaches it; 0: no budget
    uint64_t seed = 1;
    // Simulate every effect the method has, whatever the plan says (the skip tests' switch).
    bool ignorePlan = false;
    EffectPlanParams plan;
    void validate() const;
};

// Linear images of the camera's size; beauty = emitted + direct + indirectDiffuse +
// indirectGlossy to rounding. The G-buffer layers come from each pixel's centre ray: background
// pixels have zeros, object −1 and depth 0.
struct RenderLayers {
    Image beauty, emitted, direct, indirectDiffuse, indirectGlossy;  // 3 channels
    Image albedo;                                                    // kd, 3 channels
    Image normal;    // the shading normal, world space, towards the eye (3 channels)
    Image objectId;  // 1 channel: the object's index, −1 for the background
    Image depth;     // 1 channel: distance from the eye (scene units)
};

struct ConvergencePoint {
    int samplesPerPixel = 0;
    double seconds = 0;         // since the first pass began
    double relativeError = -1;  // estimated (see above); −1 before 2 samples
};

struct RenderStats {
    double bvhSeconds = 0, gbufferSeconds = 0, renderSeconds = 0;
    uint64_t rays = 0;          // cast by the render passes (not the BVH or G-buffer)
    double mraysPerSecond = 0;  // rays / renderSeconds / 1e6
    size_t bvhBytes = 0, bufferBytes = 0;
    int samplesPerPixel = 0;  // reached
    bool stoppedByBudget = false;
    std::vector<ConvergencePoint> convergence;
};

struct RenderResult {
    RenderLayers layers;
    EffectPlan plan;
    RenderStats stats;
};

// Renders `camera` of `scene` (both valid). Throws InputError for bad parameters. `progress`
// hears the fraction of samples (or of the budget) done; nthreads 0: all cores. Every pixel's
// random numbers come from its own stream of params.seed: the images do not depend on the
// thread count.
RenderResult renderFrame(const Scene& scene, const Camera& camera, const RenderParams& params,
                         const ProgressCallback& progress = {}, int nthreads = 0);
// The same with the caller's tracer of the scene (shared with other passes; bvhSeconds is then
// 0), keeping the frame's G-buffer in *gbuffer when it is not null.
RenderResult renderFrame(const Scene& scene, const RayTracer& tracer, const Camera& camera,
                         const RenderParams& params, const ProgressCallback& progress, int nthreads,
                         GBuffer* gbuffer);

}  // namespace appear
