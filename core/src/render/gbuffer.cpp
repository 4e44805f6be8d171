#include <appear/render/gbuffer.h>

#include <cmath>
#include <limits>

#include <appear/render/camera_rays.h>
#include <appear/render/primary_rays.h>
#include <appear/render/surface.h>
#include <appear/util/error.h>

namespace appear {

void GBufferParams::validate() const {
    if (supersampling != 1 && supersampling != 2)
        throw InputError("G-buffer: supersampling must be 1 or 2 (per axis), not " +
                         std::to_string(supersampling));
}

GBuffer renderGBuffer(const Scene& scene, const RayTracer& tracer, const Camera& camera,
                      const GBufferParams& params, int nthreads) {
    params.validate();
    const CameraFrame frame = cameraFrame(camera);
    const int k = params.supersampling;
    GBuffer gb;
    gb.width = camera.width * k, gb.height = camera.height * k;
    const size_t n = size_t(gb.width) * size_t(gb.height);
    gb.position.assign(n, glm::vec3(0.0f));
    gb.normal.assign(n, glm::vec3(0.0f));
    gb.kd.assign(n, Rgb{}), gb.ks.assign(n, Rgb{});
    gb.g.assign(n, 0.0f);
    gb.depth.assign(n, std::numeric_limits<float>::infinity());
    gb.object.assign(n, -1), gb.material.assign(n, -1);
    gb.triangle.assign(n, kNoHit);
    forEachPrimaryRay(
        tracer, frame, gb.width, gb.height, double(k),
        [&](int x, int y, const Ray& ray, const Hit& hit) {
            if (!hit.hit()) return;
            const SurfacePoint s = surfaceAt(scene, hit, ray);
            const size_t p = gb.index(x, y);
            gb.position[p] = glm::vec3(s.position);
            gb.normal[p] = glm::vec3(s.shadingNormal);
            gb.kd[p] = s.lobe.kd, gb.ks[p] = s.lobe.ks;
            gb.g[p] = float(s.lobe.g);
            gb.depth[p] = hit.t;  // primary directions are unit: t is the distance
            gb.object[p] = s.object, gb.material[p] = s.material;
            gb.triangle[p] = s.triangle;
        },
        nthreads);
    return gb;
}

Image gbufferImage(const GBuffer& gb, const std::string& channel) {
    const bool rgb = channel == "normal" || channel == "kd" || channel == "ks";
    if (!rgb && channel != "g" && channel != "depth" && channel != "object")
        throw InputError("G-buffer: no channel '" + channel +
                         "' (normal, kd, ks, g, depth, object)");
    Image im(gb.width, gb.height, rgb ? 3 : 1, 0.0f);
    for (int y = 0; y < gb.height; ++y)
        for (int x = 0; x < gb.width; ++x) {
            const size_t p = gb.index(x, y);
            if (gb.object[p] < 0) continue;
            if (channel == "normal")
                for (int c = 0; c < 3; ++c) im.at(x, y, c) = gb.normal[p][c];
            else if (rgb) {
                const Rgb& v = channel == "kd" ? gb.kd[p] : gb.ks[p];
                im.at(x, y, 0) = float(v.r), im.at(x, y, 1) = float(v.g),
                            im.at(x, y, 2) = float(v.b);
            } else
                im.at(x, y, 0) = channel == "g"       ? gb.g[p]
                                 : channel == "depth" ? gb.depth[p]
                                                      : float(gb.object[p] + 1);
        }
    return im;
}

}  // namespace appear
