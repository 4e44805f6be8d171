#include <appear/render/surface.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include <appear/image/sample.h>

namespace appear {
namespace {

void sampleTexture(const Texture& t, const glm::dvec2& uv, float* out) {
    const Image& im = t.image;
    sampleBilinearWrapped(im.view(), uv.x * im.width(), (1.0 - uv.y) * im.height(), out);
}

}  // namespace

Rgb textureColour(const Texture& texture, const glm::dvec2& uv) {
    float v[4] = {0, 0, 0, 0};
    sampleTexture(texture, uv, v);
    if (texture.image.channels() == 1) return {v[0], v[0], v[0]};
    return {v[0], v[1], v[2]};
}

double textureScalar(const Texture& texture, const glm::dvec2& uv) {
    float v[4] = {0, 0, 0, 0};
    sampleTexture(texture, uv, v);
    return v[0];
}

SurfacePoint surfaceAt(const Scene& scene, const Hit& hit, const Ray& ray) {
    const TriangleMesh& m = scene.mesh;
    const glm::uvec3 tri = m.triangles[hit.triangle];
    const double u = hit.u, v = hit.v, w = 1.0 - u - v;
    const glm::dvec3 a(m.positions[tri[0]]), b(m.positions[tri[1]]), c(m.positions[tri[2]]);
    SurfacePoint s;
    s.triangle = hit.triangle;
    s.object = m.objectIds[hit.triangle];
    s.material = m.materialIds[hit.triangle];
    // The barycentric point, not origin + t d: it lies on the triangle to rounding.
    s.position = w * a + u * b + v * c;
    glm::dvec3 ng = glm::cross(b - a, c - a);
    const double area2 = glm::length(ng);
    ng = area2 > 0 ? ng / area2 : glm::dvec3(0.0, 0.0, 1.0);
    s.frontNormal = ng;
    glm::dvec3 ns = ng;
    if (!m.normals.empty()) {
        const glm::dvec3 n = w * glm::dvec3(m.normals[tri[0]]) + u * glm::dvec3(m.normals[tri[1]]) +
                             v * glm::dvec3(m.normals[tri[2]]);
        const double length = glm::length(n);
        if (length > 1e-12) ns = n / length;
    }
    // Two-sided: both normals turned towards the ray's origin.
    if (glm::dot(ng, glm::dvec3(ray.direction)) > 0) ng = -ng;
    if (glm::dot(ns, ng) < 0) ns = -ns;
    s.geometricNormal = ng, s.shadingNormal = ns;
    if (!m.uvs.empty())
        s.uv = w * glm::dvec2(m.uvs[tri[0]]) + u * glm::dvec2(m.uvs[tri[1]]) +
               v * glm::dvec2(m.uvs[tri[2]]);
    const Material& mat = scene.materials[size_t(s.material)];
    s.lobe.kd = mat.kd, s.lobe.ks = mat.ks, s.lobe.g = mat.g;
    s.emission = mat.emission;
    if (mat.kdTexture != kNoTexture)
        s.lobe.kd = s.lobe.kd * textureColour(scene.textures[size_t(mat.kdTexture)], s.uv);
    if (mat.ksTexture != kNoTexture)
        s.lobe.ks = s.lobe.ks * textureColour(scene.textures[size_t(mat.ksTexture)], s.uv);
    if (mat.gTexture != kNoTexture)
        s.lobe.g = std::clamp(mat.g * textureScalar(scene.textures[size_t(mat.gTexture)], s.uv),
                              0.0, kMaxPhongExponent);
    return s;
}

}  // namespace appear
