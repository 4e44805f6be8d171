// The OIIO white-balance filters in ImageBufAlgo style: ROI, masks as ImageBufs, errors on the
// buffer and false.
#include <appear/oiio/white_balance.h>

#include <gtest/gtest.h>

#include <OpenImageIO/imagebufalgo.h>

#include <appear/color/angular_error.h>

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

}  // namespace
}  // namespace appear::oiio
