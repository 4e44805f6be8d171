#pragma once

// Direct lighting (issue 17): the light reflected towards the eye at a surface point straight
// from the emitters, with shadow rays. Point lights: I cos θ / r² each, one shadow ray. Area
// lights: `samples` points per shading point, stratified over the chosen triangle's area, each
// triangle chosen in proportion to its power; the estimator of ∫ f Le cos θ cos θ_l / r² dA.
// The environment: as many directions drawn from the map and from the lobe, combined by MIS.

#include <glm/vec3.hpp>

#include <appear/image/image.h>
#include <appear/render/lights.h>
#include <appear/render/ray_tracer.h>
#include <appear/render/surface.h>
#include <appear/scene/scene.h>
#include <appear/util/rng.h>

namespace appear {

struct DirectLightParams {
    // Area-light samples per shading point; a square number stratifies on a sqrt x sqrt grid
    // (else 1D strata in the first dimension).
    int areaSamples = 4;
    void validate() const;
};

// Radiance (W / (sr m²)) reflected from `s` towards `wo` (unit, from the surface to the viewer)
// by the direct light of `lights`, occluded by `tracer`'s geometry. Finite for every input.
Rgb directLight(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                const glm::dvec3& wo, const DirectLightParams& params, Rng& rng);

// The light from direction wi (unit) reaches the shading frame: 0 when wi lies below the
// geometric surface (no light through it), else the shading normal's cosine, clamped at 0.
double lightCosine(const SurfacePoint& s, const glm::dvec3& wi);

// The radiance the point lights reflect from `s` towards `wo`, one shadow ray each.
Rgb pointLightRadiance(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                       const glm::dvec3& wo);

// The radiance the area lights reflect from `s` towards `wo`: params.areaSamples stratified
// points on the emitters, a shadow ray each.
Rgb areaLightRadiance(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                      const glm::dvec3& wo, const DirectLightParams& params, Rng& rng);

// The radiance the environment reflects from `s` towards `wo`: per sample one direction drawn
// from the environment (stratified) and one from the lobe, each weighted by the power heuristic
// against the other's pdf (multiple importance sampling), a shadow ray each.
Rgb environmentLightRadiance(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                             const glm::dvec3& wo, const DirectLightParams& params, Rng& rng);

// A ray leaving a surface point towards `direction` (a bounce), its origin pushed off the
// surface along the geometric normal on the direction's side by a margin relative to the
// point's magnitude, so that the surface does not find itself.
Ray spawnRay(const SurfacePoint& s, const glm::dvec3& direction);

// The shadow ray from a surface point to `target`, both ends pushed off their surfaces (the
// target along `targetNormal` towards the point, when it lies on a surface: an area light), the
// segment ending just short of the pushed target. Occluded means something lies between. Pushing
// only the origin would let a grazing ray reach the light's plane before its end and find the
// light itself.
Ray shadowRay(const SurfacePoint& s, const glm::dvec3& target,
              const glm::dvec3* targetNormal = nullptr);

// One image of the camera (linear RGB, 3 channels): per pixel one primary ray through its
// centre, the emission seen there plus directLight (where it hits nothing, the environment map
// seen straight, or black). Every pixel's random numbers come from its own stream of `seed`, so
// the image does not depend on the thread count.
Image renderDirect(const Scene& scene, const RayTracer& tracer, const Camera& camera,
                   const DirectLightParams& params, uint64_t seed = 1, int nthreads = 0);

}  // namespace appear
