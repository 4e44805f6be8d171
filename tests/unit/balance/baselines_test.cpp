#include <appear/balance/baselines.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <appear/color/angular_error.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

// An achromatic textured scene (random greys, smooth blobs and edges) lit by `l`.
Image greyScene(const Rgb& l, int w = 96, int h = 64, uint64_t seed = 1) {
    Image img(w, h, 3);
    Rng rng(seed);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double g =
                0.05 + 0.6 * ((x / 8 + y / 8) % 2 ? 0.8 : 0.3) + 0.05 * rng.uniformDouble();
            float* p = img.data() + 3 * (size_t(y) * size_t(w) + size_t(x));
            p[0] = float(g * l.r), p[1] = float(g * l.g), p[2] = float(g * l.b);
        }
    return img;
}

const Rgb kWarm{1.3, 1.0, 0.55};

TEST(Baselines, EveryMethodRecoversTheIlluminantOfAGreyScene) {
    const Image img = greyScene(kWarm);
    for (int m = 0; m < 6; ++m) {
        const IlluminantEstimate e = estimateBaseline(img, {}, BaselineMethod(m));
        EXPECT_FALSE(e.fallback) << toString(BaselineMethod(m));
        EXPECT_LT(angularErrorDegrees(e.illuminant, kWarm), 0.5) << toString(BaselineMethod(m));
        EXPECT_NEAR(0.2126 * e.illuminant.r + 0.7152 * e.illuminant.g + 0.0722 * e.illuminant.b,
                    1.0, 1e-9);
    }
}

TEST(Baselines, ShadesOfGreyWithPOneIsGreyWorldAndLargePApproachesWhitePatch) {
    Image img = greyScene({1, 1, 1});
    Rng rng(4);
    for (size_t i = 0; i < img.values().size(); ++i)
        img.values()[i] *= float(0.5 + rng.uniformDouble());
    BaselineParams p1;
    p1.minkowski = 1;
    const Rgb sog1 = estimateBaseline(img, {}, BaselineMethod::ShadesOfGrey, p1).illuminant;
    const Rgb gw = estimateBaseline(img, {}, BaselineMethod::GreyWorld).illuminant;
    EXPECT_NEAR(sog1.r, gw.r, 1e-6);
    EXPECT_NEAR(sog1.b, gw.b, 1e-6);
    BaselineParams p20;
    p20.minkowski = 20;
    const Rgb sog20 = estimateBaseline(img, {}, BaselineMethod::ShadesOfGrey, p20).illuminant;
    const Rgb wp = estimateBaseline(img, {}, BaselineMethod::WhitePatch).illuminant;
    EXPECT_LT(angularErrorDegrees(sog20, wp), angularErrorDegrees(gw, wp));
}

TEST(Baselines, TheMaskSelectsThePixels) {
    // Left half lit warm, right half cool: the mask decides which one is measured.
    Image img = greyScene(kWarm);
    const Image cool = greyScene({0.7, 1.0, 1.4});
    std::vector<uint8_t> right(size_t(img.width() * img.height()), 0);
    for (int y = 0; y < img.height(); ++y)
        for (int x = img.width() / 2; x < img.width(); ++x) {
            const size_t i = size_t(y) * size_t(img.width()) + size_t(x);
            for (int k = 0; k < 3; ++k)
                img.values()[3 * i + size_t(k)] = cool.values()[3 * i + size_t(k)];
            right[i] = 1;
        }
    const Rgb e = estimateBaseline(img, right, BaselineMethod::GreyWorld).illuminant;
    EXPECT_LT(angularErrorDegrees(e, {0.7, 1.0, 1.4}), 0.5);
}

TEST(Baselines, HardInputsFallBackToWhiteWithTheReason) {
    const Image img = greyScene(kWarm);
    const std::vector<uint8_t> none(size_t(img.width() * img.height()), 0);
    Image saturated(8, 8, 3, 1.0f), black(8, 8, 3, 0.0f),
        nan(8, 8, 3, std::numeric_limits<float>::quiet_NaN());
    Image flat(8, 8, 3, 0.4f);
    for (int m = 0; m < 6; ++m) {
        const BaselineMethod method = BaselineMethod(m);
        for (const IlluminantEstimate& e :
             {estimateBaseline(img, none, method), estimateBaseline(saturated, {}, method),
              estimateBaseline(black, {}, method), estimateBaseline(nan, {}, method)}) {
            EXPECT_TRUE(e.fallback) << toString(method);
            EXPECT_EQ(e.usedPixels, 0);
            EXPECT_DOUBLE_EQ(e.illuminant.r, 1.0);
        }
        // A flat grey image: white (grey world) or no edges (grey edge: fallback).
        const IlluminantEstimate f = estimateBaseline(flat, {}, method);
        EXPECT_LT(angularErrorDegrees(f.illuminant, {1, 1, 1}), 1e-6) << toString(method);
    }
    EXPECT_THROW(estimateBaseline(img, std::vector<uint8_t>(3, 1), BaselineMethod::GreyWorld),
                 InputError);
    EXPECT_THROW(parseBaselineMethod("gray-world"), InputError);
}

TEST(Baselines, AZeroChannelIlluminantIsNormalisedToAFiniteCorrection) {
    const Rgb l = normaliseIlluminant({1.0, 0.0, 0.5});
    EXPECT_GT(l.g, 0);
    Image img(2, 2, 3, 0.5f);
    correctIlluminant(img, {1.0, 0.0, 0.5});
    for (float v : img.values()) EXPECT_TRUE(std::isfinite(v));
    const Rgb w = normaliseIlluminant({std::numeric_limits<double>::quiet_NaN(), -1, 0});
    EXPECT_DOUBLE_EQ(w.r, 1.0);
}

TEST(Baselines, CorrectingByTheEstimateMakesTheGreySceneGrey) {
    Image img = greyScene(kWarm);
    const Rgb e = estimateBaseline(img, {}, BaselineMethod::GreyWorld).illuminant;
    correctIlluminant(img, e);
    const float* p = img.data() + 3 * 100;
    EXPECT_NEAR(p[0], p[1], 1e-3);
    EXPECT_NEAR(p[2], p[1], 1e-3);
}

}  // namespace
}  // namespace appear
