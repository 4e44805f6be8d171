// The OIIO white-balance filters in ImageBufAlgo style: ROI, masks as ImageBufs, errors on the
// buffer and false.
#include <appear/oiio/white_balance.h>

#include <cmath>

#include <gtest/gtest.h>

#include <OpenImageIO/imagebufalgo.h>

#include <appear/balance/illuminant_prior.h>
#include <appear/color/angular_error.h>

#include "warm_ramp.h"

namespace appear::oiio {
namespace {

OIIO::ImageBuf castImage(const Rgb& l) {
    OIIO::ImageBuf img(OIIO::ImageSpec(32, 24, 4, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x) {
            const float g = 0.2f + 0.5f * float((x / 4 + y / 4) % 2);
            const float px[4] = {float(g * l.r), float(g * l.g), float(g * l.b), 0.75f};
            img.setpixel(x, y, px);
        }
    return img;
}

TEST(OiioWhiteBalance, EstimatesAndCorrectsKeepingAlphaAndRespectingTheRoi) {
    const Rgb l{1.3, 1.0, 0.6};
    const OIIO::ImageBuf src = castImage(l);
    IlluminantEstimate e;
    ASSERT_TRUE(estimateIlluminant(e, src, nullptr, BaselineMethod::GreyWorld));
    EXPECT_LT(angularErrorDegrees(e.illuminant, l), 0.1);
    OIIO::ImageBuf dst = whiteBalance(src, e.illuminant);
    ASSERT_FALSE(dst.has_error()) << dst.geterror();
    float px[4];
    dst.getpixel(5, 5, px);
    EXPECT_NEAR(px[0], px[1], 1e-4);
    EXPECT_NEAR(px[2], px[1], 1e-4);
    EXPECT_FLOAT_EQ(px[3], 0.75f);
    // A ROI makes dst exactly that region.
    OIIO::ImageBuf part;
    ASSERT_TRUE(whiteBalance(part, src, e.illuminant, OIIO::ROI(0, 8, 0, 4)));
    EXPECT_EQ(part.spec().width, 8);
    EXPECT_EQ(part.spec().height, 4);
}

TEST(OiioWhiteBalance, AMaskImageSelectsPixelsAndBadInputSetsAnError) {
    OIIO::ImageBuf src = castImage({1.3, 1.0, 0.6});
    // Right half recoloured by a cool cast: masked estimates see only it.
    for (int y = 0; y < 24; ++y)
        for (int x = 16; x < 32; ++x) {
            const float px[4] = {0.35f, 0.5f, 0.7f, 1.0f};
            src.setpixel(x, y, px);
        }
    OIIO::ImageBuf mask(OIIO::ImageSpec(32, 24, 1, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBufAlgo::fill(mask, {0.0f});
    OIIO::ImageBufAlgo::fill(mask, {1.0f}, OIIO::ROI(16, 32, 0, 24));
    IlluminantEstimate e;
    ASSERT_TRUE(estimateIlluminant(e, src, &mask, BaselineMethod::GreyWorld));
    EXPECT_LT(angularErrorDegrees(e.illuminant, {0.35, 0.5, 0.7}), 0.1);
    OIIO::ImageBuf small(OIIO::ImageSpec(4, 4, 1, OIIO::TypeDesc::FLOAT));
    EXPECT_FALSE(estimateIlluminant(e, src, &small, BaselineMethod::GreyWorld));
    EXPECT_TRUE(src.has_error());
    EXPECT_NE(src.geterror().find("mask"), std::string::npos);
    OIIO::ImageBuf grey(OIIO::ImageSpec(4, 4, 1, OIIO::TypeDesc::FLOAT)), out;
    EXPECT_FALSE(whiteBalance(out, grey, {1, 1, 1}));
    EXPECT_NE(out.geterror().find("RGB is needed"), std::string::npos);
}

// The class's colours under a cast, as an ImageBuf.
OIIO::ImageBuf classUnder(const Rgb& l) {
    OIIO::ImageBuf img(OIIO::ImageSpec(40, 30, 3, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            const Rgb c = test::warmRampColour(x / 39.0, 0.35 + 0.6 * y / 29.0);
            const float px[3] = {float(c.r * l.r), float(c.g * l.g), float(c.b * l.b)};
            img.setpixel(x, y, px);
        }
    return img;
}

TEST(OiioWhiteBalance, TheOnManifoldEstimateTakesThePriorAndReportsABadOne) {
    const OnManifoldClass cls(test::warmRampManifold(), OnManifoldParams{}, 2);
    const Rgb cast{1.15, 1.0, 0.8};
    const OIIO::ImageBuf src = classUnder(cast);
    OnManifoldEstimate plain, held;
    ASSERT_TRUE(estimateIlluminantOnManifold(plain, src, {{&cls, nullptr}}, {}, 2))
        << src.geterror();
    EXPECT_LT(angularErrorDegrees(plain.illuminant, cast), 3.0);
    // A dominating prior along log(b/g) = 0.1 puts the estimate there.
    IlluminantPrior line;
    line.weight = 1e6;
    line.locus = {{-0.5, 0.1}, {0.5, 0.1}};
    ASSERT_TRUE(estimateIlluminantOnManifold(held, src, {{&cls, nullptr}}, {}, 2, line))
        << src.geterror();
    EXPECT_NEAR(std::log(held.illuminant.b / held.illuminant.g), 0.1, 2e-3);
    IlluminantPrior bad;
    bad.weight = -1;
    OnManifoldEstimate e;
    EXPECT_FALSE(estimateIlluminantOnManifold(e, src, {{&cls, nullptr}}, {}, 2, bad));
    EXPECT_NE(src.geterror().find("prior"), std::string::npos) << src.geterror();
}

TEST(OiioWhiteBalance, ThePipelineFallsBackToTheBaselineWhereNoClassPixelIsUsable) {
    // What `appear wb` does, as one filter: the class answers where its pixels are (trusted
    // whatever its confidence here), and white patch takes over, saying why, where the mask leaves
    // none, or where the confidence is below the calibrated threshold.
    const OnManifoldClass cls(test::warmRampManifold(), OnManifoldParams{}, 2);
    const Rgb cast{1.15, 1.0, 0.8};
    const OIIO::ImageBuf src = classUnder(cast);
    WhiteBalanceParams params;
    params.minConfidence = 0;
    WhiteBalanceResult onClass, fellBack, doubted;
    const OIIO::ImageBuf balanced = whiteBalance(src, {{&cls, nullptr}}, params, &onClass, {}, 2);
    ASSERT_FALSE(balanced.has_error()) << balanced.geterror();
    EXPECT_EQ(onClass.method, "on-manifold");
    EXPECT_TRUE(onClass.fallbackReason.empty());
    EXPECT_LT(angularErrorDegrees(onClass.illuminant, cast), 3.0);
    float px[3];
    src.getpixel(20, 15, px);
    float out[3];
    balanced.getpixel(20, 15, out);
    const Rgb gains = correctionGains(onClass.illuminant);
    EXPECT_NEAR(out[0], px[0] * gains.r, 1e-5);
    EXPECT_NEAR(out[2], px[2] * gains.b, 1e-5);

    OIIO::ImageBuf empty(OIIO::ImageSpec(40, 30, 1, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBufAlgo::zero(empty);
    OIIO::ImageBuf dst;
    ASSERT_TRUE(whiteBalance(dst, src, {{&cls, &empty}}, params, &fellBack, {}, 2))
        << dst.geterror();
    EXPECT_EQ(fellBack.method, "white-patch");
    EXPECT_FALSE(fellBack.fallbackReason.empty());
    IlluminantEstimate patch;
    ASSERT_TRUE(estimateIlluminant(patch, src, nullptr, BaselineMethod::WhitePatch));
    EXPECT_LT(angularErrorDegrees(fellBack.illuminant, patch.illuminant), 1e-6);
    // The calibrated threshold doubts this class (a 1D ramp: casts along it cost little), and
    // says so with the confidence.
    WhiteBalanceParams calibrated;
    ASSERT_LT(onClass.confidence, calibrated.minConfidence);
    ASSERT_TRUE(whiteBalance(dst, src, {{&cls, nullptr}}, calibrated, &doubted, {}, 2));
    EXPECT_EQ(doubted.method, "white-patch");
    EXPECT_NE(doubted.fallbackReason.find("low confidence"), std::string::npos);

    // On-manifold without a class is a usage error on dst.
    OIIO::ImageBuf none;
    EXPECT_FALSE(whiteBalance(none, src, {}, params, nullptr, {}, 2));
    EXPECT_NE(none.geterror().find("needs at least one class"), std::string::npos)
        << none.geterror();
}

}  // namespace
}  // namespace appear::oiio
