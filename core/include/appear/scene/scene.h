#pragma once

// A scene as the renderers, the radiance caches, the surface-light-field editor and the material
// transfer see it (thesis ch. 3-5): one triangle mesh whose triangles carry an object and a
// material, materials in the normalised Phong model of phong.h, lights and cameras. A value type
// with no file format: plugins/openmesh reads and writes OBJ/MTL, PLY, OFF and the JSON scene
// file into it. Units: positions in scene units (metres where the file says nothing), radiance in
// W / (sr m²), point-light intensity in W / sr, angles in degrees.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <appear/color/types.h>
#include <appear/image/image.h>

namespace appear {

// A texture as linear values, 1, 3 or 4 channels: a colour texture uses the first three (one
// channel is grey), a scalar texture (exponent, bump) the first; a 4th, alpha, is ignored.
// Texture coordinates wrap (repeat); (0, 0) is the image's bottom-left corner, as in OBJ.
struct Texture {
    std::string name;  // where it came from, for messages
    Image image;
};

inline constexpr int kNoTexture = -1;
inline constexpr double kMaxPhongExponent = 1e4;

struct Material {
    std::string name;
    Rgb kd{0.5, 0.5, 0.5}, ks;   // albedos in [0, 1]; kd + ks ≤ 1 conserves energy (phong.h)
    double g = 1.0;              // Phong exponent in [0, kMaxPhongExponent]
    int kdTexture = kNoTexture;  // multiplies kd
    int ksTexture = kNoTexture;  // multiplies ks
    int gTexture = kNoTexture;   // multiplies g (its first channel)
    // A height map (its first channel) perturbing the shading normal by its gradient; `bumpScale`
    // is the height, in scene units, of a texel value of 1.
    int bumpTexture = kNoTexture;
    double bumpScale = 1.0;
    Rgb emission;  // emitted radiance, the same in every direction (a diffuse area light)
    bool emits() const { return !isBlack(emission); }
};

// A named part of the scene (an OBJ object or group, a file of its own): what the user selects,
// paints and assigns materials to.
struct SceneObject {
    std::string name;
};

// Vertices shared by the triangles that meet there with the same normal and texture coordinate;
// normals and uvs are either empty (flat shading from the triangle; no textures) or one per
// vertex. Per triangle: its three vertices, its object and its material.
struct TriangleMesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<glm::uvec3> triangles;
    std::vector<int> objectIds, materialIds;
    size_t triangleCount() const { return triangles.size(); }
};

struct PointLight {
    std::string name;
    glm::dvec3 position{0.0};
    Rgb intensity;  // W / sr, the same in every direction
};

// Light from infinitely far away, a latitude-longitude map of radiance (3 channels): the map's
// top row looks along +y (up), its centre column along −z, its x growing towards +x at its
// centre, as most HDR panoramas are made; `rotationDegrees` turns it about +y (right-handed:
// +90 brings what was seen towards −z round to −x).
struct EnvironmentLight {
    std::string name;
    Image radiance;
    double scale = 1.0;
    double rotationDegrees = 0.0;
};

// A pinhole camera looking from `eye` at `target`, `up` giving its roll; vertical field of view.
struct Camera {
    std::string name;
    glm::dvec3 eye{0.0, 0.0, 1.0}, target{0.0}, up{0.0, 1.0, 0.0};
    double verticalFovDegrees = 40.0;
    int width = 640, height = 480;
};

// Throws InputError naming the camera for non-finite or degenerate placement (eye at target, up
// along the view), a field of view outside (0, 180) degrees, or a side outside [1, 16384].
void validateCamera(const Camera& camera);

struct Scene {
    TriangleMesh mesh;
    std::vector<SceneObject> objects;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<PointLight> pointLights;
    std::optional<EnvironmentLight> environment;
    std::vector<Camera> cameras;

    // Throws InputError naming the first problem and where it is ("triangle 17: vertex 120 of
    // 100", "material 'wall': Phong exponent -1, must be in [0, 10000]"): indices out of range,
    // arrays of the wrong length, values that are not finite, positions, eyes and lights beyond
    // 1e15 scene units of the origin, negative albedos, radiances or
    // intensities, exponents out of range, textures of the wrong channel count, degenerate
    // cameras, and a scene with nothing to render (no triangle). Zero-area triangles are allowed
    // (renderers skip them); a scene without light is valid and renders black.
    void validate() const;
};

// Whether anything in the scene emits: a point light, an environment map, or a material some
// triangle uses with emission. A scene without renders black.
bool hasLight(const Scene& scene);

// Radiance maps from HDR panoramas often carry small negative values (the ringing of the filters
// that resampled them: Blender's own studio lights reach −0.004), which no light can emit. Sets
// them to 0 and says how many there were and the most negative one, for the reader's warning.
struct NegativeRadiance {
    size_t values = 0;
    double mostNegative = 0;
};
NegativeRadiance clampNegativeRadiance(Image& radiance);

// A material's albedos scaled so that kd + ks ≤ 1 in every channel (the energy-conservation
// bound of phong.h): kd and ks by one factor, 1 / max over the channels of kd + ks, so their
// hues and their ratio (the material's look) are kept. Returns whether it had to scale.
bool conserveEnergy(Material& material);

}  // namespace appear
