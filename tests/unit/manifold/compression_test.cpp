#include <appear/manifold/compression.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/manifold/reduce.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

// Class colours: a warm ramp of hues with shading, and an image made of them.
Rgb classColour(double t, double shade) { return {shade * (0.6 + 0.3 * t), shade * (0.25 + 0.5 * t), shade * (0.1 + 0.1 * t)}; }

struct Fixture {
    Manifold manifold;
    Image image{64, 48, 3};
    Fixture() {
        Histogram3 h(SourceSpace::LinearRgb, 16);
        Rng rng(1);
        for (int i = 0; i < 20000; ++i) h.add(classColour(rng.uniformDouble(), 0.3 + 0.7 * rng.uniformDouble()));
        ReductionParams p;
        p.method = ReductionMethod::Som;
        manifold = reduce(compactColors(h, DensityParams{}), p, 2);
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x) {
                const Rgb c = classColour(x / 63.0, 0.35 + 0.6 * y / 47.0);
                float* px = image.data() + 3 * (size_t(y) * 64 + size_t(x));
                px[0] = float(c.r), px[1] = float(c.g), px[2] = float(c.b);
            }
    }
};

double meanDeltaE(const Image& a, const Image& b) {
    double s = 0;
    for (int64_t i = 0; i < a.pixelCount(); ++i) {
        const float* p = a.data() + 3 * i;
        const float* q = b.data() + 3 * i;
        s += deltaE2000(linearRgbToLab({p[0], p[1], p[2]}), linearRgbToLab({q[0], q[1], q[2]}));
    }
    return s / double(a.pixelCount());
}

TEST(Compression, ManyBitsReproduceTheImageAndLightnessIsKeptExactly) {
    Fixture f;
    ChromaBits bits;
    bits.t[0] = 16, bits.residual[0] = 16, bits.residual[1] = 16;
    const Image back = decodeChroma(encodeChroma(f.image, f.manifold, bits, 2), f.manifold, 2);
    EXPECT_LT(meanDeltaE(back, f.image), 0.01);
    const float* p = back.data() + 3 * 500;
    const float* q = f.image.data() + 3 * 500;
    EXPECT_NEAR(linearRgbToLab({p[0], p[1], p[2]}).L, linearRgbToLab({q[0], q[1], q[2]}).L, 1e-3);
}

TEST(Compression, HardInputsStayFiniteAndBadBitsAreRefused) {
    Fixture f;
    Image img(4, 2, 3);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float values[24] = {0, 0, 0, 1, 1, 1, nan, 0.5f, 0.5f, inf, 0, 0, 16, 16, 16, -0.2f, 0.3f, 0.1f, 0.5f, 0.2f, 0.1f, 0.01f, 0.01f, 0.01f};
    std::copy(values, values + 24, img.data());
    ChromaBits bits;
    bits.residual[0] = 4;
    const Image back = decodeChroma(encodeChroma(img, f.manifold, bits, 1), f.manifold, 1);
    for (float v : back.values()) EXPECT_TRUE(std::isfinite(v));
    const Image lab = quantizeLabChroma(img, 3, 3), rgb = quantizeSrgb(img, 3);
    for (float v : lab.values()) EXPECT_TRUE(std::isfinite(v));
    for (float v : rgb.values()) EXPECT_TRUE(std::isfinite(v));
    ChromaBits bad;
    bad.t[1] = 3;  // a curve has no t2
    EXPECT_THROW(encodeChroma(img, f.manifold, bad), InputError);
    bad = ChromaBits{};
    bad.t[0] = 17;
    EXPECT_THROW(encodeChroma(img, f.manifold, bad), InputError);
    EXPECT_THROW(quantizeSrgb(img, 0), InputError);
}

}  // namespace
}  // namespace appear
