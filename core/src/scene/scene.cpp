#include <appear/scene/scene.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include <appear/util/error.h>

namespace appear {
namespace {

bool finite(const Rgb& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}
bool nonNegative(const Rgb& c) {
    return finite(c) && c.r >= 0 && c.g >= 0 && c.b >= 0;
}
std::string rgbText(const Rgb& c) {
    return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) +
           ")";
}
template <class V>
bool finiteVector(const V& v) {
    for (int i = 0; i < int(V::length()); ++i)
        if (!std::isfinite(double(v[i]))) return false;
    return true;
}

// Positions, eyes and lights within ±1e15: beyond, a float keeps no fraction of a scene unit and
// Embree's traversal overflows (Debian's Embree asserts on a vertex at 1.8e36, found by the fuzz
// target).
constexpr double kMaxCoordinate = 1e15;
template <class V>
bool withinReach(const V& v) {
    for (int i = 0; i < int(V::length()); ++i)
        if (!(std::abs(double(v[i])) <= kMaxCoordinate)) return false;
    return true;
}

void requireTexture(const Scene& s, const Material& m, int index, const char* what,
                    std::initializer_list<int> channels) {
    if (index == kNoTexture) return;
    const std::string where = "material '" + m.name + "': " + what;
    if (index < 0 || size_t(index) >= s.textures.size())
        throw InputError(where + " is texture " + std::to_string(index) + " of " +
                         std::to_string(s.textures.size()));
    const Texture& t = s.textures[size_t(index)];
    if (t.image.empty()) throw InputError(where + " '" + t.name + "' is empty");
    if (std::find(channels.begin(), channels.end(), t.image.channels()) == channels.end())
        throw InputError(where + " '" + t.name + "' has " + std::to_string(t.image.channels()) +
                         " channels");
    if (s.mesh.uvs.empty())
        throw InputError(where + " '" + t.name +
                         "' needs texture coordinates, and the mesh has none");
}

void validateMaterial(const Scene& s, const Material& m) {
    const std::string where = "material '" + m.name + "': ";
    if (!nonNegative(m.kd))
        throw InputError(where + "diffuse albedo kd " + rgbText(m.kd) + " must be finite and >= 0");
    if (!nonNegative(m.ks))
        throw InputError(where + "specular albedo ks " + rgbText(m.ks) +
                         " must be finite and >= 0");
    if (!(std::isfinite(m.g) && m.g >= 0 && m.g <= kMaxPhongExponent))
        throw InputError(where + "Phong exponent " + std::to_string(m.g) + ", must be in [0, " +
                         std::to_string(int(kMaxPhongExponent)) + "]");
    if (!nonNegative(m.emission))
        throw InputError(where + "emission " + rgbText(m.emission) + " must be finite and >= 0");
    if (!std::isfinite(m.bumpScale)) throw InputError(where + "bump scale is not finite");
    requireTexture(s, m, m.kdTexture, "kd texture", {1, 3, 4});
    requireTexture(s, m, m.ksTexture, "ks texture", {1, 3, 4});
    requireTexture(s, m, m.gTexture, "exponent texture", {1, 3, 4});
    requireTexture(s, m, m.bumpTexture, "bump texture", {1, 3, 4});
}

void validateMesh(const Scene& s) {
    const TriangleMesh& m = s.mesh;
    if (m.triangles.empty()) throw InputError("scene: no triangles, nothing to render");
    const size_t n = m.positions.size(), t = m.triangles.size();
    if (!m.normals.empty() && m.normals.size() != n)
        throw InputError("scene: " + std::to_string(m.normals.size()) + " normals for " +
                         std::to_string(n) + " vertices");
    if (!m.uvs.empty() && m.uvs.size() != n)
        throw InputError("scene: " + std::to_string(m.uvs.size()) + " texture coordinates for " +
                         std::to_string(n) + " vertices");
    if (m.objectIds.size() != t || m.materialIds.size() != t)
        throw InputError("scene: " + std::to_string(t) + " triangles but " +
                         std::to_string(m.objectIds.size()) + " object and " +
                         std::to_string(m.materialIds.size()) + " material ids");
    for (size_t i = 0; i < n; ++i) {
        if (!finiteVector(m.positions[i]))
            throw InputError("scene: vertex " + std::to_string(i) +
                             " has a position that is not finite");
        if (!withinReach(m.positions[i]))
            throw InputError("scene: vertex " + std::to_string(i) +
                             " lies beyond 1e15 scene units of the origin (float arithmetic "
                             "and Embree's traversal break down there)");
        if (!m.normals.empty() && !finiteVector(m.normals[i]))
            throw InputError("scene: vertex " + std::to_string(i) +
                             " has a normal that is not finite");
        if (!m.uvs.empty() && !finiteVector(m.uvs[i]))
            throw InputError("scene: vertex " + std::to_string(i) +
                             " has a texture coordinate that is not finite");
    }
    for (size_t i = 0; i < t; ++i) {
        for (int k = 0; k < 3; ++k)
            if (m.triangles[i][k] >= n)
                throw InputError("scene: triangle " + std::to_string(i) + ": vertex " +
                                 std::to_string(m.triangles[i][k]) + " of " + std::to_string(n));
        if (m.objectIds[i] < 0 || size_t(m.objectIds[i]) >= s.objects.size())
            throw InputError("scene: triangle " + std::to_string(i) + ": object " +
                             std::to_string(m.objectIds[i]) + " of " +
                             std::to_string(s.objects.size()));
        if (m.materialIds[i] < 0 || size_t(m.materialIds[i]) >= s.materials.size())
            throw InputError("scene: triangle " + std::to_string(i) + ": material " +
                             std::to_string(m.materialIds[i]) + " of " +
                             std::to_string(s.materials.size()));
    }
}

}  // namespace

