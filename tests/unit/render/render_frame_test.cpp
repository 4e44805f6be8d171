#include <gtest/gtest.h>

#include <cmath>

#include <appear/render/direct_light.h>
#include <appear/render/render_frame.h>
#include <appear/util/error.h>

#include "furnace_scene.h"

using namespace appear;
using appear::test::furnace;
using appear::test::meanOf;

namespace {

RenderParams params(RenderMethod method, int spp, int bounces) {
    RenderParams p;
    p.method = method, p.samplesPerPixel = spp, p.bounces = bounces;
    return p;
}

}  // namespace

// In the furnace every part of the radiance is a closed form: the emission Le, the direct light
// rho Le, the indirect light Le (rho² + ... + rho^n).
TEST(RenderFrame, TheFurnaceSplitsIntoItsClosedFormParts) {
    const double rho = 0.5, Le = 0.4;
    const Scene s = furnace(rho, Le);
    const RenderResult r = renderFrame(s, s.cameras[0], params(RenderMethod::Path, 128, 4));
    const RenderLayers& l = r.layers;
    EXPECT_NEAR(meanOf(l.emitted, 0), Le, 1e-6);
    EXPECT_NEAR(meanOf(l.direct, 1), rho * Le, 0.01 * rho * Le);
    const double indirect = Le * (rho * rho + rho * rho * rho + rho * rho * rho * rho);
    EXPECT_NEAR(meanOf(l.indirectDiffuse, 2), indirect, 0.01 * indirect);
    EXPECT_EQ(meanOf(l.indirectGlossy, 0), 0.0);
    for (int y = 0; y < l.beauty.height(); ++y)
        for (int x = 0; x < l.beauty.width(); ++x) {
            const double sum = l.emitted.at(x, y, 0) + l.direct.at(x, y, 0) +
                               l.indirectDiffuse.at(x, y, 0) + l.indirectGlossy.at(x, y, 0);
            ASSERT_NEAR(l.beauty.at(x, y, 0), sum, 1e-5 * sum);
            ASSERT_EQ(l.objectId.at(x, y, 0), 0.0f);
            ASSERT_GT(l.depth.at(x, y, 0), 0.0f);
            ASSERT_NEAR(l.albedo.at(x, y, 1), rho, 1e-6);
        }
    EXPECT_EQ(r.stats.samplesPerPixel, 128);
    EXPECT_GT(r.stats.rays, uint64_t(128) * 16 * 12);
}

// The direct method at one sample per pixel is the direct-light renderer, pixel for pixel.
TEST(RenderFrame, TheDirectMethodIsTheDirectRenderer) {
    const Scene s = furnace(0.5, 0.4);
    const RayTracer tracer(s.mesh);
    DirectLightParams dp;
    dp.areaSamples = 4;
    const Image direct = renderDirect(s, tracer, s.cameras[0], dp, 1);
    RenderParams p = params(RenderMethod::Direct, 1, 1);
    p.lightSamples = 4;
    const Image beauty = renderFrame(s, s.cameras[0], p).layers.beauty;
    for (int y = 0; y < direct.height(); ++y)
        for (int x = 0; x < direct.width(); ++x)
            for (int c = 0; c < 3; ++c) ASSERT_EQ(beauty.at(x, y, c), direct.at(x, y, c));
}

// The gather reference is direct light plus its indirect bounces, from the pixel centres.
TEST(RenderFrame, TheGatherHasItsBouncesOfIndirectLight) {
    const double rho = 0.6, Le = 0.5;
    const Scene s = furnace(rho, Le);
    const RenderResult r = renderFrame(s, s.cameras[0], params(RenderMethod::Gather, 256, 1));
    EXPECT_EQ(r.plan.requestedBounces, 2);
    EXPECT_NEAR(meanOf(r.layers.beauty, 0), Le * (1 + rho + rho * rho), 0.01 * Le);
}

// The error the render reports is the error it has: against the furnace's closed form, the
// actual relative RMSE of the image lies within a third of the estimate, and both fall as
// 1 / sqrt(spp).
TEST(RenderFrame, TheEstimatedErrorIsTheActualError) {
    const double rho = 0.7, Le = 0.3;
    Scene s = furnace(rho, Le);
    s.cameras[0].width = 48, s.cameras[0].height = 36;
    const int bounces = 3;
    const RenderResult r = renderFrame(s, s.cameras[0], params(RenderMethod::Path, 64, bounces));
    const double truth = Le * (1 + rho + rho * rho + rho * rho * rho);
    double se = 0;
    const Image& b = r.layers.beauty;
    for (int y = 0; y < b.height(); ++y)
        for (int x = 0; x < b.width(); ++x) {
            // Grey: luminance is the channel value.
            const double d = b.at(x, y, 0) - truth;
            se += d * d;
        }
    const double actual = std::sqrt(se / (double(b.width()) * b.height())) / truth;
    const std::vector<ConvergencePoint>& c = r.stats.convergence;
    ASSERT_GE(c.size(), 5u);
    EXPECT_EQ(c.front().relativeError, -1.0);  // one sample has no variance
    const double estimated = c.back().relativeError;
    EXPECT_GT(estimated, 0.0);
    EXPECT_GT(actual / estimated, 0.75) << actual << " vs " << estimated;
    EXPECT_LT(actual / estimated, 1.33) << actual << " vs " << estimated;
    // spp 4 -> 64: the error falls about 4 times.
    const auto at = [&](int spp) {
        for (const ConvergencePoint& p : c)
            if (p.samplesPerPixel == spp) return p.relativeError;
        return -1.0;
    };
    EXPECT_NEAR(at(4) / at(64), 4.0, 1.2);
}

TEST(RenderFrame, ATimeBudgetStopsEarlyAndSaysSo) {
    const Scene s = furnace(0.6, 0.5);
    RenderParams p = params(RenderMethod::Path, 1 << 20, 8);
    p.timeBudgetSeconds = 0.3;
    const RenderResult r = renderFrame(s, s.cameras[0], p);
    EXPECT_TRUE(r.stats.stoppedByBudget);
    EXPECT_LT(r.stats.samplesPerPixel, 1 << 20);
    EXPECT_GT(r.stats.samplesPerPixel, 1);
}

TEST(RenderFrame, TheImageDoesNotDependOnTheThreadCount) {
    const Scene s = furnace(0.6, 0.5);
    for (RenderMethod m : {RenderMethod::Direct, RenderMethod::Path, RenderMethod::Gather}) {
        const Image one = renderFrame(s, s.cameras[0], params(m, 4, 3), {}, 1).layers.beauty;
        const Image two = renderFrame(s, s.cameras[0], params(m, 4, 3), {}, 2).layers.beauty;
        EXPECT_EQ(one.values(), two.values()) << renderMethodName(m);
    }
}

TEST(RenderFrame, BadParametersAreRefused) {
    const Scene s = furnace(0.6, 0.5);
    EXPECT_THROW(renderFrame(s, s.cameras[0], params(RenderMethod::Path, 0, 3)), InputError);
    EXPECT_THROW(renderFrame(s, s.cameras[0], params(RenderMethod::Path, 4, -1)), InputError);
    RenderParams p = params(RenderMethod::Path, 4, 3);
    p.timeBudgetSeconds = std::nan("");
    EXPECT_THROW(renderFrame(s, s.cameras[0], p), InputError);
    EXPECT_THROW(parseRenderMethod("photon"), InputError);
    EXPECT_EQ(parseRenderMethod("gather"), RenderMethod::Gather);
}
