#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "measured_property.h"

#include <appear/color/lab.h>
#include <appear/color/srgb.h>
#include <appear/color/xyz.h>

namespace appear {
namespace {

TEST(Srgb, PiecewiseCurveAtKnownPoints) {
    EXPECT_DOUBLE_EQ(srgbDecode(0.0), 0.0);
    EXPECT_DOUBLE_EQ(srgbDecode(1.0), 1.0);
    EXPECT_NEAR(srgbDecode(0.5), 0.214041140482232, 1e-12);
    EXPECT_NEAR(srgbDecode(0.04045), 0.04045 / 12.92, 1e-15);  // the linear toe
    EXPECT_NEAR(srgbEncode(0.0031308), 0.0031308 * 12.92, 1e-15);
    EXPECT_NEAR(srgbEncode(0.18), 0.461356129, 1e-9);  // mid grey
}

TEST(Srgb, IsOddSymmetricAndContinuesAboveOne) {
    EXPECT_DOUBLE_EQ(srgbDecode(-0.5), -srgbDecode(0.5));
    EXPECT_GT(srgbDecode(2.0), 1.0);
    EXPECT_NEAR(srgbEncode(srgbDecode(2.0)), 2.0, 1e-12);
}

TEST(Conversions, KnownValues) {
    const Xyz w = whiteD65();
    // IEC 61966-2-1 specifies D65 as the chromaticity (0.3127, 0.3290).
    EXPECT_NEAR(w.x, 0.3127 / 0.3290, 1e-15);
    EXPECT_NEAR(w.z, (1 - 0.3127 - 0.3290) / 0.3290, 1e-15);
    // Linear sRGB red, green, blue in XYZ (IEC 61966-2-1 matrix, to its 4 decimals).
    const Xyz red = linearRgbToXyz({1, 0, 0});
    EXPECT_NEAR(red.x, 0.4124, 1e-4);
    EXPECT_NEAR(red.y, 0.2126, 1e-4);
    EXPECT_NEAR(red.z, 0.0193, 1e-4);
    const Lab white = linearRgbToLab({1, 1, 1});
    EXPECT_NEAR(white.L, 100.0, 1e-9);
    EXPECT_NEAR(white.a, 0.0, 1e-9);
    EXPECT_NEAR(white.b, 0.0, 1e-9);
    // sRGB (255, 0, 0) -> Lab (53.2408, 80.0925, 67.2032), the widely published value, which
    // uses the ASTM E308 D65 (0.95047, 1, 1.08883); the IEC chromaticity moves it by < 0.05.
    const Lab r = srgbToLab({1, 0, 0});
    EXPECT_NEAR(r.L, 53.2408, 5e-3);
    EXPECT_NEAR(r.a, 80.0925, 5e-2);
    EXPECT_NEAR(r.b, 67.2032, 5e-2);
    // Mid grey: sRGB 0.5 encoded is L* 53.389 with a = b = 0.
    const Lab g = srgbToLab({0.5, 0.5, 0.5});
    EXPECT_NEAR(g.L, 53.3890, 1e-3);
    EXPECT_NEAR(g.a, 0.0, 1e-9);
}

TEST(Conversions, LChRoundTripAndHueRange) {
    const Lab c{40, -20, -30};
    const LCh l = labToLch(c);
    EXPECT_GE(l.h, 0.0);
    EXPECT_LT(l.h, 360.0);
    const Lab back = lchToLab(l);
    EXPECT_NEAR(back.a, c.a, 1e-12);
    EXPECT_NEAR(back.b, c.b, 1e-12);
    EXPECT_EQ(labToLch({50, 0, 0}).h, 0.0);
}

// Relative-or-absolute closeness: |a - b| <= tol * max(1, |b|); the largest relative error seen
// is kept in `worst` (the report shows it).
void expectClose(double a, double b, double tol, const char* what, double input,
                 double* worst = nullptr) {
    const double relative = std::fabs(a - b) / std::max(1.0, std::fabs(b));
    EXPECT_LE(relative, tol) << what << " at " << input;
    if (worst) *worst = std::max(*worst, relative);
}

TEST(Conversions, RoundTripsToOneInAMillionOverADenseGridIncludingOutOfGamutAndHdr) {
    // A dense grid over [-0.5, 16] per channel: negative (out of gamut) and HDR values included.
    int tested = 0;
    double worst = 0;
    for (double r = -0.5; r <= 16.0; r += 0.37)
        for (double g = -0.5; g <= 16.0; g += 0.41)
            for (double b = -0.5; b <= 16.0; b += 0.43) {
                const Rgb c{r, g, b};
                const Rgb viaXyz = xyzToLinearRgb(linearRgbToXyz(c));
                const Rgb viaLab = labToLinearRgb(linearRgbToLab(c));
                const Rgb viaSrgb = srgbDecode(srgbEncode(c));
                const Rgb labFromSrgb = labToSrgb(srgbToLab(c));
                for (auto [x, y] : {std::pair{viaXyz.r, r},
                                    {viaXyz.g, g},
                                    {viaXyz.b, b},
                                    {viaLab.r, r},
                                    {viaLab.g, g},
                                    {viaLab.b, b},
                                    {viaSrgb.r, r},
                                    {viaSrgb.g, g},
                                    {viaSrgb.b, b},
                                    {labFromSrgb.r, r},
                                    {labFromSrgb.g, g},
                                    {labFromSrgb.b, b}}) {
                    expectClose(x, y, 1e-6, "round trip", r, &worst);
                }
                ++tested;
            }
    EXPECT_GT(tested, 50000);
    // And in Lab: Lab -> RGB -> Lab.
    for (double L = -5; L <= 400; L += 3.1)
        for (double a = -200; a <= 200; a += 7.3)
            for (double b = -200; b <= 200; b += 7.9) {
                const Lab back = linearRgbToLab(labToLinearRgb({L, a, b}));
                expectClose(back.L, L, 1e-6, "Lab L", L, &worst);
                expectClose(back.a, a, 1e-6, "Lab a", a, &worst);
                expectClose(back.b, b, 1e-6, "Lab b", b, &worst);
            }
    RecordProperty("rgb_colours", tested);
    recordMeasured("max_rel_error", worst);
}

TEST(Conversions, NearTheBreakPointsTheRoundTripIsContinuous) {
    for (double v = 0.0030; v < 0.0033; v += 1e-7)
        expectClose(srgbDecode(srgbEncode(v)), v, 1e-9, "sRGB break", v);
    // Around the Lab break Y/Yn = 216/24389.
    for (double y = 0.0088; y < 0.0090; y += 1e-7) {
        const Xyz c{y, y, y};
        const Xyz back = labToXyz(xyzToLab(c, {1, 1, 1}), {1, 1, 1});
        expectClose(back.y, y, 1e-9, "Lab break", y);
    }
}

}  // namespace
}  // namespace appear
