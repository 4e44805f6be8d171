#pragma once

// Which texels of a texture a model's surface actually shows (thesis §7.2.1: "textures contain
// areas with pixel values that do not map to the surface and should be excluded as they are not
// part of the reflectance we seek to sample"). The thesis clears a texture's alpha and draws the
// UV polygons into it; here the same mask is rasterised from the triangles' texture coordinates,
// so a model's textures can feed a colour manifold like photographs do.

#include <cstdint>
#include <string>
#include <vector>

#include <appear/image/image.h>
#include <appear/scene/scene.h>

namespace appear {

// One triangle in a texture repeats the texture at most this many times along v before it is
// taken to cover every texel (a tiling pattern laid over a floor shows all of it; rasterising
// 10^6 repeats would cost 10^6 passes over the texture for nothing).
inline constexpr double kCoverageMaxRepeats = 64.0;

// The texels (row-major from the top row, 1 = covered) of the kd texture of material `material`
// that its triangles show: a texel counts when its centre lies inside a triangle's UV triangle
// or a triangle's centroid falls in it when it holds no texel centre (so a triangle smaller than a
// texel still counts). UVs wrap as the renderer samples them (repeat; v = 0 is the bottom row).
// Empty when the material has no kd texture or the mesh no UVs. `scene` must be valid.
std::vector<uint8_t> kdTextureCoverage(const Scene& scene, int material);

// A model's reflectance as one RGBA image the manifold acquisition samples like a photograph:
// per material with a kd texture, that texture times the material's kd (the albedo the surface
// has, linear), its alpha the coverage above; the parts stacked top to bottom in material order,
// narrower ones padded with alpha 0. Textures shared by materials appear once per material,
// each with its own triangles' coverage.
struct ReflectanceAtlasPart {
    std::string material;  // its name
    int texture = kNoTexture;
    int top = 0, width = 0, height = 0;  // where it lies in the atlas
    size_t coveredTexels = 0;
};
struct ReflectanceAtlas {
    Image rgba;  // empty when no material has a kd texture
    std::vector<ReflectanceAtlasPart> parts;
    size_t untexturedMaterials = 0;  // used by triangles but with a constant kd: not sampled
};
ReflectanceAtlas reflectanceAtlas(const Scene& scene);

}  // namespace appear
