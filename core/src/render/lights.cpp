#include <appear/render/lights.h>

#include <algorithm>
#include <cmath>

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
    for (size_t i = 0; i < set.triangles.size(); ++i) {
        const double share = set.cumulativePower[i] - (i > 0 ? set.cumulativePower[i - 1] : 0.0);
        set.triangles[i].areaPdf = share / set.triangles[i].area;
    }
    if (scene.environment) {
        set.environment = &*scene.environment;
        set.environmentSampling = environmentDistribution(*scene.environment);
    }
    return set;
}

Rgb emittedRadiance(const Rgb& radiance, const glm::dvec3& frontNormal, const glm::dvec3& towards) {
    return glm::dot(frontNormal, towards) > 0 ? radiance : Rgb{};
}

double lightAreaPdf(const LightSet& lights, size_t index) {
    return lights.triangles[index].areaPdf;
}

int emitterIndex(const LightSet& lights, uint32_t triangle) {
    return triangle < lights.emitterOfTriangle.size() ? lights.emitterOfTriangle[triangle] : -1;
}

Rgb escapedRadiance(const Scene& scene, const glm::dvec3& towards) {
    return scene.environment ? environmentRadiance(*scene.environment, towards) : Rgb{};
}

Rgb environmentRadiance(const EnvironmentLight& e, const glm::dvec3& towards) {
    const glm::dvec2 uv = environmentMapPoint(e.rotationDegrees, towards);
    float rgb[4] = {0, 0, 0, 0};
    sampleBilinearWrapped(e.radiance.view(), uv.x * e.radiance.width(),
                          std::clamp(uv.y * e.radiance.height(), 0.5, e.radiance.height() - 0.5),
                          rgb);
    return {e.scale * rgb[0], e.scale * rgb[1], e.scale * rgb[2]};
}

}  // namespace appear
