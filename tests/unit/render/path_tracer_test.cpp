#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <appear/render/camera_rays.h>
#include <appear/render/path_tracer.h>
#include <appear/util/error.h>

#include "floor_scene.h"
#include "furnace_scene.h"

using namespace appear;
using appear::test::furnace;
using appear::test::meanOf;

namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

TEST(PathTracer, TheFurnaceGivesTheGeometricSeriesForEveryBounceCount) {
    const double rho = 0.6, Le = 0.5;
    const Scene s = furnace(rho, Le);
    const RayTracer tracer(s.mesh);
    PathTracerParams p;
    p.samplesPerPixel = 256;
    p.rouletteDepth = 0;  // exact bounce counts
    for (int n : {0, 1, 3}) {
        p.maxBounces = n;
        const double expected = Le * (1 - std::pow(rho, n + 1)) / (1 - rho);
        EXPECT_NEAR(meanOf(renderPath(s, tracer, s.cameras[0], p, 2), 1), expected, 0.01 * expected)
            << n << " bounces";
    }
    // Unbounded with Russian roulette: the limit Le / (1 − rho), within 1%.
    p.maxBounces = 1024;
    p.rouletteDepth = 3;
    EXPECT_NEAR(meanOf(renderPath(s, tracer, s.cameras[0], p, 2), 0), Le / (1 - rho),
                0.01 * Le / (1 - rho));
}

TEST(PathTracer, AGlossyFurnaceConservesEnergyToo) {
    // kd + ks = rho split between a diffuse and a sharp lobe: the same series, as the BRDF's
    // normalisation promises at every exponent (the lobe is cut at grazing, so slightly less).
    Scene s = furnace(0.3, 0.5);
    s.materials[0].ks = {0.3, 0.3, 0.3};
    s.materials[0].g = 200;
    const RayTracer tracer(s.mesh);
    PathTracerParams p;
    p.samplesPerPixel = 256;
    p.maxBounces = 1;
    p.rouletteDepth = 0;
    const double expected = 0.5 * (1 + 0.6);
    const double got = meanOf(renderPath(s, tracer, s.cameras[0], p, 2), 2);
    EXPECT_LT(got, expected * 1.01);
    EXPECT_GT(got, expected * 0.95);
}

TEST(PathTracer, DeterministicFiniteAndValidated) {
    const Scene s = furnace(0.5, 1.0);
    const RayTracer tracer(s.mesh);
    PathTracerParams p;
    p.samplesPerPixel = 4;
    const Image one = renderPath(s, tracer, s.cameras[0], p, 1);
    EXPECT_EQ(one.values(), renderPath(s, tracer, s.cameras[0], p, 2).values());
    for (float v : one.values()) ASSERT_TRUE(std::isfinite(v));
    // Albedo 1 with no roulette and many bounces: large but finite (a hard case for energy).
    Scene white = furnace(1.0, 1.0);
    const RayTracer t2(white.mesh);
    p.maxBounces = 64;
    p.rouletteDepth = 0;
    const Image w = renderPath(white, t2, white.cameras[0], p, 2);
    EXPECT_NEAR(meanOf(w, 0), 65.0, 0.5);  // radiance 1 seen directly and after 1 to 64 reflections
    p.samplesPerPixel = 0;
    EXPECT_THROW(renderPath(s, tracer, s.cameras[0], p), InputError);
    p.samplesPerPixel = 1, p.maxBounces = -1;
    EXPECT_THROW(renderPath(s, tracer, s.cameras[0], p), InputError);
}

TEST(PathTracer, APointLightOverADiffusePlaneIsItsClosedForm) {
    // A 200 x 200 plane at y = 0 (kd 0.4), a point light of 50 W/sr at height 3: radiance
    // kd / π I cos θ / r² wherever the eye looks (the plane sees nothing else to reflect).
    Scene s = test::diffuseFloor(100, 0.4);
    s.pointLights = {{"bulb", {0.5, 3, -0.5}, {50, 50, 50}}};
    s.validate();
    const RayTracer tracer(s.mesh);
    const LightSet lights = collectLights(s);
    PathTracerParams p;
    p.maxBounces = 8;
    Rng rng(4);
    for (const auto& [x, z] : {std::pair{0.0, 0.0}, {2.0, 1.0}, {-4.0, 3.0}}) {
        const Ray down{{float(x), 5, float(z)}, {0, -1, 0}};
        const double dx = 0.5 - x, dz = -0.5 - z, r2 = dx * dx + 9 + dz * dz;
        const double expected = 0.4 / kPi * 50 * (3 / std::sqrt(r2)) / r2;
        double sum = 0;
        for (int i = 0; i < 64; ++i) sum += tracePath(s, tracer, lights, down, p, rng).g;
        EXPECT_NEAR(sum / 64, expected, 0.01 * expected) << x << "," << z;
    }
}
