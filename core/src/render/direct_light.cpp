#include <appear/render/direct_light.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include <appear/render/camera_rays.h>
#include <appear/render/primary_rays.h>
#include <appear/util/error.h>

namespace appear {
namespace {

// The margin a spawned ray keeps from the surface: float positions carry ~1e-7 relative error,
// and Embree's hit distances a few ulps more.
double surfaceMargin(const glm::dvec3& p) {
    return 1e-4 * (1.0 + std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
}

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
    r.tfar = 1.0f - 1e-4f;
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

Rgb directLight(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                const glm::dvec3& wo, const DirectLightParams& params, Rng& rng) {
    Rgb L = pointLightRadiance(tracer, lights, s, wo);
    if (lights.triangles.empty()) return L;
    const int n = params.areaSamples;
    const int side = int(std::lround(std::sqrt(double(n))));
    const bool grid = side * side == n;
    Rgb area;
    for (int k = 0; k < n; ++k) {
        // Stratified: the sample's stratum of [0, 1)², jittered inside it.
        const double u1 =
            grid ? (k % side + rng.uniformDouble()) / side : (k + rng.uniformDouble()) / n;
        const double u2 = grid ? (k / side + rng.uniformDouble()) / side : rng.uniformDouble();
        const LightPoint p = sampleLightPoint(lights, u1, u2);
        const EmissiveTriangle& t = lights.triangles[p.index];
        const glm::dvec3 d = p.position - s.position;
        const double r2 = glm::dot(d, d);
        if (!(r2 > 0)) continue;
        const glm::dvec3 wi = d / std::sqrt(r2);
        const double cosLight = -glm::dot(t.normal, wi);  // the light's front faces the point
        const double cosine = lightCosine(s, wi);
        if (cosLight <= 0 || cosine <= 0) continue;
        if (tracer.occluded(shadowRay(s, p.position, &t.normal))) continue;
        const double weight = cosine * cosLight / (r2 * p.areaPdf);
        area += phongBrdf(s.lobe, s.shadingNormal, wo, wi) * t.radiance * weight;
    }
    L += area * (1.0 / n);
    return L;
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
            if (!hit.hit()) return;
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
