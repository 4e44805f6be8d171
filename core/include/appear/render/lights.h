#pragma once

// The scene's emitters as the renderers sample them: point lights, and area lights made of the
// triangles whose material emits. An emitting triangle is a diffuse emitter of radiance Le on
// its front, the side (b − a) x (c − a) points to (OBJ's counter-clockwise winding), as pbrt's
// area lights are by default; its back emits nothing (surfaces still reflect on both sides).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include <appear/color/types.h>
#include <appear/render/environment_sampling.h>
#include <appear/scene/scene.h>

namespace appear {

struct EmissiveTriangle {
    uint32_t triangle = 0;
    glm::dvec3 a{0.0}, b{0.0}, c{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};  // unit, along (b − a) x (c − a): the emitting side
    double area = 0.0;
    Rgb radiance;
    double areaPdf = 0.0;  // sampleLightPoint's pdf on it, per unit area: its power share / area
};

struct LightSet {
    std::vector<PointLight> points;
    std::vector<EmissiveTriangle> triangles;  // zero-area emitters left out
    // For choosing a triangle in proportion to its power (area x mean radiance): ascending, the
    // last entry 1. Empty without emitting triangles.
    std::vector<double> cumulativePower;
    std::vector<int> emitterOfTriangle;  // per mesh triangle: its index in `triangles`, or -1
    // The scene's environment (null without one; it lives in the scene) and its sampling.
    const EnvironmentLight* environment = nullptr;
    EnvironmentDistribution environmentSampling;
    bool empty() const { return points.empty() && triangles.empty() && !environment; }
};

// The scene's emitters; the set refers to the scene's environment, so the scene must outlive it.
LightSet collectLights(const Scene& scene);

// The emitted radiance seen from direction `towards` (unit, from the emitter to the viewer) of a
// surface point: Le on the front (⟨n_front, towards⟩ > 0), 0 behind. `frontNormal` is the
// triangle's winding normal, not the two-sided normal a SurfacePoint carries.
Rgb emittedRadiance(const Rgb& radiance, const glm::dvec3& frontNormal, const glm::dvec3& towards);

// A point on a triangle, uniform over its area, from two uniforms in [0, 1). The square-root
// warp (Shirley): continuous in (u1, u2), so stratified uniforms stay stratified on the triangle.
inline glm::dvec3 pointOnTriangle(const EmissiveTriangle& t, double u1, double u2) {
    const double s = std::sqrt(u1);
    return (1 - s) * t.a + s * (1 - u2) * t.b + s * u2 * t.c;
}

// A sampled point on the emitting triangles as the direct-light estimators use it: the triangle
// chosen by u1 in proportion to power (u1 then rescaled inside the triangle's share, so that
// stratified u1 stay stratified across the emitters), the point uniform over its area.
struct LightPoint {
    size_t index = 0;  // into LightSet::triangles
    glm::dvec3 position{0.0};
    double areaPdf = 0.0;  // P(triangle) / area, per unit area
};
// Inline: it is on every area-light sample's critical path (a call cost ~10% of direct lighting).
inline LightPoint sampleLightPoint(const LightSet& lights, double u1, double u2) {
    const auto& c = lights.cumulativePower;
    const size_t i = size_t(std::min<std::ptrdiff_t>(
        std::upper_bound(c.begin(), c.end(), u1) - c.begin(), std::ptrdiff_t(c.size()) - 1));
    const double lo = i > 0 ? c[i - 1] : 0.0, share = c[i] - lo;
    const double v1 = share > 0 ? std::clamp((u1 - lo) / share, 0.0, 1.0) : u1;
    return {i, pointOnTriangle(lights.triangles[i], v1, u2), lights.triangles[i].areaPdf};
}
// The area pdf sampleLightPoint gives a point on triangle `index`.
double lightAreaPdf(const LightSet& lights, size_t index);
// Index into LightSet::triangles of the mesh triangle `triangle`, or -1 if it does not emit.
int emitterIndex(const LightSet& lights, uint32_t triangle);

// The environment's radiance arriving from direction `towards` (unit, pointing away from the
// scene into the sky), scaled; the map's layout as scene.h's EnvironmentLight says.
Rgb environmentRadiance(const EnvironmentLight& environment, const glm::dvec3& towards);
// What a ray that hits nothing sees towards `towards` (unit): the scene's environment, or black.
Rgb escapedRadiance(const Scene& scene, const glm::dvec3& towards);

}  // namespace appear
