#include <appear/render/direct_light.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include <appear/render/camera_rays.h>
#include <appear/render/primary_rays.h>
#include <appear/render/sample_points.h>
#include <appear/util/error.h>

namespace appear {
namespace {

// The margin a spawned ray keeps from the surface: float positions carry ~1e-7 relative error,
// and Embree's hit distances a few ulps more.
double surfaceMargin(const glm::dvec3& p) {
    return 1e-4 * (1.0 + std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
}

// A shadow ray's segment is t in [0, kShadowRayEnd): it stops just short of its target.
constexpr float kShadowRayEnd = 1.0f - 1e-4f;

glm::dvec3 pushedOff(const glm::dvec3& p, const glm::dvec3& normal, const glm::dvec3& towards) {
    return p + surfaceMargin(p) * (glm::dot(normal, towards) >= 0 ? normal : -normal);
}

}  // namespace

double lightCosine(const SurfacePoint& s, const glm::dvec3& wi) {
    if (glm::dot(s.geometricNormal, wi) <= 0) return 0.0;
    return std::max(0.0, glm::dot(s.shadingNormal, wi));
}

void DirectLightParams::validate() const {
    if (areaSamples < 1 || areaSamples > 4096)
        throw InputError("direct light: area samples must be in [1, 4096], not " +
                         std::to_string(areaSamples));
}

Ray spawnRay(const SurfacePoint& s, const glm::dvec3& direction) {
    Ray r;
    r.origin = glm::vec3(pushedOff(s.position, s.geometricNormal, direction));
    r.direction = glm::vec3(direction);
    return r;
}

Ray shadowRay(const SurfacePoint& s, const glm::dvec3& target, const glm::dvec3* targetNormal) {
    const glm::dvec3 origin = pushedOff(s.position, s.geometricNormal, target - s.position);
    const glm::dvec3 end =
        targetNormal ? pushedOff(target, *targetNormal, s.position - target) : target;
    Ray r;
    r.origin = glm::vec3(origin);
    r.direction = glm::vec3(end - origin);  // not unit: the segment is t in [0, 1)
    r.tfar = kShadowRayEnd;
    return r;
}

Rgb pointLightRadiance(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                       const glm::dvec3& wo) {
    Rgb L;
    for (const PointLight& light : lights.points) {
        const glm::dvec3 d = light.position - s.position;
        const double r2 = glm::dot(d, d);
        if (!(r2 > 0)) continue;
        const glm::dvec3 wi = d / std::sqrt(r2);
        const double cosine = lightCosine(s, wi);
        if (cosine <= 0 || tracer.occluded(shadowRay(s, light.position))) continue;
        L += phongBrdf(s.lobe, s.shadingNormal, wo, wi) * light.intensity * (cosine / r2);
    }
    return L;
}

Rgb areaLightRadiance(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                      const glm::dvec3& wo, const DirectLightParams& params, Rng& rng) {
    // f is 0 for a view below the shading normal (phongBrdf), whatever the light.
    if (lights.triangles.empty() || glm::dot(s.shadingNormal, wo) <= 0) return {};
    // A diffuse lobe's f is the constant kd / π: it leaves the loop, and so does the unit
    // direction's square root (the cosines are taken against the unnormalised d and divided by
    // r² once more).
    const bool glossy = !isBlack(s.lobe.ks);
    const Strata strata(params.areaSamples);
    // Every accepted sample lies on the geometric normal's side (tested below), so its shadow
    // ray leaves from one pushed-off origin (shadowRay's rule, hoisted).
    const glm::dvec3 origin = s.position + surfaceMargin(s.position) * s.geometricNormal;
    Rgb sum;
    for (int k = 0; k < strata.n; ++k) {
        // Stratified, with 24-bit uniforms: finer than any light's texel of area, and half the
        // generator's serial work.
        const double j1 = rng.uniformFloat(), j2 = rng.uniformFloat();
        const LightPoint p = sampleLightPoint(lights, strata.u1(k, j1), strata.u2(k, j2));
        const EmissiveTriangle& t = lights.triangles[p.index];
        const glm::dvec3 d = p.position - s.position;
        const double r2 = glm::dot(d, d);
        // r cos θ_l and r cos θ; the light's front must face the point, the point's geometric
        // side the light (lightCosine's rule).
        const double lightSide = -glm::dot(t.normal, d);
        const double surfaceSide = glm::dot(s.shadingNormal, d);
        if (!(r2 > 0) || lightSide <= 0 || surfaceSide <= 0 || glm::dot(s.geometricNormal, d) <= 0)
            continue;
        // The target pushed off the light towards the point (its front faces the point).
        const glm::dvec3 end = p.position + surfaceMargin(p.position) * t.normal;
        Ray shadow;
        shadow.origin = glm::vec3(origin);
        shadow.direction = glm::vec3(end - origin);
        shadow.tfar = kShadowRayEnd;
        if (tracer.occluded(shadow)) continue;
        const double weight = surfaceSide * lightSide / (r2 * r2 * p.areaPdf);
        if (glossy)
            sum += phongBrdf(s.lobe, s.shadingNormal, wo, d / std::sqrt(r2)) * t.radiance * weight;
        else
            sum += t.radiance * weight;
    }
    if (!glossy) sum = sum * (s.lobe.kd * (1.0 / std::numbers::pi));
    return sum * strata.perSample;
}

Rgb environmentLightRadiance(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                             const glm::dvec3& wo, const DirectLightParams& params, Rng& rng) {
    if (lights.environmentSampling.empty() || glm::dot(s.shadingNormal, wo) <= 0) return {};
    const EnvironmentDistribution& d = lights.environmentSampling;
    const Strata strata(params.areaSamples);
    Rgb sum;
    // The light from direction wi, weighted by the power heuristic between the environment's pdf
    // and the lobe's (each of the two samples below takes its own side).
    const auto light = [&](const glm::dvec3& wi, double ownPdf, double otherPdf) -> Rgb {
        const double cosine = lightCosine(s, wi);
        if (!(ownPdf > 0) || cosine <= 0 || tracer.occluded(spawnRay(s, wi))) return {};
        return phongBrdf(s.lobe, s.shadingNormal, wo, wi) *
               environmentRadiance(*lights.environment, wi) *
               (cosine * powerHeuristic(ownPdf, otherPdf) / ownPdf);
    };
    for (int k = 0; k < strata.n; ++k) {
        const double j1 = rng.uniformDouble(), j2 = rng.uniformDouble();
        const EnvironmentSample e = sampleEnvironment(d, strata.u1(k, j1), strata.u2(k, j2));
        sum += light(e.direction, e.pdf, phongPdf(s.lobe, s.shadingNormal, wo, e.direction));
        const PhongSample b = samplePhong(s.lobe, s.shadingNormal, wo, rng.uniformDouble(),
                                          rng.uniformDouble(), rng.uniformDouble());
        if (b.pdf > 0) sum += light(b.wi, b.pdf, environmentPdf(d, b.wi));
    }
    return sum * strata.perSample;
}

Rgb directLight(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                const glm::dvec3& wo, const DirectLightParams& params, Rng& rng) {
    return pointLightRadiance(tracer, lights, s, wo) +
           areaLightRadiance(tracer, lights, s, wo, params, rng) +
           environmentLightRadiance(tracer, lights, s, wo, params, rng);
}

Image renderDirect(const Scene& scene, const RayTracer& tracer, const Camera& camera,
                   const DirectLightParams& params, uint64_t seed, int nthreads) {
    params.validate();
    const LightSet lights = collectLights(scene);
    const CameraFrame frame = cameraFrame(camera);
    Image out(camera.width, camera.height, 3, 0.0f);
    forEachPrimaryRay(
        tracer, frame, camera.width, camera.height, 1.0,
        [&](int x, int y, const Ray& ray, const Hit& hit) {
            if (!hit.hit()) {  // the environment seen directly
                const Rgb L = escapedRadiance(scene, glm::normalize(glm::dvec3(ray.direction)));
                out.at(x, y, 0) = float(L.r), out.at(x, y, 1) = float(L.g),
                             out.at(x, y, 2) = float(L.b);
                return;
            }
            Rng rng(seed, uint64_t(y) * uint64_t(camera.width) + uint64_t(x));
            const SurfacePoint s = surfaceAt(scene, hit, ray);
            const glm::dvec3 wo = -glm::dvec3(ray.direction);
            Rgb L = directLight(tracer, lights, s, wo, params, rng);
            L += emittedRadiance(s.emission, s.frontNormal, wo);
            out.at(x, y, 0) = float(L.r), out.at(x, y, 1) = float(L.g),
                         out.at(x, y, 2) = float(L.b);
        },
        nthreads);
    return out;
}

}  // namespace appear
