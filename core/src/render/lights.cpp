#include <appear/render/lights.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include <appear/image/sample.h>

namespace appear {

LightSet collectLights(const Scene& scene) {
    LightSet set;
    set.points = scene.pointLights;
    const TriangleMesh& m = scene.mesh;
    set.emitterOfTriangle.assign(m.triangles.size(), -1);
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
        set.emitterOfTriangle[i] = int(set.triangles.size());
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

double lightAreaPdf(const LightSet& lights, size_t index) {
    const auto& c = lights.cumulativePower;
    const double share = c[index] - (index > 0 ? c[index - 1] : 0.0);
    return share / lights.triangles[index].area;
}

LightPoint sampleLightPoint(const LightSet& lights, double u1, double u2) {
    const auto& c = lights.cumulativePower;
    const size_t i = size_t(std::min<std::ptrdiff_t>(
        std::upper_bound(c.begin(), c.end(), u1) - c.begin(), std::ptrdiff_t(c.size()) - 1));
    const double lo = i > 0 ? c[i - 1] : 0.0, share = c[i] - lo;
    const double v1 = share > 0 ? std::clamp((u1 - lo) / share, 0.0, 1.0) : u1;
    return {i, pointOnTriangle(lights.triangles[i], v1, u2), lightAreaPdf(lights, i)};
}

int emitterIndex(const LightSet& lights, uint32_t triangle) {
    return triangle < lights.emitterOfTriangle.size() ? lights.emitterOfTriangle[triangle] : -1;
}

Rgb environmentRadiance(const EnvironmentLight& e, const glm::dvec3& towards) {
    const double turn = e.rotationDegrees * std::numbers::pi / 180.0;
    // Turning the map by +θ about +y looks the direction up turned by −θ.
    const double c = std::cos(turn), s = std::sin(turn);
    const double x = c * towards.x - s * towards.z, z = s * towards.x + c * towards.z;
    const double u = 0.5 + std::atan2(x, -z) / (2.0 * std::numbers::pi);
    const double v = std::acos(std::clamp(towards.y, -1.0, 1.0)) / std::numbers::pi;
    float rgb[4] = {0, 0, 0, 0};
    sampleBilinearWrapped(e.radiance.view(), u * e.radiance.width(),
                          std::clamp(v * e.radiance.height(), 0.5, e.radiance.height() - 0.5), rgb);
    return {e.scale * rgb[0], e.scale * rgb[1], e.scale * rgb[2]};
}

}  // namespace appear
