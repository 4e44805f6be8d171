#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include <appear/radiance/cache_fill.h>
#include <appear/util/error.h>

#include "floor_scene.h"
#include "furnace_scene.h"

using namespace appear;

namespace {

CachePoint at(const glm::dvec3& position, const glm::dvec3& normal) {
    CachePoint p;
    p.position = position, p.normal = glm::normalize(normal);
    return p;
}

// A diffuse floor y = 0 (20 x 20, albedo kd), wound to face +y.
Scene floorScene(double kd) {
    Scene s = test::diffuseFloor(10, kd);
    s.validate();
    return s;
}

}  // namespace

// Inside the furnace every direction sees a wall sending Le + rho Le (its emission and the
// direct light of the other walls): one bounce of the closed form. The direct light near the
// cube's edges is heavy-tailed (1/r² to the adjacent wall), so the mean needs many samples.
TEST(CacheFill, TheFurnaceSeesEmissionAndOneBounceEverywhere) {
    const double rho = 0.5, Le = 0.4;
    const Scene s = test::furnace(rho, Le);
    const RayTracer tracer(s.mesh);
    const LightSet lights = collectLights(s);
    const std::vector<CachePoint> points = {
        at({0, -1, 0}, {0, 1, 0}), at({0.3, 0.2, 1}, {0, 0, -1}), at({-1, 0.5, -0.5}, {1, 0, 0})};
    CacheFillParams p;
    p.width = 32, p.lightSamples = 16;
    const ParaboloidGrid grid = paraboloidGrid(p.width);
    CacheFillStats stats;
    const RadianceCaches c = fillCaches(s, tracer, lights, points, grid, p, 0, {}, &stats);
    ASSERT_EQ(c.count(), 3u);
    double sum = 0, n = 0;
    for (size_t i = 0; i < c.count(); ++i)
        for (size_t t = 0; t < c.texelsPerCache(); ++t) {
            const float* L = c.radianceOf(i) + 3 * t;
            ASSERT_TRUE(std::isfinite(L[0]) && L[0] >= 0);
            ASSERT_TRUE(std::isfinite(c.distance[i * c.texelsPerCache() + t]));  // closed
            if (grid.inside(int(t))) sum += L[1], ++n;
        }
    EXPECT_NEAR(sum / n, Le * (1 + rho), 0.01 * Le * (1 + rho));
    EXPECT_GT(stats.rays, uint64_t(n));  // texel rays and their shadow rays
}

// A cache above a floor lit by a point light: each texel sees the floor's kd/π I cos θ / r² at
// the point its ray hits, exactly (no sampling), and its distance.
TEST(CacheFill, APointLitFloorIsItsClosedFormInEveryTexel) {
    Scene s = floorScene(0.6);
    s.pointLights = {{"lamp", {0.5, 3, -0.25}, {20, 20, 20}}};
    const RayTracer tracer(s.mesh);
    const LightSet lights = collectLights(s);
    const glm::dvec3 o(0.1, 1, 0.2);
    CacheFillParams p;
    p.width = 16;
    const ParaboloidGrid grid = paraboloidGrid(p.width);
    const RadianceCaches c =
        fillCaches(s, tracer, lights, {at(o, {0, -1, 0})}, grid, p);  // looking down
    int checked = 0;
    for (size_t t = 0; t < c.texelsPerCache(); ++t) {
        if (!grid.inside(int(t))) continue;
        const glm::dvec3 local = grid.directions[t];
        const glm::dvec3 dir =
            local.x * c.tangents[0] + local.y * c.bitangents[0] + local.z * c.points[0].normal;
        const float L = c.radianceOf(0)[3 * t];
        if (dir.y > -1e-3) {  // along the floor: it may see nothing
            continue;
        }
        const double tHit = -o.y / dir.y;
        // Where the cache's (single-precision) ray hit: grazing ones land a little off the exact
        // line, which changes their light by up to 5e-4.
        const glm::dvec3 hit = o + double(c.distance[t]) * dir;
        if (std::abs(hit.x) > 9.9 || std::abs(hit.z) > 9.9) continue;
        const glm::dvec3 toLight = s.pointLights[0].position - hit;
        const double r2 = glm::dot(toLight, toLight);
        const double expected = 0.6 / std::numbers::pi * 20 * (toLight.y / std::sqrt(r2)) / r2;
        ASSERT_NEAR(L, expected, 1e-4 * expected + 1e-7) << "texel " << t;
        ASSERT_NEAR(c.distance[t], tHit, 1e-3 * tHit) << "texel " << t;
        ++checked;
    }
    EXPECT_GT(checked, 150);
}

// A cache on a floor under a uniform sky sees the sky in every texel: its irradiance with the
// exact texel solid angles is π L.
TEST(CacheFill, AFloorUnderAUniformSkySeesItEverywhere) {
    Scene s = floorScene(0.5);
    EnvironmentLight e;
    e.name = "uniform", e.radiance = Image(32, 16, 3, 1.0f), e.scale = 0.8;
    s.environment = e;
    const RayTracer tracer(s.mesh);
    const LightSet lights = collectLights(s);
    CacheFillParams p;
    p.width = 32;
    const ParaboloidGrid grid = paraboloidGrid(p.width);
    const RadianceCaches c = fillCaches(s, tracer, lights, {at({0, 0, 0}, {0, 1, 0})}, grid, p);
    double irradiance = 0;
    for (size_t t = 0; t < c.texelsPerCache(); ++t) {
        ASSERT_NEAR(c.radianceOf(0)[3 * t + 2], 0.8, 1e-6) << t;
        ASSERT_TRUE(std::isinf(c.distance[t]));
        irradiance += c.radianceOf(0)[3 * t] * grid.directions[t].z * grid.solidAngles[t];
    }
    EXPECT_NEAR(irradiance, std::numbers::pi * 0.8, 1e-3 * std::numbers::pi * 0.8);
    EXPECT_EQ(c.bytes(), (32u * 32u * 4u) * sizeof(float));
}

TEST(CacheFill, TheThreadCountChangesNothingAndBadParametersAreRefused) {
    const Scene s = test::furnace(0.5, 0.4);
    const RayTracer tracer(s.mesh);
    const LightSet lights = collectLights(s);
    std::vector<CachePoint> points;
    for (int k = 0; k < 8; ++k) points.push_back(at({-0.9 + 0.2 * k, -1, 0}, {0, 1, 0}));
    CacheFillParams p;
    p.width = 8;
    const ParaboloidGrid grid = paraboloidGrid(8);
    const RadianceCaches one = fillCaches(s, tracer, lights, points, grid, p, 1);
    const RadianceCaches two = fillCaches(s, tracer, lights, points, grid, p, 2);
    EXPECT_EQ(one.radiance, two.radiance);
    p.width = 2;
    EXPECT_THROW(fillCaches(s, tracer, lights, points, grid, p), InputError);
    p.width = 16;  // not the grid's
    EXPECT_THROW(fillCaches(s, tracer, lights, points, grid, p), InputError);
}
