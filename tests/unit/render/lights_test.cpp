#include <gtest/gtest.h>

#include <cmath>

#include <appear/render/lights.h>

using namespace appear;

namespace {

// An 8 x 4 latitude-longitude map whose value encodes its texel: red = column, green = row.
EnvironmentLight indexedSky() {
    EnvironmentLight e;
    e.name = "sky";
    e.radiance = Image(8, 4, 3, 0.0f);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x)
            e.radiance.at(x, y, 0) = float(x), e.radiance.at(x, y, 1) = float(y);
    return e;
}

}  // namespace

TEST(Environment, TheMapsLayoutAndRotation) {
    EnvironmentLight e = indexedSky();
    // Straight up: the top row (row 0, clamped to its centre); straight down: the bottom row.
    EXPECT_NEAR(environmentRadiance(e, {0, 1, 0}).g, 0.0, 1e-6);
    EXPECT_NEAR(environmentRadiance(e, {0, -1, 0}).g, 3.0, 1e-6);
    // On the horizon towards −z: the centre (u = 0.5, between columns 3 and 4), row 1.5.
    const Rgb front = environmentRadiance(e, {0, 0, -1});
    EXPECT_NEAR(front.r, 3.5, 1e-6);
    EXPECT_NEAR(front.g, 1.5, 1e-6);
    // Towards +x: u = 0.75 (between columns 5 and 6); towards −x: u = 0.25.
    EXPECT_NEAR(environmentRadiance(e, {1, 0, 0}).r, 5.5, 1e-6);
    EXPECT_NEAR(environmentRadiance(e, {-1, 0, 0}).r, 1.5, 1e-6);
    // Turned by +90° about +y (right-handed): the texel seen towards −z is now seen towards
    // −x, and towards −z one sees what was towards +x.
    e.rotationDegrees = 90;
    EXPECT_NEAR(environmentRadiance(e, {-1, 0, 0}).r, 3.5, 1e-6);
    EXPECT_NEAR(environmentRadiance(e, {0, 0, -1}).r, 5.5, 1e-6);
    e.scale = 2;
    EXPECT_NEAR(environmentRadiance(e, {-1, 0, 0}).r, 7.0, 1e-6);
    EXPECT_TRUE(std::isfinite(environmentRadiance(e, {0, 0, 0}).r));  // a zero direction: finite
}

TEST(Lights, SamplingByPowerAndTheAreaPdf) {
    Scene s;
    s.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 1}, {0, 2, 1}};
    s.mesh.triangles = {{0, 1, 2}, {3, 4, 5}};  // areas 0.5 and 2
    s.mesh.objectIds = {0, 0}, s.mesh.materialIds = {0, 1};
    s.objects = {{"lamps"}};
    Material a, b;
    a.name = "dim", a.emission = {1, 1, 1};
    b.name = "bright", b.emission = {1, 1, 1};
    s.materials = {a, b};
    const LightSet lights = collectLights(s);
    ASSERT_EQ(lights.triangles.size(), 2u);
    EXPECT_EQ(emitterIndex(lights, 1), 1);
    // Power 0.5 against 2: chosen 20% and 80% of the time; area pdf 0.2 / 0.5 = 0.8 / 2 = 0.4.
    EXPECT_NEAR(lights.cumulativePower[0], 0.2, 1e-12);
    EXPECT_NEAR(lightAreaPdf(lights, 0), 0.4, 1e-12);
    EXPECT_NEAR(lightAreaPdf(lights, 1), 0.4, 1e-12);
    EXPECT_EQ(sampleLightPoint(lights, 0.1, 0.5).index, 0u);
    EXPECT_EQ(sampleLightPoint(lights, 0.5, 0.5).index, 1u);
    const LightPoint p = sampleLightPoint(lights, 0.6, 0.3);
    EXPECT_NEAR(p.position.z, 1.0, 1e-12);  // on the second triangle's plane
    EXPECT_GE(p.position.x + p.position.y, 0.0);
    EXPECT_LE(p.position.x + p.position.y, 2.0 + 1e-12);
}