void validateCamera(const Camera& c) {
    const std::string where = "camera '" + c.name + "': ";
    if (!finiteVector(c.eye) || !finiteVector(c.target) || !finiteVector(c.up))
        throw InputError(where + "eye, target and up must be finite");
    if (!withinReach(c.eye) || !withinReach(c.target))
        throw InputError(where + "eye and target must lie within 1e15 scene units of the origin");
    const glm::dvec3 view = c.target - c.eye;
    if (!(glm::length(view) > 0)) throw InputError(where + "the eye is at the target");
    if (!(glm::length(glm::cross(glm::normalize(view), c.up)) > 1e-9 * glm::length(c.up)) ||
        !(glm::length(c.up) > 0))
        throw InputError(where + "up is parallel to the view direction (or zero)");
    if (!(c.verticalFovDegrees > 0 && c.verticalFovDegrees < 180))
        throw InputError(where + "vertical field of view " + std::to_string(c.verticalFovDegrees) +
                         ", must be in (0, 180) degrees");
    constexpr int kMaxSide = 16384;  // 268 MPixel: larger is a typo, not a render
    if (c.width < 1 || c.height < 1 || c.width > kMaxSide || c.height > kMaxSide)
        throw InputError(where + "resolution " + std::to_string(c.width) + "x" +
                         std::to_string(c.height) + ", each side must be in [1, " +
                         std::to_string(kMaxSide) + "]");
}

void Scene::validate() const {
    validateMesh(*this);
    for (const Material& m : materials) validateMaterial(*this, m);
    for (const PointLight& l : pointLights)
        if (!finiteVector(l.position) || !withinReach(l.position) || !nonNegative(l.intensity))
            throw InputError("point light '" + l.name + "': position and intensity " +
                             rgbText(l.intensity) + " must be finite, the intensity >= 0");
    if (environment) {
        const EnvironmentLight& e = *environment;
        if (e.radiance.empty() || e.radiance.channels() < 3)
            throw InputError("environment '" + e.name + "': needs a colour map (3 channels)");
        if (!(std::isfinite(e.scale) && e.scale >= 0) || !std::isfinite(e.rotationDegrees))
            throw InputError("environment '" + e.name +
                             "': scale must be finite and >= 0, the rotation finite");
        for (float v : e.radiance.values())
            if (!(std::isfinite(v) && v >= 0))
                throw InputError("environment '" + e.name +
                                 "': a radiance that is negative or not finite");
    }
    for (const Camera& c : cameras) validateCamera(c);
}

bool hasLight(const Scene& scene) {
    if (!scene.pointLights.empty() || scene.environment) return true;
    for (int id : scene.mesh.materialIds)
        if (scene.materials[size_t(id)].emits()) return true;
    return false;
}

NegativeRadiance clampNegativeRadiance(Image& radiance) {
    NegativeRadiance n;
    for (float& v : radiance.values())
        if (v < 0) {
            ++n.values;
            n.mostNegative = std::min(n.mostNegative, double(v));
            v = 0;
        }
    return n;
}

bool conserveEnergy(Material& m) {
    const double sum = std::max({m.kd.r + m.ks.r, m.kd.g + m.ks.g, m.kd.b + m.ks.b});
    if (!(sum > 1)) return false;
    const double k = 1 / sum;
    m.kd = {m.kd.r * k, m.kd.g * k, m.kd.b * k};
    m.ks = {m.ks.r * k, m.ks.g * k, m.ks.b * k};
    return true;
}

}  // namespace appear
