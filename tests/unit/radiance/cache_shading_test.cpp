#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include <glm/geometric.hpp>

#include <appear/radiance/cache_densify.h>
#include <appear/radiance/cache_shading.h>
#include <appear/radiance/cached_render.h>
#include <appear/scene/phong.h>
#include <appear/util/error.h>

#include "furnace_scene.h"
#include "measured_property.h"

using namespace appear;

namespace {

constexpr double kPi = std::numbers::pi;
using LightFn = std::function<double(const glm::dvec3& position, const glm::dvec3& direction)>;

// Caches on a k x k grid of spacing h in the plane z = 0, facing +z with the frame (x, y, z),
// holding L(cache position, direction) and seeing a plane at height `ceiling` (distance).
RadianceCaches planeCaches(int w, int k, double h, const LightFn& L, double ceiling = 1.0,
                           const LightFn& distance = {}) {
    const ParaboloidGrid grid = paraboloidGrid(w);
    RadianceCaches c;
    c.width = w;
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
            CachePoint p;
            p.position = {(i - (k - 1) / 2.0) * h, (j - (k - 1) / 2.0) * h, 0};
            c.points.push_back(p);
            c.tangents.push_back({1, 0, 0}), c.bitangents.push_back({0, 1, 0});
            for (size_t t = 0; t < c.texelsPerCache(); ++t) {
                const glm::dvec3& d = grid.directions[t];
                for (int ch = 0; ch < 3; ++ch) c.radiance.push_back(float(L(p.position, d)));
                c.distance.push_back(
                    float(distance ? distance(p.position, d) : ceiling / std::max(d.z, 1e-3)));
            }
        }
    return c;
}

// A G-buffer of n samples in a row on the plane z = 0 from x0 to x1 (y = 0), normal +z, of one
// Phong lobe.
GBuffer rowOfSamples(int n, double x0, double x1, const PhongLobe& lobe) {
    GBuffer gb;
    gb.width = n, gb.height = 1;
    for (int i = 0; i < n; ++i) {
        const double x = n > 1 ? x0 + (x1 - x0) * i / (n - 1) : x0;
        gb.position.push_back({float(x), 0, 0});
        gb.normal.push_back({0, 0, 1});
        gb.kd.push_back(lobe.kd), gb.ks.push_back(lobe.ks), gb.g.push_back(float(lobe.g));
        gb.depth.push_back(1), gb.object.push_back(0), gb.material.push_back(0);
        gb.triangle.push_back(0);
    }
    return gb;
}

struct Shaded {
    IndirectLight light;
    CacheShadingStats stats;
};

Shaded shade(CacheMethod m, const RadianceCaches& c, const GBuffer& gb, const glm::dvec3& eye,
             CacheShadingParams p = {}, int shOrder = 8) {
    const ParaboloidGrid grid = paraboloidGrid(c.width);
    const PreconvolvedCaches pc = preconvolve(c, grid);
    const ShCaches sh = projectCaches(c, grid, shOrder);
    Shaded s;
    s.light = shadeFromCaches(gb, eye, m, {&c, &pc, &sh}, p, 1, &s.stats);
    return s;
}

// The furnace tests' caches: 256 of 16², 4 light samples at each pixel and each texel's hit.
CachedRenderParams furnaceParams() {
    CachedRenderParams p;
    p.direct.samplesPerPixel = 16, p.direct.lightSamples = 4;
    p.placement.count = 256;
    p.fill.width = 16, p.fill.lightSamples = 4;
    return p;
}

bool finiteAndNonNegative(const IndirectLight& l) {
    for (const auto* v : {&l.diffuse, &l.glossy})
        for (const Rgb& c : *v)
            for (double x : {c.r, c.g, c.b})
                if (!std::isfinite(x) || x < 0) return false;
    return true;
}

}  // namespace

