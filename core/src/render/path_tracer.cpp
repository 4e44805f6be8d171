#include <appear/render/path_tracer.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include <appear/render/camera_rays.h>
#include <appear/render/direct_light.h>
#include <appear/render/sample_points.h>
#include <appear/render/surface.h>
#include <appear/scene/phong.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {
namespace {

double maxChannel(const Rgb& c) {
    return std::max({c.r, c.g, c.b});
}

// One light sample from the emitting triangles, weighted against the BSDF's own sampling of the
// same direction.
Rgb areaLightSample(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                    const glm::dvec3& wo, Rng& rng) {
    if (lights.triangles.empty()) return {};
    const double u1 = rng.uniformDouble(), u2 = rng.uniformDouble();
    const LightPoint p = sampleLightPoint(lights, u1, u2);
    const EmissiveTriangle& t = lights.triangles[p.index];
    const glm::dvec3 d = p.position - s.position;
    const double r2 = glm::dot(d, d);
    if (!(r2 > 0)) return {};
    const glm::dvec3 wi = d / std::sqrt(r2);
    const double cosLight = -glm::dot(t.normal, wi), cosine = lightCosine(s, wi);
    if (cosLight <= 0 || cosine <= 0) return {};
    if (tracer.occluded(shadowRay(s, p.position, &t.normal))) return {};
    const double lightPdf = p.areaPdf * r2 / cosLight;  // per solid angle at s
    const double w = powerHeuristic(lightPdf, phongPdf(s.lobe, s.shadingNormal, wo, wi));
    return phongBrdf(s.lobe, s.shadingNormal, wo, wi) * t.radiance * (cosine * w / lightPdf);
}

// One light sample from the environment, weighted against the BSDF's sampling of the same
// direction (the escape below takes the complementary weight).
Rgb environmentLightSample(const RayTracer& tracer, const LightSet& lights, const SurfacePoint& s,
                           const glm::dvec3& wo, Rng& rng) {
    if (lights.environmentSampling.empty()) return {};
    const double u1 = rng.uniformDouble(), u2 = rng.uniformDouble();
    const EnvironmentSample e = sampleEnvironment(lights.environmentSampling, u1, u2);
    const double cosine = lightCosine(s, e.direction);
    if (!(e.pdf > 0) || cosine <= 0 || tracer.occluded(spawnRay(s, e.direction))) return {};
    const double w = powerHeuristic(e.pdf, phongPdf(s.lobe, s.shadingNormal, wo, e.direction));
    return phongBrdf(s.lobe, s.shadingNormal, wo, e.direction) *
           environmentRadiance(*lights.environment, e.direction) * (cosine * w / e.pdf);
}

}  // namespace

void PathTracerParams::validate() const {
    if (samplesPerPixel < 1 || samplesPerPixel > (1 << 20))
        throw InputError("path tracer: samples per pixel must be in [1, 1048576], not " +
                         std::to_string(samplesPerPixel));
    if (maxBounces < 0 || maxBounces > 1024)
        throw InputError("path tracer: bounces must be in [0, 1024], not " +
                         std::to_string(maxBounces));
    if (rouletteDepth < 0) throw InputError("path tracer: the roulette depth must be >= 0");
}

