#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include <appear/render/surface.h>

using namespace appear;

namespace {

// A 2 x 2 floor at y = 0 facing +y, uv = (x, z) / 2, with a height map rising linearly in u
// (a 64 x 1 ramp, so h = u away from the wrap) scaled by `scale`.
Scene bumpedFloor(double scale) {
    Scene s;
    s.mesh.positions = {{0, 0, 0}, {2, 0, 0}, {2, 0, 2}, {0, 0, 2}};
    s.mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    s.mesh.triangles = {{0, 3, 2}, {0, 2, 1}};
    s.mesh.objectIds = {0, 0}, s.mesh.materialIds = {0, 0};
    s.objects = {{"floor"}};
    Image ramp(64, 1, 1);
    for (int x = 0; x < 64; ++x) ramp.at(x, 0, 0) = (float(x) + 0.5f) / 64;
    s.textures = {{"ramp", ramp}};
    Material m;
    m.name = "bumpy";
    m.bumpTexture = 0, m.bumpScale = scale;
    s.materials = {m};
    s.validate();
    return s;
}

SurfacePoint seen(const Scene& s, float fromY) {
    Hit h;
    h.triangle = 0, h.u = 0.25f, h.v = 0.25f, h.t = 1;  // the point (0.5, 0, 1): u = 0.25
    Ray r;
    r.origin = {0.5f, fromY, 1.0f}, r.direction = {0, fromY > 0 ? -1.0f : 1.0f, 0};
    return surfaceAt(s, h, r);
}

}  // namespace

// The displaced surface y = scale u = scale x / 2 has the normal (−scale/2, 1, 0), normalised:
// the shading normal tilts against the slope; seen from below, the bump is a dent.
TEST(Surface, ABumpMapTiltsTheShadingNormalByItsSlope) {
    const Scene s = bumpedFloor(0.5);
    const SurfacePoint above = seen(s, 1);
    EXPECT_NEAR(above.uv.x, 0.25, 1e-6);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.25, 1, 0));
    EXPECT_NEAR(above.shadingNormal.x, expected.x, 1e-4);
    EXPECT_NEAR(above.shadingNormal.y, expected.y, 1e-4);
    EXPECT_NEAR(above.shadingNormal.z, 0.0, 1e-6);
    EXPECT_EQ(above.geometricNormal, glm::dvec3(0, 1, 0));
    const SurfacePoint below = seen(s, -1);
    EXPECT_NEAR(below.shadingNormal.x, -expected.x, 1e-4);
    EXPECT_NEAR(below.shadingNormal.y, -expected.y, 1e-4);
    // No bump scale, no tilt.
    EXPECT_NEAR(seen(bumpedFloor(0.0), 1).shadingNormal.y, 1.0, 1e-12);
}