TEST(CacheShading, ConstantLightGivesTheClosedFormsOfTheSplit) {
    // L = 1 everywhere above: D = π, S(ωr, g) = 2π / (g + 1) (the lobe whole above the horizon
    // for a view near the normal), so diffuse = kd and glossy = ks (g + 2) / (g + 1) ⟨n, ωo⟩.
    const RadianceCaches c = planeCaches(32, 5, 0.5, [](auto&, auto&) { return 1.0; });
    const PhongLobe lobe{{0.5, 0.5, 0.5}, {0.3, 0.3, 0.3}, 40};
    const GBuffer gb = rowOfSamples(9, -0.8, 0.8, lobe);
    const glm::dvec3 eye(0.2, -0.3, 4);
    CacheShadingParams p;
    p.alpha = 1.2;
    for (CacheMethod m :
         {CacheMethod::Preconvolved, CacheMethod::Irradiance, CacheMethod::SphericalHarmonics}) {
        const Shaded s = shade(m, c, gb, eye, p, 12);
        for (size_t i = 0; i < gb.position.size(); ++i) {
            const glm::dvec3 wo = glm::normalize(eye - glm::dvec3(gb.position[i]));
            // SH of order 12 projected from 32² texel centres: 2.5% at g = 40 (the quadrature's
            // spurious high bands, which the lobe's weights pass).
            const double tol = m == CacheMethod::SphericalHarmonics ? 0.035 : 1e-3;
            EXPECT_NEAR(s.light.diffuse[i].g, 0.5, 0.5 * tol) << cacheMethodName(m);
            const double glossy = m == CacheMethod::Irradiance ? 0.0 : 0.3 * 42.0 / 41.0 * wo.z;
            EXPECT_NEAR(s.light.glossy[i].g, glossy, 0.3 * tol) << cacheMethodName(m);
        }
        EXPECT_EQ(s.stats.uncachedSamples, 0u);
        EXPECT_EQ(s.stats.shadedSamples, 9u);
    }
}

TEST(CacheShading, ASampleOnACacheAloneInReachGetsThatCachesLight) {
    // Light growing along x between the caches: the sample exactly on the middle cache with α
    // below the spacing reads that cache alone.
    const RadianceCaches c =
        planeCaches(16, 3, 1.0, [](const glm::dvec3& x, auto&) { return 1.0 + x.x; });
    const GBuffer gb = rowOfSamples(1, 1.0, 1.0, {{1, 1, 1}, {0, 0, 0}, 1});
    CacheShadingParams p;
    p.alpha = 0.9;
    const Shaded s = shade(CacheMethod::Preconvolved, c, gb, {1, 0, 3}, p);
    EXPECT_NEAR(s.light.diffuse[0].r, 2.0, 2e-3);
    EXPECT_EQ(s.stats.cacheEvaluations, 1u);
}

TEST(CacheShading, APixelOutOfReachWidensItsSearchThenFallsBackToNoIndirectLight) {
    const RadianceCaches c = planeCaches(16, 3, 0.5, [](auto&, auto&) { return 1.0; });
    // One sample 2 units off the caches, one 40 units off, and one whose normal faces away.
    GBuffer gb = rowOfSamples(3, 0, 0, {{0.5, 0.5, 0.5}, {0.2, 0.2, 0.2}, 1e4});
    gb.position[0] = {2.5, 0, 0}, gb.position[1] = {40, 0, 0}, gb.normal[2] = {0, 0, -1};
    CacheShadingParams p;
    p.alpha = 1.0, p.widenings = 2;  // searches at 1, 2 and 4
    for (CacheMethod m :
         {CacheMethod::Preconvolved, CacheMethod::Irradiance, CacheMethod::SphericalHarmonics}) {
        const Shaded s = shade(m, c, gb, {0, 0, 5}, p);
        EXPECT_EQ(s.stats.widenedSamples, 1u);
        EXPECT_EQ(s.stats.uncachedSamples, 2u);
        EXPECT_NEAR(s.light.diffuse[0].r, 0.5, 0.02);
        EXPECT_EQ(s.light.diffuse[1].r, 0.0);
        EXPECT_EQ(s.light.diffuse[2].r, 0.0);
        EXPECT_TRUE(finiteAndNonNegative(s.light));
    }
}

