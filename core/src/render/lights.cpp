#include <appear/render/lights.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace appear {

LightSet collectLights(const Scene& scene) {
    LightSet set;
    set.points = scene.pointLights;
    const TriangleMesh& m = scene.mesh;
    double total = 0;
    for (size_t i = 0; i < m.triangles.size(); ++i) {
        const Material& mat = scene.materials[size_t(m.materialIds[i])];
        if (!mat.emits()) continue;
        EmissiveTriangle t;
        t.triangle = uint32_t(i);
        t.a = m.positions[m.triangles[i][0]], t.b = m.positions[m.triangles[i][1]],
        t.c = m.positions[m.triangles[i][2]];
        const glm::dvec3 n = glm::cross(t.b - t.a, t.c - t.a);
        const double twiceArea = glm::length(n);
        if (!(twiceArea > 0)) continue;  // nothing to sample: it emits no power
        t.normal = n / twiceArea, t.area = 0.5 * twiceArea;
        t.radiance = mat.emission;
        total += t.area * (t.radiance.r + t.radiance.g + t.radiance.b) / 3;
        set.triangles.push_back(t);
        set.cumulativePower.push_back(total);
    }
    for (double& c : set.cumulativePower) c = total > 0 ? c / total : 1.0;
    if (!set.cumulativePower.empty()) set.cumulativePower.back() = 1.0;
    return set;
}

Rgb emittedRadiance(const Rgb& radiance, const glm::dvec3& frontNormal, const glm::dvec3& towards) {
    return glm::dot(frontNormal, towards) > 0 ? radiance : Rgb{};
}

glm::dvec3 pointOnTriangle(const EmissiveTriangle& t, double u1, double u2) {
    // The square-root warp (Shirley): uniform over the triangle, continuous in (u1, u2), so
    // stratified uniforms stay stratified on the triangle.
    const double s = std::sqrt(u1);
    return (1 - s) * t.a + s * (1 - u2) * t.b + s * u2 * t.c;
}

}  // namespace appear
