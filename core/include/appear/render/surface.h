#pragma once

// What a ray's hit needs for shading: the point, its normals, its texture coordinate and its
// material's Phong lobe there (textures applied), for every renderer and the G-buffer.

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <appear/render/ray_tracer.h>
#include <appear/scene/phong.h>
#include <appear/scene/scene.h>

namespace appear {

struct SurfacePoint {
    glm::dvec3 position{0.0};
    // Both unit and on the side the ray came from (surfaces are two-sided): the geometric
    // normal of the triangle, and the shading normal (the vertex normals interpolated, or the
    // geometric one without them), flipped together.
    glm::dvec3 geometricNormal{0.0, 0.0, 1.0}, shadingNormal{0.0, 0.0, 1.0};
    // The triangle's winding normal, unit, (b − a) x (c − a), never flipped: the side an emitter
    // emits to (lights.h).
    glm::dvec3 frontNormal{0.0, 0.0, 1.0};
    glm::dvec2 uv{0.0};
    PhongLobe lobe;  // kd, ks and g with the material's textures applied
    Rgb emission;
    int object = -1, material = -1;
    uint32_t triangle = kNoHit;
};

// The surface at a hit of `ray` (hit.hit() must hold; the scene valid). A shading normal that
// interpolates to zero (opposite vertex normals) falls back to the geometric normal.
SurfacePoint surfaceAt(const Scene& scene, const Hit& hit, const Ray& ray);

// A texture's value at texture coordinate uv ((0, 0) its bottom-left corner, wrapping), bilinear;
// a 1-channel texture is grey.
Rgb textureColour(const Texture& texture, const glm::dvec2& uv);
double textureScalar(const Texture& texture, const glm::dvec2& uv);  // its first channel

}  // namespace appear