TEST(CacheShading, DegenerateNormalsAndPointsAtTheEyeGiveFiniteZeros) {
    const RadianceCaches c = planeCaches(8, 2, 0.5, [](auto&, auto&) { return 1.0; });
    GBuffer gb = rowOfSamples(3, 0, 0, {{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 100});
    gb.normal[0] = {0, 0, 0};
    gb.normal[1] = {std::nanf(""), 0, 1};
    const glm::dvec3 eye(0, 0, 0);  // sample 2 sits at the eye
    const Shaded s = shade(CacheMethod::Preconvolved, c, gb, eye);
    EXPECT_TRUE(finiteAndNonNegative(s.light));
    EXPECT_EQ(s.stats.uncachedSamples, 3u);
}

TEST(CacheShading, RecursiveLookupsFindWhatThePixelsReflectedRaySees) {
    // The caches (spacing 2) see a ceiling at height 1 that is bright for x > 0.5 only. A near
    // mirror at x = 0.8 looking straight up sees bright; the cache at x = 0 looks straight up
    // at dark, so without recursion the pixel is dark, and one step (a parallel plane) is exact.
    const LightFn ceiling = [](const glm::dvec3& x, const glm::dvec3& d) {
        const double hx = x.x + d.x / std::max(d.z, 1e-3);
        return hx > 0.5 ? 1.0 : 0.0;
    };
    const RadianceCaches c = planeCaches(64, 3, 2.0, ceiling, 1.0);
    const GBuffer gb = rowOfSamples(1, 0.8, 0.8, {{0, 0, 0}, {1, 1, 1}, 5000});
    CacheShadingParams p;
    p.alpha = 1.0;  // the middle cache only
    const glm::dvec3 eye(0.8, 0, 3);
    p.recursionSteps = 0;
    const double flat = shade(CacheMethod::Preconvolved, c, gb, eye, p).light.glossy[0].r;
    p.recursionSteps = 1;
    const double one = shade(CacheMethod::Preconvolved, c, gb, eye, p).light.glossy[0].r;
    p.recursionSteps = 3;
    const double three = shade(CacheMethod::Preconvolved, c, gb, eye, p).light.glossy[0].r;
    const double bright = 5002.0 / 5001.0;  // ks (g + 2) / (g + 1) cos θo · 1
    EXPECT_LT(flat, 0.05 * bright);
    EXPECT_NEAR(one, bright, 0.05 * bright);
    EXPECT_NEAR(three, bright, 0.05 * bright);
}

TEST(CacheShading, RecursionConvergesOnATiltedCeilingAndItsSecantStepsHelp) {
    // A ceiling z = 1 + 0.5 x whose radiance is the x of the point seen: a near mirror at
    // x = 0.8 looking straight up sees 0.8; the cache at x = 0 looking up sees 0.
    const auto hitX = [](const glm::dvec3& x, const glm::dvec3& d) {
        const double s = (1 + 0.5 * x.x - x.z) / std::max(d.z - 0.5 * d.x, 1e-3);
        return x.x + s * d.x;
    };
    const auto hitDistance = [](const glm::dvec3& x, const glm::dvec3& d) {
        return (1 + 0.5 * x.x - x.z) / std::max(d.z - 0.5 * d.x, 1e-3);
    };
    const RadianceCaches c = planeCaches(64, 3, 2.0, hitX, 1.0, hitDistance);
    const GBuffer gb = rowOfSamples(1, 0.8, 0.8, {{0, 0, 0}, {1, 1, 1}, 5000});
    CacheShadingParams p;
    p.alpha = 1.0;  // the middle cache only
    const glm::dvec3 eye(0.8, 0, 3);
    std::vector<double> error;
    for (int k = 0; k <= 4; ++k) {
        p.recursionSteps = k;
        const double seen =
            shade(CacheMethod::Preconvolved, c, gb, eye, p).light.glossy[0].r / (5002.0 / 5001.0);
        error.push_back(std::abs(seen - 0.8));
        recordMeasured(("tilted_ceiling_error_steps" + std::to_string(k)).c_str(), error.back());
    }
    // No recursion: the cache's own view (0.8 off). The first fixed-point step overshoots on a
    // tilted surface (measured 0.54 off), the second lands closer (0.17); the secant steps then
    // converge (0.042, 0.0046).
    EXPECT_GT(error[0], 0.7);
    EXPECT_LT(error[1], error[0]);
    EXPECT_LT(error[2], 0.3 * error[0]);
    EXPECT_LT(error[3], 0.1);
    EXPECT_LT(error[4], 0.02);
}

TEST(CacheShading, SphericalHarmonicsRingOnHighContrastLightWhileThePreconvolutionStaysPositive) {
    // A caustic-like spot: radiance 1000 within 3 degrees of one direction, 0 elsewhere. The SH
    // truncation rings to negative values in the dark; PRC's means of positive texels cannot.
    const glm::dvec3 spot = glm::normalize(glm::dvec3(0.3, 0.1, 0.9));
    const RadianceCaches c = planeCaches(64, 3, 0.5, [&](auto&, const glm::dvec3& d) {
        return glm::dot(d, spot) > std::cos(3 * kPi / 180) ? 1000.0 : 0.0;
    });
    const GBuffer gb = rowOfSamples(41, -0.5, 0.5, {{0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}, 30});
    CacheShadingParams p;
    p.alpha = 0.8;
    const Shaded rc = shade(CacheMethod::SphericalHarmonics, c, gb, {-2, 1, 2}, p, 6);
    const Shaded prc = shade(CacheMethod::Preconvolved, c, gb, {-2, 1, 2}, p);
    EXPECT_GT(rc.stats.negativeClamped, 0u);
    EXPECT_EQ(prc.stats.negativeClamped, 0u);
    EXPECT_TRUE(finiteAndNonNegative(rc.light));
    EXPECT_TRUE(finiteAndNonNegative(prc.light));
    recordMeasured("rc_order6_negative_channels_of_123", double(rc.stats.negativeClamped));
}

TEST(CacheShading, BadParametersAndMissingDataAreRefused) {
    const RadianceCaches c = planeCaches(8, 2, 0.5, [](auto&, auto&) { return 1.0; });
    const GBuffer gb = rowOfSamples(2, 0, 0.1, {{0.5, 0.5, 0.5}, {0, 0, 0}, 1});
    CacheShadingParams p;
    p.alpha = 0;
    EXPECT_THROW(shade(CacheMethod::Preconvolved, c, gb, {0, 0, 1}, p), InputError);
    p = {}, p.betaDegrees = 0;
    EXPECT_THROW(shade(CacheMethod::Preconvolved, c, gb, {0, 0, 1}, p), InputError);
    p = {};
    EXPECT_THROW(
        shadeFromCaches(gb, {0, 0, 1}, CacheMethod::Preconvolved, {&c, nullptr, nullptr}, p),
        InputError);
    EXPECT_THROW(
        shadeFromCaches(gb, {0, 0, 1}, CacheMethod::SphericalHarmonics, {&c, nullptr, nullptr}, p),
        InputError);
    EXPECT_THROW(parseCacheMethod("photon"), InputError);
    EXPECT_EQ(parseCacheMethod("rc"), CacheMethod::SphericalHarmonics);
}

TEST(CachedRender, TheFurnaceGetsItsOneBounceClosedFormByEveryMethod) {
    // Inside the diffuse furnace (a sphere, albedo ρ, emission Le), emission, direct light and one
    // bounce from the caches sum to Le (1 + ρ + ρ²) everywhere.
    const double rho = 0.5, Le = 1.0;
    const Scene s = test::furnaceSphere(rho, Le);
    CachedRenderParams p = furnaceParams();
    p.shOrder = 8;
    for (CacheMethod m :
         {CacheMethod::Preconvolved, CacheMethod::Irradiance, CacheMethod::SphericalHarmonics}) {
        p.method = m;
        const CachedRenderResult r = renderWithCaches(s, s.cameras[0], p, {}, 2);
        const double indirect = test::meanOf(r.render.layers.indirectDiffuse, 1);
        const double beauty = test::meanOf(r.render.layers.beauty, 1);
        EXPECT_NEAR(indirect, rho * rho * Le, 0.02 * rho * rho * Le) << cacheMethodName(m);
        EXPECT_NEAR(beauty, Le * (1 + rho + rho * rho), 0.01 * Le * (1 + rho + rho * rho))
            << cacheMethodName(m);
        EXPECT_EQ(r.caches.cacheCount, 256u);
        EXPECT_EQ(r.caches.shading.uncachedSamples, 0u) << cacheMethodName(m);
        recordMeasured(("furnace_indirect_" + cacheMethodName(m)).c_str(), indirect);
    }
}

TEST(CachedRender, FurtherBouncesIterateOverTheCachesToTheFurnacesClosedForm) {
    // Three bounces through the caches: indirect light Le (ρ² + ρ³ + ρ⁴), each bounce timed.
    const double rho = 0.5, Le = 1.0;
    const Scene s = test::furnaceSphere(rho, Le);
    CachedRenderParams p = furnaceParams();
    p.bounces = 3;
    const double expected = Le * (rho * rho + rho * rho * rho + rho * rho * rho * rho);
    for (CacheMethod m :
         {CacheMethod::Preconvolved, CacheMethod::Irradiance, CacheMethod::SphericalHarmonics}) {
        p.method = m;
        const CachedRenderResult r = renderWithCaches(s, s.cameras[0], p, {}, 2);
        const double indirect = test::meanOf(r.render.layers.indirectDiffuse, 1);
        EXPECT_NEAR(indirect, expected, 0.03 * expected) << cacheMethodName(m);
        EXPECT_EQ(r.caches.bounces, 3);
        EXPECT_EQ(r.caches.bounceSeconds.size(), 2u);
        recordMeasured(("furnace_three_bounces_" + cacheMethodName(m)).c_str(), indirect);
    }
}

TEST(CachedRender, ThePlansSkipsChangeNothingBeyondTolerance) {
    // A dark furnace (ρ = 0.02): the plan keeps one cached bounce of three asked; what the two
    // it drops carry is ρ of the first, far below the tolerance.
    const Scene dark = test::furnaceSphere(0.02, 1.0);
    CachedRenderParams p;
    p.direct.samplesPerPixel = 4, p.direct.lightSamples = 4;
    p.placement.count = 256, p.fill.width = 16;
    p.bounces = 3;
    const CachedRenderResult planned = renderWithCaches(dark, dark.cameras[0], p, {}, 2);
    p.direct.ignorePlan = true;
    const CachedRenderResult forced = renderWithCaches(dark, dark.cameras[0], p, {}, 2);
    EXPECT_EQ(planned.caches.bounces, 1);
    EXPECT_EQ(forced.caches.bounces, 3);
    const double a = test::meanOf(planned.render.layers.beauty, 1);
    const double b = test::meanOf(forced.render.layers.beauty, 1);
    EXPECT_NEAR(a, b, 1e-3 * b);

    // A diffuse scene builds no specular chain, and its image is the same to the bit.
    const Scene white = test::furnaceSphere(0.5, 1.0);
    p = {};
    p.direct.samplesPerPixel = 2, p.placement.count = 256, p.fill.width = 16;
    const CachedRenderResult lean = renderWithCaches(white, white.cameras[0], p, {}, 2);
    p.direct.ignorePlan = true;
    const CachedRenderResult full = renderWithCaches(white, white.cameras[0], p, {}, 2);
    EXPECT_LT(lean.caches.convolvedBytes, full.caches.convolvedBytes);
    const Image &x = lean.render.layers.beauty, &y = full.render.layers.beauty;
    for (int j = 0; j < x.height(); ++j)
        for (int i = 0; i < x.width(); ++i) ASSERT_EQ(x.at(i, j, 1), y.at(i, j, 1));
}

TEST(CachedRender, TheMapResolutionFollowsTheSharpestLobe) {
    Scene s = test::furnaceSphere(0.4, 1.0);
    CachedRenderParams p;
    p.direct.samplesPerPixel = 1, p.placement.count = 64;
    EXPECT_EQ(renderWithCaches(s, s.cameras[0], p, {}, 2).caches.width, 32);
    s.materials[0].ks = {0.3, 0.3, 0.3}, s.materials[0].g = 300;  // beyond 32²'s g ≤ 128
    EXPECT_EQ(renderWithCaches(s, s.cameras[0], p, {}, 2).caches.width, 64);
    p.fill.width = 16;  // a width asked for is kept
    EXPECT_EQ(renderWithCaches(s, s.cameras[0], p, {}, 2).caches.width, 16);
}

TEST(CacheShading, GrazingViewsNearMirrorsAndACacheOnAHighlightStayFiniteAndNonNegative) {
    // One texel of each cache a million times brighter than the rest (a cache on a highlight),
    // viewed from nearly along the surface, at exponents up to 10^4, by every method.
    const RadianceCaches c = planeCaches(32, 4, 0.5, [](auto&, const glm::dvec3& d) {
        return d.x > 0.6 && d.x < 0.65 && d.z > 0.7 ? 1e6 : 0.1;
    });
    const ParaboloidGrid grid = paraboloidGrid(32);
    const PreconvolvedCaches pc = preconvolve(c, grid);
    const ShCaches sh = projectCaches(c, grid, 15);
    for (double g : {0.0, 1.0, 100.0, 1e4}) {
        const GBuffer gb = rowOfSamples(9, -0.7, 0.7, {{0.3, 0.3, 0.3}, {0.6, 0.6, 0.6}, g});
        for (const glm::dvec3 eye :
             {glm::dvec3(0.1, 0.2, 3), glm::dvec3(50, 0, 1e-3), glm::dvec3(-50, 3, 1e-6)}) {
            for (CacheMethod m : {CacheMethod::Preconvolved, CacheMethod::Irradiance,
                                  CacheMethod::SphericalHarmonics}) {
                CacheShadingParams p;
                p.alpha = 0.8;
                p.recursionSteps = m == CacheMethod::Preconvolved ? 2 : 0;
                Shaded s;
                s.light = shadeFromCaches(gb, eye, m, {&c, &pc, &sh}, p, 1, &s.stats);
                ASSERT_TRUE(finiteAndNonNegative(s.light)) << cacheMethodName(m) << " g " << g;
                // A mean of the caches' radiance is at most the brightest texel: the glossy part
                // is at most ks (g + 2) / (g + 1) ⟨n, ωo⟩ 10^6, which vanishes at grazing (SH's
                // ringing may overshoot: prc and ic only).
                if (m == CacheMethod::SphericalHarmonics) continue;
                for (size_t i = 0; i < gb.position.size(); ++i) {
                    const double cosO = glm::normalize(eye - glm::dvec3(gb.position[i])).z;
                    ASSERT_LE(s.light.glossy[i].r, 0.6 * (g + 2) / (g + 1) * cosO * 1e6 * 1.001)
                        << cacheMethodName(m) << " g " << g;
                }
            }
        }
    }
}

TEST(CacheDensify, AddsCachesWhereTheViewTurnsSpacedAndOnTheSideTheyFace) {
    // The furnace cube from inside: its edges turn the normal by 90 degrees, its faces not at all.
    const Scene s = test::furnace(0.5, 1.0);
    Camera camera = s.cameras[0];
    camera.width = 64, camera.height = 48;
    const RayTracer tracer(s.mesh);
    const GBuffer gb = renderGBuffer(s, tracer, camera);
    CachePlacementParams pp;
    pp.count = 64;
    const CachePlacement base = placeCaches(s, pp);
    CacheDensifyParams dp;
    dp.extra = 40;
    const std::vector<CachePoint> added = densifyCaches(s, {gb}, base, dp);
    ASSERT_GT(added.size(), 5u);
    ASSERT_LE(added.size(), 40u);
    for (size_t i = 0; i < added.size(); ++i) {
        const CachePoint& c = added[i];
        // On an edge of the cube: two coordinates near ±1 (within a few pixels' footprint).
        int near = 0;
        for (int a = 0; a < 3; ++a) near += std::abs(std::abs(c.position[a]) - 1) < 0.15;
        EXPECT_GE(near, 2) << c.position.x << " " << c.position.y << " " << c.position.z;
        // Facing into the cube (the faces are wound inwards) and spaced from every other cache.
        EXPECT_LT(glm::dot(c.normal, c.position), 0);
        for (const CachePoint& b : base.points)
            EXPECT_GE(glm::length(b.position - c.position), dp.spacing * base.radius);
        for (size_t j = 0; j < i; ++j)
            EXPECT_GE(glm::length(added[j].position - c.position), dp.spacing * base.radius);
    }
    const std::vector<CachePoint> again = densifyCaches(s, {gb}, base, dp);
    ASSERT_EQ(again.size(), added.size());
    for (size_t i = 0; i < added.size(); ++i) EXPECT_EQ(again[i].position, added[i].position);
    dp.extra = 0;
    EXPECT_TRUE(densifyCaches(s, {gb}, base, dp).empty());
    dp.angleDegrees = 95;
    EXPECT_THROW(densifyCaches(s, {gb}, base, dp), InputError);
}
