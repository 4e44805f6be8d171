#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include <appear/render/camera_rays.h>
#include <appear/render/gbuffer.h>
#include <appear/util/error.h>

using namespace appear;

namespace {

// A 2 x 2 square at z = 0 (centred on the origin, normals +z, a red material with a gloss), a
// camera on the +z axis at distance 4 looking at it.
Scene square(int width, int height, double fov) {
    Scene s;
    s.mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    s.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    s.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.mesh.objectIds = {0, 0};
    s.mesh.materialIds = {0, 0};
    s.objects = {{"square"}};
    Material m;
    m.name = "red";
    m.kd = {0.6, 0.1, 0.1}, m.ks = {0.2, 0.2, 0.2}, m.g = 50;
    s.materials = {m};
    Camera c;
    c.eye = {0, 0, 4}, c.target = {0, 0, 0}, c.up = {0, 1, 0};
    c.verticalFovDegrees = fov, c.width = width, c.height = height;
    s.cameras = {c};
    s.validate();
    return s;
}

}  // namespace

TEST(CameraRays, TheFrameAndTheFieldOfView) {
    Camera c;
    c.eye = {1, 2, 3}, c.target = {1, 2, -7}, c.up = {0, 1, 0};
    c.verticalFovDegrees = 60, c.width = 200, c.height = 100;
    const CameraFrame f = cameraFrame(c);
    EXPECT_NEAR(glm::length(glm::cross(f.right, f.up) + f.forward), 0.0, 1e-12);
    const Ray centre = primaryRay(f, 100, 50);
    EXPECT_NEAR(centre.direction.z, -1.0f, 1e-6f);
    // The top edge's centre is half the vertical field of view above the axis, the right
    // edge's centre atan(aspect tan(fov / 2)) to the right; image y grows downwards.
    const Ray top = primaryRay(f, 100, 0);
    EXPECT_NEAR(std::atan2(top.direction.y, -top.direction.z), 30 * std::numbers::pi / 180, 1e-6);
    const Ray right = primaryRay(f, 200, 50);
    EXPECT_NEAR(std::atan2(right.direction.x, -right.direction.z),
                std::atan(2 * std::tan(30 * std::numbers::pi / 180)), 1e-6);
    EXPECT_EQ(glm::vec3(centre.origin), glm::vec3(1, 2, 3));
}

TEST(GBuffer, CoverageDepthNormalsAndMaterialOfASquare) {
    // At distance 4 with a 53.13° field of view the image spans tan(26.57°) 4 = 2 either side:
    // the 2 x 2 square covers the middle half of each axis, a quarter of the pixels.
    const double fov = 2 * std::atan(0.5) * 180 / std::numbers::pi;
    const Scene s = square(64, 64, fov);
    const RayTracer tracer(s.mesh);
    const GBuffer gb = renderGBuffer(s, tracer, s.cameras[0], {}, 2);
    ASSERT_EQ(gb.width, 64);
    int covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) covered += gb.covered(x, y);
    EXPECT_EQ(covered, 32 * 32);
    EXPECT_FALSE(gb.covered(0, 0));
    EXPECT_TRUE(std::isinf(gb.depth[gb.index(0, 0)]));
    const size_t c = gb.index(32, 32);
    // Pixel (32, 32)'s centre is half a pixel (2 / 32 units at the square) off the axis in x
    // and y: the depth is 4 / cos of that angle.
    const double off = std::hypot(0.5, 0.5) * (2.0 / 32) / 4;
    EXPECT_NEAR(gb.depth[c], 4 * std::sqrt(1 + off * off), 1e-5);
    EXPECT_NEAR(gb.position[c].z, 0.0f, 1e-6f);
    EXPECT_EQ(gb.normal[c], glm::vec3(0, 0, 1));
    EXPECT_EQ(gb.object[c], 0);
    EXPECT_EQ(gb.kd[c].r, 0.6);
    EXPECT_EQ(gb.g[c], 50.0f);
    // 2 x 2 supersampling: four samples per pixel, the same coverage share.
    GBufferParams p;
    p.supersampling = 2;
    const GBuffer fine = renderGBuffer(s, tracer, s.cameras[0], p, 2);
    ASSERT_EQ(fine.width, 128);
    int fineCovered = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) fineCovered += fine.covered(x, y);
    EXPECT_EQ(fineCovered, 64 * 64);
    p.supersampling = 3;
    EXPECT_THROW(renderGBuffer(s, tracer, s.cameras[0], p), InputError);
    EXPECT_EQ(gbufferImage(gb, "object").at(32, 32, 0), 1.0f);
    EXPECT_THROW(gbufferImage(gb, "albedo"), InputError);
}

TEST(GBuffer, SeenFromBehindTheNormalsTurnToTheEyeAndOddSizesAreCovered) {
    Scene s = square(37, 23, 60);
    s.cameras[0].eye = {0, 0, -4};  // behind the square: its normals face away
    const RayTracer tracer(s.mesh);
    const GBuffer gb = renderGBuffer(s, tracer, s.cameras[0], {}, 1);
    const size_t c = gb.index(18, 11);
    ASSERT_TRUE(gb.covered(18, 11));
    EXPECT_EQ(gb.normal[c], glm::vec3(0, 0, -1));
    // Every sample written, the last partial blocks included: the corners are background.
    EXPECT_FALSE(gb.covered(36, 22));
    EXPECT_FALSE(gb.covered(0, 22));
}