PathRadiance tracePathParts(const Scene& scene, const RayTracer& tracer, const LightSet& lights,
                            const Ray& ray, const PathTracerParams& params, Rng& rng) {
    PathRadiance parts;
    Rgb beta{1, 1, 1};
    Ray r = ray;
    glm::dvec3 previous(0.0);
    double bsdfPdf = 0;  // of the direction that led here; 0 for the camera's ray
    bool firstSpecular = false;
    // Where light found at this vertex goes: emission at the camera's hit is `emitted`; light
    // reaching the first hit (its light sample, or an emitter its bounce finds) is `direct`;
    // everything later is indirect, by the first reflection's lobe part.
    const auto sink = [&](int vertex) -> Rgb& {
        if (vertex == 0) return parts.emitted;
        if (vertex == 1) return parts.direct;
        return firstSpecular ? parts.indirectGlossy : parts.indirectDiffuse;
    };
    for (int bounce = 0;; ++bounce) {
        const Hit hit = tracer.intersect(r);
        const glm::dvec3 dir = glm::normalize(glm::dvec3(r.direction));
        if (!hit.hit()) {
            if (scene.environment) {
                // Seen by the camera: all of it; found by a BSDF sample: weighted against the
                // environment sample that could have found it.
                const double w =
                    bounce > 0 && !lights.environmentSampling.empty()
                        ? powerHeuristic(bsdfPdf, environmentPdf(lights.environmentSampling, dir))
                        : 1.0;
                sink(bounce) += beta * environmentRadiance(*scene.environment, dir) * w;
            }
            break;
        }
        const SurfacePoint s = surfaceAt(scene, hit, r);
        const glm::dvec3 wo = -dir;
        if (!isBlack(s.emission)) {
            const Rgb Le = emittedRadiance(s.emission, s.frontNormal, wo);
            // Seen by the camera: all of it. Found by a BSDF sample: weighted against the light
            // sample that could have found it at the vertex before.
            double w = 1.0;
            const int e = emitterIndex(lights, s.triangle);
            if (bounce > 0 && e >= 0) {
                const double r2 = glm::dot(s.position - previous, s.position - previous);
                const double cosLight = std::abs(glm::dot(s.frontNormal, wo));
                const double lightPdf =
                    cosLight > 0 ? lightAreaPdf(lights, size_t(e)) * r2 / cosLight : 0.0;
                w = powerHeuristic(bsdfPdf, lightPdf);
            }
            sink(bounce) += beta * Le * w;
        }
        if (bounce == params.maxBounces) break;
        sink(bounce + 1) += beta * (pointLightRadiance(tracer, lights, s, wo) +
                                    areaLightSample(tracer, lights, s, wo, rng) +
                                    environmentLightSample(tracer, lights, s, wo, rng));
        const PhongSample b = samplePhong(s.lobe, s.shadingNormal, wo, rng.uniformDouble(),
                                          rng.uniformDouble(), rng.uniformDouble());
        // No continuation below the geometric surface (a shading normal may allow it).
        if (isBlack(b.weight) || glm::dot(s.geometricNormal, b.wi) <= 0) break;
        if (bounce == 0) firstSpecular = b.specular;
        beta = beta * b.weight;
        if (params.rouletteDepth > 0 && bounce + 1 >= params.rouletteDepth) {
            const double q = std::min(0.95, maxChannel(beta));
            if (!(rng.uniformDouble() < q)) break;
            beta = beta * (1.0 / q);
        }
        previous = s.position;
        bsdfPdf = b.pdf;
        r = spawnRay(s, b.wi);
    }
    // A path's estimate is finite by construction; this guards the image against a rounding
    // accident (a zero pdf that slipped through) rather than let a NaN reach a file.
    const Rgb L = parts.total();
    if (!(std::isfinite(L.r) && std::isfinite(L.g) && std::isfinite(L.b))) return {};
    return parts;
}

Image renderPath(const Scene& scene, const RayTracer& tracer, const Camera& camera,
                 const PathTracerParams& params, int nthreads) {
    params.validate();
    const LightSet lights = collectLights(scene);
    const CameraFrame frame = cameraFrame(camera);
    Image out(camera.width, camera.height, 3, 0.0f);
    parallelFor(
        0, int64_t(camera.height),
        [&](int64_t yy) {
            prepareThreadForTracing();
            const int y = int(yy);
            for (int x = 0; x < camera.width; ++x) {
                Rng rng(params.seed, uint64_t(y) * uint64_t(camera.width) + uint64_t(x));
                Rgb sum;
                for (int k = 0; k < params.samplesPerPixel; ++k) {
                    const Ray ray =
                        primaryRay(frame, x + rng.uniformDouble(), y + rng.uniformDouble());
                    sum += tracePath(scene, tracer, lights, ray, params, rng);
                }
                const double k = 1.0 / params.samplesPerPixel;
                out.at(x, y, 0) = float(sum.r * k), out.at(x, y, 1) = float(sum.g * k),
                             out.at(x, y, 2) = float(sum.b * k);
            }
        },
        nthreads, 1);
    return out;
}

}  // namespace appear
