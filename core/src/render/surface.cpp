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

// The shading normal perturbed by a height map (Blinn 1978): the surface displaced along n by
// h(uv) has tangents ∂p/∂u + (∂h/∂u) n and ∂p/∂v + (∂h/∂v) n, whose cross product is the new
// normal; ∂p/∂u, ∂p/∂v from the triangle's positions and uvs, ∂h from central differences one
// texel apart. A triangle whose uvs are degenerate keeps its normal.
glm::dvec3 bumped(const glm::dvec3& n, const glm::dvec3 p[3], const glm::dvec2 uv[3],
                  const Texture& height, double scale, const glm::dvec2& at) {
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::dvec2 t1 = uv[1] - uv[0], t2 = uv[2] - uv[0];
    const double det = t1.x * t2.y - t1.y * t2.x;
    if (!(std::abs(det) > 1e-20)) return n;
    const glm::dvec3 dpdu = (t2.y * e1 - t1.y * e2) / det, dpdv = (t1.x * e2 - t2.x * e1) / det;
    const double du = 1.0 / std::max(1, height.image.width());
    const double dv = 1.0 / std::max(1, height.image.height());
    const double dhdu = scale *
                        (textureScalar(height, at + glm::dvec2(du, 0)) -
                         textureScalar(height, at - glm::dvec2(du, 0))) /
                        (2 * du);
    const double dhdv = scale *
                        (textureScalar(height, at + glm::dvec2(0, dv)) -
                         textureScalar(height, at - glm::dvec2(0, dv))) /
                        (2 * dv);
    glm::dvec3 m = glm::cross(dpdu + dhdu * n, dpdv + dhdv * n);
    const double length = glm::length(m);
    if (!(length > 0) || !std::isfinite(length)) return n;
    m /= length;
    return glm::dot(m, n) < 0 ? -m : m;  // on the side of the unperturbed normal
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
    if (!m.uvs.empty())
        s.uv = w * glm::dvec2(m.uvs[tri[0]]) + u * glm::dvec2(m.uvs[tri[1]]) +
               v * glm::dvec2(m.uvs[tri[2]]);
    const Material& mat = scene.materials[size_t(s.material)];
    // The height map displaces along the front's normal, so the bump is taken before the normals
    // turn to the viewer (seen from behind, a bump is a dent).
    if (mat.bumpTexture != kNoTexture && !m.uvs.empty()) {
        const glm::dvec3 p[3] = {a, b, c};
        const glm::dvec2 t[3] = {glm::dvec2(m.uvs[tri[0]]), glm::dvec2(m.uvs[tri[1]]),
                                 glm::dvec2(m.uvs[tri[2]])};
        const glm::dvec3 front = glm::dot(ns, ng) < 0 ? -ns : ns;
        ns = bumped(front, p, t, scene.textures[size_t(mat.bumpTexture)], mat.bumpScale, s.uv);
    }
    // Two-sided: both normals turned towards the ray's origin.
    if (glm::dot(ng, glm::dvec3(ray.direction)) > 0) ng = -ng;
    if (glm::dot(ns, ng) < 0) ns = -ns;
    s.geometricNormal = ng, s.shadingNormal = ns;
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
