// The OIIO manifold filters (compression round trip, recolouring, stylization) in ImageBufAlgo
// style: ROI, alpha passing through, errors on the buffer and false.
#include <appear/oiio/manifold_filters.h>

#include <cmath>

#include <gtest/gtest.h>

#include <OpenImageIO/imagebufalgo.h>

#include <appear/color/lab.h>
#include <appear/manifold/reduce.h>
#include <appear/util/rng.h>

#include "warm_ramp.h"

namespace appear::oiio {
namespace {

Manifold classManifold() {
    return test::warmRampManifold();
}

OIIO::ImageBuf classImage() {
    OIIO::ImageBuf img(OIIO::ImageSpec(32, 24, 4, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x) {
            const Rgb c = test::warmRampColour(x < 16 ? 0.2 : 0.8, 0.4 + 0.02 * y);
            const float px[4] = {float(c.r), float(c.g), float(c.b), 0.75f};
            img.setpixel(x, y, px);
        }
    return img;
}

double lightness(const OIIO::ImageBuf& b, int x, int y) {
    float p[4];
    b.getpixel(x, y, p);
    return linearRgbToLab({p[0], p[1], p[2]}).L;
}

TEST(OiioManifoldFilters, RoundTripRecolourAndStylizeKeepAlphaLightnessAndTheRoi) {
    const ChromaCoordinates coords(classManifold());
    const OIIO::ImageBuf src = classImage();
    ChromaBits many;
    many.t[0] = 16, many.residual[0] = 16, many.residual[1] = 16;
    const OIIO::ImageBuf back = chromaRoundTrip(src, coords, many);
    ASSERT_FALSE(back.has_error()) << back.geterror();
    const auto cmp = OIIO::ImageBufAlgo::compare(back, src, 1e-3f, 1e-3f);
    EXPECT_LT(cmp.maxerror, 1e-3);

    const OIIO::ImageBuf moved = recolourRegion(src, coords, 0.95);
    ASSERT_FALSE(moved.has_error()) << moved.geterror();
    float a[4], b[4];
    moved.getpixel(3, 3, a), src.getpixel(3, 3, b);
    EXPECT_FLOAT_EQ(a[3], 0.75f);
    EXPECT_NEAR(lightness(moved, 3, 3), lightness(src, 3, 3), 1e-3);
    EXPECT_GT(std::abs(a[2] - b[2]) + std::abs(a[0] - b[0]), 1e-3);  // the colour changed

    // An existing dst is written only inside the ROI.
    OIIO::ImageBuf part = src;
    ASSERT_TRUE(recolourRegion(part, src, coords, 0.95, nullptr, OIIO::ROI(0, 8, 0, 8)));
    part.getpixel(20, 20, a), src.getpixel(20, 20, b);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(a[c], b[c]);

    const OIIO::ImageBuf s1 = stylize(src, coords, 3, nullptr, 2),
                         s2 = stylize(src, coords, 3, nullptr, 2);
    ASSERT_FALSE(s1.has_error()) << s1.geterror();
    EXPECT_EQ(OIIO::ImageBufAlgo::compare(s1, s2, 0.0f, 0.0f).nfail, 0u);
}

TEST(OiioManifoldFilters, ManyOutputsMatchOneAtATimeAndStylizeLeavesTransparentPixels) {
    // The verbs' multi-output forms give what the single-output filters give, and stylization, as
    // `appear stylize`, leaves what src's alpha marks transparent as it was.
    const ChromaCoordinates coords(classManifold());
    OIIO::ImageBuf src = classImage();
    for (int y = 0; y < 24; ++y)  // the left quarter transparent
        for (int x = 0; x < 8; ++x) {
            float p[4];
            src.getpixel(x, y, p);
            p[3] = 0.0f;
            src.setpixel(x, y, p);
        }
    std::vector<OIIO::ImageBuf> many;
    std::string error;
    Suggestions region;
    ASSERT_TRUE(recolourSuggestions(many, error, src, coords, {0.1, 0.95}, nullptr, &region))
        << error;
    ASSERT_EQ(many.size(), 2u);
    EXPECT_EQ(region.regionPixels, 32 * 24);
    EXPECT_TRUE(region.images.empty());
    EXPECT_EQ(
        OIIO::ImageBufAlgo::compare(many[1], recolourRegion(src, coords, 0.95), 0.0f, 0.0f).nfail,
        0u);
    int32_t segments = 0;
    ASSERT_TRUE(stylizeVariants(many, error, src, coords, {3, 4}, nullptr, 2, &segments)) << error;
    ASSERT_EQ(many.size(), 2u);
    EXPECT_GE(segments, 1);
    EXPECT_EQ(
        OIIO::ImageBufAlgo::compare(many[0], stylize(src, coords, 3, nullptr, 2), 0.0f, 0.0f).nfail,
        0u);
    bool opaqueChanged = false;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x) {
            float a[4], b[4];
            many[0].getpixel(x, y, a), src.getpixel(x, y, b);
            if (x < 8)
                for (int c = 0; c < 4; ++c)  // untouched up to the colour round trip's rounding
                    ASSERT_NEAR(a[c], b[c], 1e-5f) << x << "," << y;
            else
                opaqueChanged |= std::abs(a[0] - b[0]) + std::abs(a[2] - b[2]) > 1e-3f;
        }
    EXPECT_TRUE(opaqueChanged);  // the opaque segments did move
    EXPECT_FALSE(stylizeVariants(
        many, error, OIIO::ImageBuf(OIIO::ImageSpec(4, 4, 1, OIIO::TypeDesc::FLOAT)), coords, {1}));
    EXPECT_TRUE(many.empty());
    EXPECT_NE(error.find("RGB is needed"), std::string::npos) << error;
}

TEST(OiioManifoldFilters, TheRoundTripWithAClassCodersCodebooksMatchesTheCoreCoder) {
    // The filter with trained codebooks gives what encodeChromaTrained + decodeChroma give, keeps
    // alpha, and refuses codebooks fitted for other bits with the error on dst.
    const ChromaCoordinates coords(classManifold());
    const OIIO::ImageBuf src = classImage();
    Image rgb(32, 24, 3);
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x) {
            float p[4];
            src.getpixel(x, y, p);
            for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = p[c];
        }
    ChromaBits bits;
    bits.t[0] = 3, bits.residual[0] = 1;
    const ConditionalCodebooks books =
        fitChromaCodebooks({rgb.view()}, {std::span<const uint8_t>{}}, coords, bits, 1);
    const OIIO::ImageBuf back = chromaRoundTrip(src, coords, bits, {}, 1, &books);
    ASSERT_FALSE(back.has_error()) << back.geterror();
    const Image expected =
        decodeChroma(encodeChromaTrained(rgb, coords, bits, books, 1), coords, 1);
    float p[4];
    back.getpixel(20, 10, p);
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(p[c], expected.at(20, 10, c)) << c;
    EXPECT_FLOAT_EQ(p[3], 0.75f);
    ChromaBits other = bits;
    other.t[0] = 4;
    OIIO::ImageBuf dst;
    EXPECT_FALSE(chromaRoundTrip(dst, src, coords, other, {}, 1, &books));
    EXPECT_NE(dst.geterror().find("codebooks do not match"), std::string::npos) << dst.geterror();
}

TEST(OiioManifoldFilters, BadBuffersFailWithTheErrorOnDst) {
    const ChromaCoordinates coords(classManifold());
    const OIIO::ImageBuf grey(OIIO::ImageSpec(8, 8, 1, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBuf dst;
    EXPECT_FALSE(recolourRegion(dst, grey, coords, 0.5));
    EXPECT_NE(dst.geterror().find("RGB is needed"), std::string::npos);
    const OIIO::ImageBuf src = classImage();
    const OIIO::ImageBuf small(OIIO::ImageSpec(4, 4, 1, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBuf d2;
    EXPECT_FALSE(stylize(d2, src, coords, 1, &small));
    EXPECT_NE(d2.geterror().find("4x4"), std::string::npos);
    ChromaBits bad;
    bad.t[0] = 0;
    OIIO::ImageBuf d3;
    EXPECT_FALSE(chromaRoundTrip(d3, src, coords, bad));
    EXPECT_NE(d3.geterror().find("t1 needs at least one bit"), std::string::npos);
}

}  // namespace
}  // namespace appear::oiio
