#pragma once

// The deferred-shading buffer the thesis's cache methods splat into (§3.4: "per-pixel position,
// normals, and reflectance (diffuse color, specular color, and Phong exponent)"), from the
// camera's primary rays, traced in 8-ray packets over 4 x 2 pixel blocks.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <appear/image/image.h>
#include <appear/render/ray_tracer.h>
#include <appear/scene/scene.h>

namespace appear {

struct GBufferParams {
    // Supersampling: sub x sub primary rays per pixel on a regular grid (1 or 2), each kept as
    // its own sample (the buffer is sub * width x sub * height); resolving to pixels is the
    // shading's business, so no attribute is averaged across an edge.
    int supersampling = 1;
    void validate() const;
};

struct GBuffer {
    int width = 0, height = 0;  // samples (pixels x supersampling)
    // Per sample; background samples have object -1, depth +inf and zeros elsewhere.
    std::vector<glm::vec3> position, normal;  // world space; the shading normal, towards the eye
    std::vector<Rgb> kd, ks;
    std::vector<float> g, depth;  // Phong exponent; distance from the eye along the ray
    std::vector<int32_t> object, material;
    std::vector<uint32_t> triangle;
    size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
    bool covered(int x, int y) const { return object[index(x, y)] >= 0; }
};

// The G-buffer of `camera` (valid; Scene::validate). nthreads 0: all cores.
GBuffer renderGBuffer(const Scene& scene, const RayTracer& tracer, const Camera& camera,
                      const GBufferParams& params = {}, int nthreads = 0);

// A G-buffer channel as an image, for AOVs and inspection: "normal" (xyz as rgb, unscaled),
// "kd", "ks", "g", "depth" (background 0) and "object" (the id + 1, background 0).
Image gbufferImage(const GBuffer& gbuffer, const std::string& channel);

}  // namespace appear
