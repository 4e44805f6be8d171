#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <appear/render/effect_plan.h>
#include <appear/render/render_frame.h>
#include <appear/util/error.h>

#include "furnace_scene.h"

using namespace appear;
using appear::test::furnace;

namespace {

const EffectDecision& decision(const EffectPlan& p, const std::string& effect) {
    const auto it = std::find_if(p.decisions.begin(), p.decisions.end(),
                                 [&](const EffectDecision& d) { return d.effect == effect; });
    if (it == p.decisions.end()) throw std::runtime_error("no decision " + effect);
    return *it;
}

}  // namespace

TEST(EffectPlan, ADiffuseSceneHasNoGlossAndKeepsItsBounces) {
    const EffectPlan p = planEffects(furnace(0.8, 1.0), 8);
    EXPECT_FALSE(p.glossy);
    EXPECT_FALSE(decision(p, "glossy reflection").on);
    EXPECT_TRUE(p.areaLights);
    EXPECT_FALSE(p.pointLights || p.environment || p.caustics || p.textures || p.bumps);
    EXPECT_DOUBLE_EQ(p.brightestAlbedo, 0.8);
    EXPECT_EQ(p.bounces, 8);  // 0.8^8 = 0.17: light is left
    EXPECT_NE(decision(p, "bounces").reason.find("all 8"), std::string::npos);
}

// The gloss policy of the header: a 32² map resolves g up to 128; sharper lobes are flagged, and
// near mirrors with light make caustics. Materials no triangle uses do not count.
TEST(EffectPlan, GlossBeyondTheMapsAndMirrorsAreNamed) {
    Scene s = furnace(0.3, 1.0);
    s.materials[0].ks = {0.5, 0.5, 0.5}, s.materials[0].g = 500;
    EffectPlan p = planEffects(s, 8);
    EXPECT_TRUE(p.glossy);
    EXPECT_DOUBLE_EQ(p.mapExponentLimit, 128.0);
    EXPECT_TRUE(p.sharperThanMaps);
    EXPECT_FALSE(p.caustics);
    s.materials[0].g = 5000;
    EXPECT_TRUE(planEffects(s, 8).caustics);
    Material unused;
    unused.name = "unused";
    unused.kd = {1, 1, 1};
    s.materials[0].g = 50;
    s.materials.push_back(unused);
    p = planEffects(s, 8);
    EXPECT_FALSE(p.sharperThanMaps);
    EXPECT_DOUBLE_EQ(p.brightestAlbedo, 0.8);  // 0.3 + 0.5, not the unused material's 1
    EffectPlanParams wide;
    wide.mapResolution = 64;
    EXPECT_DOUBLE_EQ(planEffects(s, 8, wide).mapExponentLimit, 512.0);
}

// The skip test for bounces: with albedo 0.1 the plan keeps 3 reflections (0.1^4 < 1e-3). Forcing
// all 8 back on (the same paths, one sample per pixel, so the capped image is each path's first
// terms) adds light only, and less than the plan's tolerance: bounceThreshold x the emitted
// radiance.
TEST(EffectPlan, ForcingTheSkippedBouncesChangesLessThanTheThreshold) {
    const double rho = 0.1, Le = 2.0;
    Scene s = furnace(rho, Le);
    // Enough pixels that Russian roulette (survival 0.1³ at the third bounce) lets some through.
    s.cameras[0].width = 256, s.cameras[0].height = 192;
    RenderParams p;
    p.method = RenderMethod::Path, p.samplesPerPixel = 1, p.bounces = 8;
    const RenderResult planned = renderFrame(s, s.cameras[0], p);
    EXPECT_EQ(planned.plan.bounces, 3);
    p.ignorePlan = true;
    const RenderResult forced = renderFrame(s, s.cameras[0], p);
    double added = 0;
    const Image& a = planned.layers.beauty;
    const Image& b = forced.layers.beauty;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const double d = b.at(x, y, 0) - a.at(x, y, 0);
            ASSERT_GE(d, -1e-6) << "forcing bounces on removed light at " << x << ", " << y;
            added += d;
        }
    added /= double(a.width()) * a.height();
    EXPECT_GT(added, 0.0);
    EXPECT_LT(added, p.plan.bounceThreshold * Le);
    // And what it would be in expectation: Le (rho^4 + ... + rho^8).
    EXPECT_LT(added, 3 * Le * std::pow(rho, 4) / (1 - rho));
}

TEST(EffectPlan, AScenePlanNeedsSaneParameters) {
    EffectPlanParams bad;
    bad.bounceThreshold = 0;
    EXPECT_THROW(planEffects(furnace(0.5, 1), 4, bad), InputError);
    bad.bounceThreshold = 1e-3, bad.mapResolution = 1;
    EXPECT_THROW(planEffects(furnace(0.5, 1), 4, bad), InputError);
}
