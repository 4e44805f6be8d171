#include <appear/color/convert_image.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/color/delta_e.h>
#include <appear/color/delta_e_image.h>
#include <appear/color/lab.h>
#include <appear/color/srgb.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

Image randomImage(int w, int h, int c, float lo, float hi, uint64_t seed) {
    Image img(w, h, c);
    Rng rng(seed);
    for (float& v : img.values()) v = lo + (hi - lo) * rng.uniformFloat();
    return img;
}

TEST(BatchConversions, AgreeWithTheDoubleScalarPath) {
    // Includes out-of-gamut (negative) and HDR values.
    const Image src = randomImage(97, 31, 3, -0.2f, 8.0f, 5);
    Image lab(97, 31, 3), srgbLab(97, 31, 3), back(97, 31, 3), enc(97, 31, 3);
    linearRgbToLabImage(src, lab, 2);
    labToLinearRgbImage(lab, back, 2);
    srgbToLabImage(src, srgbLab, 2);
    srgbEncodeImage(src, enc, 2);
    for (int y = 0; y < 31; ++y)
        for (int x = 0; x < 97; ++x) {
            const float* p = src.pixel(x, y);
            const Rgb c{p[0], p[1], p[2]};
            const Lab e = linearRgbToLab(c);
            EXPECT_NEAR(lab.at(x, y, 0), e.L, 2e-4);
            EXPECT_NEAR(lab.at(x, y, 1), e.a, 2e-3);
            EXPECT_NEAR(lab.at(x, y, 2), e.b, 2e-3);
            const Lab s = srgbToLab(c);
            EXPECT_NEAR(srgbLab.at(x, y, 0), s.L, 2e-4 * std::max(1.0, std::fabs(s.L)));
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(back.at(x, y, k), p[k], 1e-5 * std::max(1.0f, std::fabs(p[k])));
                EXPECT_NEAR(enc.at(x, y, k), srgbEncode(double(p[k])),
                            1e-6 * std::max(1.0, std::fabs(srgbEncode(double(p[k])))));
            }
        }
}

TEST(BatchConversions, TableDecodeIsAccurateEverywhereInTheUnitInterval) {
    Image src(4097, 1, 3), out(4097, 1, 3);
    for (int i = 0; i <= 4096; ++i)
        for (int c = 0; c < 3; ++c) src.at(i, 0, c) = float(i) / 4096.0f + 0.0001f * float(c);
    srgbDecodeImage(src, out);
    for (int i = 0; i <= 4096; ++i)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(out.at(i, 0, c), srgbDecode(double(src.at(i, 0, c))), 2e-7);
}

TEST(BatchConversions, InPlaceAndAlphaPreserved) {
    Image img = randomImage(8, 8, 4, 0.0f, 1.0f, 6);
    const Image orig = img;
    linearRgbToLabImage(img, img);
    labToLinearRgbImage(img, img);
    for (size_t i = 0; i < img.values().size(); ++i)
        EXPECT_NEAR(img.values()[i], orig.values()[i], 1e-5);
}

TEST(BatchConversions, RejectWrongShapes) {
    Image a(4, 4, 3), b(5, 4, 3), g(4, 4, 1);
    EXPECT_THROW(linearRgbToLabImage(a, b), InputError);
    EXPECT_THROW(linearRgbToLabImage(g, a), InputError);
}

TEST(DeltaEMap, ZeroForIdenticalAndMatchesScalarOtherwise) {
    const Image a = randomImage(16, 9, 3, 0.0f, 1.0f, 7);
    const Image b = randomImage(16, 9, 3, 0.0f, 1.0f, 8);
    const Image same = deltaE2000Map(a, a);
    for (float v : same.values()) EXPECT_EQ(v, 0.0f);
    const Image map = deltaE2000Map(a, b, 2);
    ASSERT_EQ(map.channels(), 1);
    const float* p = a.pixel(3, 4);
    const float* q = b.pixel(3, 4);
    const double e =
        deltaE2000(linearRgbToLab({p[0], p[1], p[2]}), linearRgbToLab({q[0], q[1], q[2]}));
    EXPECT_NEAR(map.at(3, 4, 0), e, 1e-3);
    const DeltaEStats s = summarizeDeltaE(map);
    EXPECT_GT(s.mean, 0);
    EXPECT_LE(s.mean, s.max);
    EXPECT_LE(s.p95, s.max);
}

}  // namespace
}  // namespace appear
