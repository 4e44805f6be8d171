#include <appear/color/lut3d.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/color/srgb.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

constexpr LutInterpolation kBoth[] = {LutInterpolation::Trilinear, LutInterpolation::Tetrahedral};

TEST(Lut3D, IdentityTableReproducesInputs) {
    const Lut3D lut(17);
    Rng rng(1);
    for (auto interp : kBoth)
        for (int i = 0; i < 1000; ++i) {
            const Rgb c{rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()};
            const Rgb o = lut.apply(c, interp);
            EXPECT_NEAR(o.r, c.r, 1e-6);
            EXPECT_NEAR(o.g, c.g, 1e-6);
            EXPECT_NEAR(o.b, c.b, 1e-6);
        }
}

TEST(Lut3D, BothInterpolationsAreExactForAffineMaps) {
    auto affine = [](const Rgb& c) {
        return Rgb{0.2 + 0.5 * c.r - 0.1 * c.g, 0.3 * c.b + 0.6 * c.g, c.r + c.g + c.b};
    };
    const Lut3D lut = Lut3D::fromFunction(5, affine);
    Rng rng(2);
    for (auto interp : kBoth)
        for (int i = 0; i < 1000; ++i) {
            const Rgb c{rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()};
            const Rgb o = lut.apply(c, interp), e = affine(c);
            EXPECT_NEAR(o.r, e.r, 1e-5);
            EXPECT_NEAR(o.g, e.g, 1e-5);
            EXPECT_NEAR(o.b, e.b, 1e-5);
        }
}

TEST(Lut3D, ErrorShrinksQuadraticallyWithSizeOnASmoothCurve) {
    auto curve = [](const Rgb& c) { return srgbEncode(c); };
    Rng rng(3);
    for (auto interp : kBoth) {
        double prev = 1e9;
        for (int size : {9, 17, 33, 65}) {
            const Lut3D lut = Lut3D::fromFunction(size, curve);
            double maxErr = 0;
            for (int i = 0; i < 3000; ++i) {
                // Away from 0, where the sRGB curve's slope is unbounded.
                const Rgb c{0.1 + 0.9 * rng.uniformDouble(), 0.1 + 0.9 * rng.uniformDouble(),
                            0.1 + 0.9 * rng.uniformDouble()};
                const Rgb o = lut.apply(c, interp), e = curve(c);
                maxErr = std::max(
                    {maxErr, std::fabs(o.r - e.r), std::fabs(o.g - e.g), std::fabs(o.b - e.b)});
            }
            EXPECT_LT(maxErr, prev / 3.0) << "size " << size;  // ~4x per doubling
            prev = maxErr;
        }
        // h^2/8 * max|f''| = (1/64)^2 / 8 * 9.8 = 3.0e-4 at x = 0.1 for the sRGB curve.
        EXPECT_LT(prev, 3.5e-4);
    }
}

TEST(Lut3D, TetrahedralIsExactOnTheGreyAxisForDiagonalFunctions) {
    // A per-channel curve sampled on the grid: along r = g = b, tetrahedral uses only the
    // diagonal nodes, so grey stays grey.
    const Lut3D lut = Lut3D::fromFunction(9, [](const Rgb& c) { return srgbEncode(c); });
    for (double v = 0; v <= 1.0; v += 0.01) {
        const Rgb o = lut.apply({v, v, v}, LutInterpolation::Tetrahedral);
        EXPECT_FLOAT_EQ(float(o.r), float(o.g));
        EXPECT_FLOAT_EQ(float(o.g), float(o.b));
    }
}

TEST(Lut3D, OutOfDomainAndNaNInputsClampToFiniteOutputs) {
    const Lut3D lut = Lut3D::fromFunction(5, [](const Rgb& c) { return Rgb{c.r * 2, c.g, c.b}; });
    for (auto interp : kBoth) {
        const Rgb hi = lut.apply({16.0, -3.0, 1e30}, interp);
        EXPECT_NEAR(hi.r, 2.0, 1e-6);
        EXPECT_NEAR(hi.g, 0.0, 1e-6);
        EXPECT_NEAR(hi.b, 1.0, 1e-6);
        const Rgb n = lut.apply({NAN, INFINITY, -INFINITY}, interp);
        EXPECT_TRUE(std::isfinite(n.r) && std::isfinite(n.g) && std::isfinite(n.b));
    }
}

TEST(Lut3D, ImageApplyMatchesScalarApply) {
    const Lut3D lut = Lut3D::fromFunction(17, [](const Rgb& c) { return srgbEncode(c); });
    Image img(13, 7, 4);
    Rng rng(4);
    for (float& v : img.values()) v = rng.uniformFloat();
    const Image before = img;
    lut.apply(img, LutInterpolation::Tetrahedral, 2);
    for (int y = 0; y < 7; ++y)
        for (int x = 0; x < 13; ++x) {
            const float* p = before.pixel(x, y);
            const Rgb e = lut.apply({p[0], p[1], p[2]}, LutInterpolation::Tetrahedral);
            EXPECT_FLOAT_EQ(img.at(x, y, 0), float(e.r));
            EXPECT_FLOAT_EQ(img.at(x, y, 2), float(e.b));
            EXPECT_EQ(img.at(x, y, 3), p[3]) << "alpha untouched";
        }
}

TEST(Lut3D, RejectsBadSizes) {
    EXPECT_THROW(Lut3D(1), InputError);
    EXPECT_THROW(Lut3D(300), InputError);
    EXPECT_THROW(Lut3D(4, {0, 0, 0}, {1, 0, 1}), InputError);
}

}  // namespace
}  // namespace appear
