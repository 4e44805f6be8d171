#include <appear/manifold/compression.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/manifold/reduce.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

#include "warm_ramp.h"

namespace appear {
namespace {

using test::warmRampColour;

// The warm class's manifold and an image made of its colours.
struct Fixture {
    Manifold manifold = test::warmRampManifold();
    Image image{64, 48, 3};
    Fixture() {
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x) {
                const Rgb c = warmRampColour(x / 63.0, 0.35 + 0.6 * y / 47.0);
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

double lightnessAt(const Image& img, int64_t i) {
    const float* p = img.data() + 3 * i;
    return linearRgbToLab({p[0], p[1], p[2]}).L;
}

TEST(Compression, ManyBitsReproduceTheImageAndLightnessIsKeptExactly) {
    Fixture f;
    ChromaBits bits;
    bits.t[0] = 16, bits.residual[0] = 16, bits.residual[1] = 16;
    const ChromaCoordinates coords(f.manifold);
    const Image back = decodeChroma(encodeChroma(f.image, coords, bits, {}, 2), coords, 2);
    EXPECT_LT(meanDeltaE(back, f.image), 0.01);
    const float* p = back.data() + 3 * 500;
    const float* q = f.image.data() + 3 * 500;
    EXPECT_NEAR(linearRgbToLab({p[0], p[1], p[2]}).L, linearRgbToLab({q[0], q[1], q[2]}).L, 1e-3);
}

TEST(ChromaCoordinates, TheTableAndRefinementFindTheNearestPointAndTheFrameRebuildsTheColour) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    // Brute force over a dense resampling of the same polyline.
    std::vector<RelativeChroma> dense;
    for (int k = 0; k <= 20000; ++k) {
        const double t[2] = {-0.2 + 1.4 * k / 20000.0, 0};
        dense.push_back(coords.at(t));
    }
    Rng rng(3);
    int agree = 0;
    for (int i = 0; i < 2000; ++i) {
        const RelativeChroma q{rng.uniformDouble() * 1.6 - 0.3, rng.uniformDouble() * 1.6 - 0.3};
        double t[2];
        coords.nearest(q, t);
        const RelativeChroma on = coords.at(t);
        double best = 1e300;
        for (const RelativeChroma& d : dense)
            best = std::min(best, std::hypot(d.a - q.a, d.b - q.b));
        const double got = std::hypot(on.a - q.a, on.b - q.b);
        if (got <= best + 1e-3) ++agree;
        // Residual in the frame at t, and back: exact whatever t is.
        RelativeChroma e0, e1;
        coords.frame(t, e0, e1);
        EXPECT_NEAR(e0.a * e0.a + e0.b * e0.b, 1.0, 1e-12);
        EXPECT_NEAR(e0.a * e1.a + e0.b * e1.b, 0.0, 1e-12);
        const double r0 = (q.a - on.a) * e0.a + (q.b - on.b) * e0.b,
                     r1 = (q.a - on.a) * e1.a + (q.b - on.b) * e1.b;
        EXPECT_NEAR(on.a + r0 * e0.a + r1 * e1.a, q.a, 1e-12);
        EXPECT_NEAR(on.b + r0 * e0.b + r1 * e1.b, q.b, 1e-12);
    }
    // The documented exception is the medial axis of a fold, where a local nearest point is kept.
    EXPECT_GE(agree, 1960) << "table + refinement found the global nearest point for " << agree
                           << " of 2000";
}

TEST(Compression, NoResidualBitsPutEveryColourOnTheManifoldAtItsLightness) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    ChromaBits bits;
    bits.t[0] = 8, bits.residual[0] = 0;
    const ChromaCodes codes = encodeChroma(f.image, coords, bits, {}, 2);
    EXPECT_TRUE(codes.codes[kCodeResidual0].empty());
    const Image back = decodeChroma(codes, coords, 2);
    for (int64_t i = 0; i < back.pixelCount(); i += 97) {
        const float* p = back.data() + 3 * i;
        const RelativeChroma got = relativeChroma(linearRgbToLab({p[0], p[1], p[2]}));
        const double t[2] = {
            codes.ranges.lo[kCodeT1] + (codes.ranges.hi[kCodeT1] - codes.ranges.lo[kCodeT1]) *
                                           codes.codes[kCodeT1][size_t(i)] / 255.0,
            0};
        const RelativeChroma on = coords.at(t);
        EXPECT_NEAR(got.a, on.a, 1e-3) << i;
        EXPECT_NEAR(got.b, on.b, 1e-3) << i;
    }
}

TEST(Compression, OnClassContentFewManifoldBitsBeatCielabAtTheSameBits) {
    // The image's colours are the class's (a ramp of hues under shading), so their relative
    // chroma lies on the manifold: 6 bits along it do better than 3 + 3 bits of a and b over
    // the image's own ranges.
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    ChromaBits bits;
    bits.t[0] = 6, bits.residual[0] = 0;
    const double manifold =
        meanDeltaE(decodeChroma(encodeChroma(f.image, coords, bits, {}, 2), coords, 2), f.image);
    const double lab = meanDeltaE(quantizeLabChroma(f.image, 0, 3, 3, {}, 2), f.image);
    EXPECT_LT(manifold, lab) << "manifold " << manifold << " vs CIELAB " << lab;
}

TEST(Compression, ClassRangesNeedNoSideInformationAndClampWhatLiesOutside) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    ChromaBits bits;
    bits.lightness = 8, bits.t[0] = 6, bits.residual[0] = 3;
    const ChromaRanges ranges =
        fitChromaRanges({f.image.view()}, {std::span<const uint8_t>{}}, coords, bits, 2);
    const ChromaCodes own = encodeChroma(f.image, coords, bits, {}, 2);
    const ChromaCodes fixed = encodeChroma(f.image, coords, bits, {}, 2, &ranges);
    // Fitted on the image alone, the class ranges are the image's own.
    for (int k = 0; k < kChromaCoordinates; ++k)
        if (bits.of(k) > 0) {
            EXPECT_NEAR(fixed.ranges.lo[k], own.ranges.lo[k], 1e-9) << k;
        }
    EXPECT_EQ(fixed.codes[kCodeT1], own.codes[kCodeT1]);
    // A green the class never had is clamped to the ranges, finite and no error thrown.
    Image green(2, 1, 3);
    green.at(0, 0, 1) = 0.5f, green.at(1, 0, 0) = 0.4f, green.at(1, 0, 1) = 0.3f,
                   green.at(1, 0, 2) = 0.1f;
    const Image back = decodeChroma(encodeChroma(green, coords, bits, {}, 1, &ranges), coords, 1);
    for (float v : back.values()) EXPECT_TRUE(std::isfinite(v));
    ChromaRanges empty;
    EXPECT_THROW(encodeChroma(green, coords, bits, {}, 1, &empty), InputError);
    // The CIELAB baseline with the ICC encoding's range and with a class range.
    const LabRanges icc = labEncodingRanges(),
                    fitted = fitLabRanges({f.image.view()}, {std::span<const uint8_t>{}});
    const double atIcc = meanDeltaE(quantizeLabChroma(f.image, 0, 4, 4, {}, 1, &icc), f.image);
    const double atClass = meanDeltaE(quantizeLabChroma(f.image, 0, 4, 4, {}, 1, &fitted), f.image);
    EXPECT_LT(atClass, atIcc);
}

// The class's colours with noise in chroma: a ramp of hues under shading, each pixel's RGB
// jittered by up to +-jitter of itself.
Image noisyClassImage(int w, int h, uint64_t seed, double jitter) {
    Image img(w, h, 3);
    Rng rng(seed);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Rgb c = warmRampColour(rng.uniformDouble(), 0.3 + 0.65 * rng.uniformDouble());
            float* px = img.data() + 3 * (size_t(y) * size_t(w) + size_t(x));
            const double rgb[3] = {c.r, c.g, c.b};
            for (int k = 0; k < 3; ++k)
                px[k] = float(rgb[k] * (1.0 + jitter * (2.0 * rng.uniformDouble() - 1.0)));
        }
    return img;
}

TEST(Compression, TrainedCodebooksBeatClassRangesOnANewImageOfTheClass) {
    // Trained on one image of the class, scored on another (same class, other pixels): at equal
    // bits and no side information, levels where the class's colours are do better than levels
    // spread evenly over the class's ranges. Also against CIELAB with the class's ranges.
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    const Image train = noisyClassImage(96, 64, 1, 0.06), test = noisyClassImage(96, 64, 2, 0.06);
    const std::vector<ConstImageView> images = {train.view()};
    const std::vector<std::span<const uint8_t>> masks = {{}};
    for (int t : {3, 5}) {
        ChromaBits bits;
        bits.t[0] = t, bits.residual[0] = 2, bits.residual[1] = 1;
        const ConditionalCodebooks cb = fitChromaCodebooks(images, masks, coords, bits, 2);
        const ChromaRanges ranges = fitChromaRanges(images, masks, coords, bits, 2);
        const ChromaCodes codes = encodeChromaTrained(test, coords, bits, cb, 2);
        EXPECT_FALSE(codes.codebooks.empty());
        const double trained = meanDeltaE(decodeChroma(codes, coords, 2), test);
        const double uniform = meanDeltaE(
            decodeChroma(encodeChroma(test, coords, bits, {}, 2, &ranges), coords, 2), test);
        const LabRanges lab = fitLabRanges(images, masks);
        const int half = bits.chromaBits() / 2;
        const double cielab = meanDeltaE(
            quantizeLabChroma(test, 0, half, bits.chromaBits() - half, {}, 2, &lab), test);
        EXPECT_LT(trained, uniform) << t << " bits of t";
        EXPECT_LT(trained, cielab) << t << " bits of t";
        // CIELAB's trained quantisers are finite and better than its uniform class ranges here.
        const ConditionalCodebooks labBooks =
            fitLabCodebooks(images, masks, half, bits.chromaBits() - half, 2);
        EXPECT_LT(meanDeltaE(quantizeLabTrained(test, labBooks, 2), test), cielab);
    }
}

TEST(Compression, TrainedCodebooksStayFiniteOnHardInputAndMustMatchTheBits) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    ChromaBits bits;
    bits.t[0] = 4, bits.residual[0] = 2;
    const ConditionalCodebooks cb =
        fitChromaCodebooks({f.image.view()}, {std::span<const uint8_t>{}}, coords, bits, 1);
    Image img(4, 2, 3);
    const float nan = std::numeric_limits<float>::quiet_NaN(),
                inf = std::numeric_limits<float>::infinity();
    const float values[24] = {0,  0,  0,  1,     1,    1,    nan,  0.5f, 0.5f, inf,   0,     0,
                              16, 16, 16, -0.2f, 0.3f, 0.1f, 0.5f, 0.2f, 0.1f, 0.01f, 0.01f, 0.01f};
    std::copy(values, values + 24, img.data());
    const Image back = decodeChroma(encodeChromaTrained(img, coords, bits, cb, 1), coords, 1);
    for (float v : back.values()) EXPECT_TRUE(std::isfinite(v));
    const Image lab = quantizeLabTrained(
        img, fitLabCodebooks({f.image.view()}, {std::span<const uint8_t>{}}, 3, 3, 1), 1);
    for (float v : lab.values()) EXPECT_TRUE(std::isfinite(v));
    // A training set with no pixel in its masks still gives finite levels.
    const std::vector<uint8_t> none(size_t(f.image.pixelCount()), 0);
    const ConditionalCodebooks empty =
        fitChromaCodebooks({f.image.view()}, {std::span<const uint8_t>(none)}, coords, bits, 1);
    const Image fromEmpty =
        decodeChroma(encodeChromaTrained(f.image, coords, bits, empty, 1), coords, 1);
    for (float v : fromEmpty.values()) EXPECT_TRUE(std::isfinite(v));
    ChromaBits other = bits;
    other.residual[0] = 3;
    EXPECT_THROW(encodeChromaTrained(img, coords, other, cb, 1), InputError);
    ChromaCodes codes = encodeChromaTrained(img, coords, bits, cb, 1);
    codes.codebooks.given[1].pop_back();
    EXPECT_THROW(decodeChroma(codes, coords, 1), InputError);
    EXPECT_THROW(quantizeLabTrained(img, ConditionalCodebooks{}, 1), InputError);
    EXPECT_THROW(fitLabCodebooks({f.image.view()}, {std::span<const uint8_t>{}}, 0, 3, 1),
                 InputError);
}

// With chroma coded per block, lightness is still per pixel: an image of one hue under a sharp
// shading edge (and a ramp) decodes as at full chroma resolution, because the relative chroma
// (a, b) / (L + 16) that the blocks carry is the same on both sides of the edge.
TEST(Compression, ChromaBlocksKeepEveryPixelsLightnessAndTheirCodeCount) {
    const Manifold manifold = test::warmRampManifold();
    const ChromaCoordinates coords(manifold);
    Image img(37, 23, 3);  // odd sizes: partial blocks at the right and bottom
    for (int y = 0; y < 23; ++y)
        for (int x = 0; x < 37; ++x) {
            const Rgb c = warmRampColour(0.4, x < 18 ? 0.35 : 0.9 - 0.01 * y);
            float* px = img.data() + 3 * (size_t(y) * 37 + size_t(x));
            px[0] = float(c.r), px[1] = float(c.g), px[2] = float(c.b);
        }
    ChromaBits bits;
    bits.lightness = 10, bits.t[0] = 8, bits.residual[0] = 5, bits.residual[1] = 4;
    const Image full = decodeChroma(encodeChroma(img, coords, bits, {}, 1), coords, 1);
    for (int step : {2, 3, 4}) {
        bits.chromaStep = step;
        const ChromaCodes codes = encodeChroma(img, coords, bits, {}, 2);
        const size_t blocks = size_t((37 + step - 1) / step) * size_t((23 + step - 1) / step);
        EXPECT_EQ(codes.codes[kCodeT1].size(), blocks) << step;
        EXPECT_EQ(codes.codes[kCodeResidual1].size(), blocks) << step;
        EXPECT_EQ(codes.codes[kCodeLightness].size(), size_t(37 * 23)) << step;
        const Image back = decodeChroma(codes, coords, 2);
        EXPECT_LT(meanDeltaE(back, full), 0.05) << "step " << step;
        for (int64_t i = 0; i < img.pixelCount(); i += 7)
            EXPECT_NEAR(lightnessAt(back, i), lightnessAt(img, i), 0.1) << i;
    }
}

// Where the chroma changes inside a block the blocks average it, and a pixel takes the blocks on
// its own side of a lightness edge: two hues meeting at a shading edge keep their colours
// within a few units even on the edge, at half and at a quarter of the chroma resolution.
TEST(Compression, ChromaBlocksFollowTheLightnessEdgesOfTwoHues) {
    const Manifold manifold = test::warmRampManifold();
    const ChromaCoordinates coords(manifold);
    Image img(40, 16, 3);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 40; ++x) {
            const Rgb c = x < 21 ? warmRampColour(0.05, 0.4) : warmRampColour(0.95, 0.95);
            float* px = img.data() + 3 * (size_t(y) * 40 + size_t(x));
            px[0] = float(c.r), px[1] = float(c.g), px[2] = float(c.b);
        }
    ChromaBits bits;
    bits.lightness = 10, bits.t[0] = 8, bits.residual[0] = 5, bits.residual[1] = 4;
    for (int step : {2, 4}) {
        bits.chromaStep = step;
        const Image back = decodeChroma(encodeChroma(img, coords, bits, {}, 1), coords, 1);
        double worst = 0;
        for (int64_t i = 0; i < img.pixelCount(); ++i) {
            const float* p = back.data() + 3 * i;
            const float* q = img.data() + 3 * i;
            worst = std::max(worst, deltaE2000(linearRgbToLab({p[0], p[1], p[2]}),
                                               linearRgbToLab({q[0], q[1], q[2]})));
        }
        EXPECT_LT(worst, 3.0) << "step " << step;
    }
}

// A residual's quantiser keeps 0 on its grid: colours on the manifold decode on it even when
// one far outlier sets a lopsided residual range and the residual has only 2 bits.
TEST(Compression, ResidualQuantisersKeepZeroOnTheirGrid) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    Image img = f.image;
    img.data()[0] = 0.05f, img.data()[1] = 0.4f, img.data()[2] = 0.9f;  // a blue pixel
    ChromaBits bits;
    bits.t[0] = 10, bits.residual[0] = 2, bits.residual[1] = 2;
    const ChromaCodes codes = encodeChroma(img, coords, bits, {}, 1);
    for (int k : {kCodeResidual0, kCodeResidual1}) {
        const double lo = codes.ranges.lo[k], hi = codes.ranges.hi[k];
        ASSERT_LT(lo, 0.0);
        ASSERT_GT(hi, 0.0);
        const double level = -lo / ((hi - lo) / 3.0);  // 0's position among the 4 levels
        EXPECT_NEAR(level, std::round(level), 1e-9) << k;
    }
    EXPECT_LT(meanDeltaE(decodeChroma(codes, coords, 1), img), 1.0);
}

TEST(Compression, HardInputsStayFiniteAndBadInputIsRefused) {
    Fixture f;
    Image img(4, 2, 3);
    const float nan = std::numeric_limits<float>::quiet_NaN(),
                inf = std::numeric_limits<float>::infinity();
    const float values[24] = {0,  0,  0,  1,     1,    1,    nan,  0.5f, 0.5f, inf,   0,     0,
                              16, 16, 16, -0.2f, 0.3f, 0.1f, 0.5f, 0.2f, 0.1f, 0.01f, 0.01f, 0.01f};
    std::copy(values, values + 24, img.data());
    const ChromaCoordinates coords(f.manifold);
    for (int lightness : {0, 6}) {
        ChromaBits bits;
        bits.lightness = lightness, bits.residual[0] = 4, bits.residual[1] = 2;
        const Image back = decodeChroma(encodeChroma(img, coords, bits, {}, 1), coords, 1);
        for (float v : back.values()) EXPECT_TRUE(std::isfinite(v));
        for (int step : {2, 4}) {  // blocks mixing every kind of hard pixel, and a partial one
            ChromaBits blocky = bits;
            blocky.chromaStep = step;
            const Image b = decodeChroma(encodeChroma(img, coords, blocky, {}, 1), coords, 1);
            for (float v : b.values()) EXPECT_TRUE(std::isfinite(v)) << "step " << step;
        }
        // Lightness kept exactly (0 bits), or within half a 6-bit step of the image's range of
        // L (0 to the HDR white's 276), on the finite pixels: black, white, HDR white, out of
        // gamut, the class colour, near black.
        const double halfStep = 0.5 * lightnessAt(img, 4) / 63;
        for (int64_t i : {0, 1, 4, 5, 6, 7})
            EXPECT_NEAR(lightnessAt(back, i), lightnessAt(img, i),
                        lightness == 0 ? 1e-3 : halfStep + 1e-3)
                << "pixel " << i << " at " << lightness << " bits";
    }
    // A grey image: every pixel sits at the neutral point, far from the class; still exact
    // lightness and finite.
    Image grey(8, 8, 3, 0.18f);
    ChromaBits bits;
    const Image back = decodeChroma(encodeChroma(grey, coords, bits, {}, 1), coords, 1);
    for (float v : back.values()) EXPECT_TRUE(std::isfinite(v));
    EXPECT_LT(meanDeltaE(back, grey), 0.5);
    const Image lab = quantizeLabChroma(img, 0, 3, 3), rgb = quantizeSrgb(img, 3);
    for (float v : lab.values()) EXPECT_TRUE(std::isfinite(v));
    for (float v : rgb.values()) EXPECT_TRUE(std::isfinite(v));
    ChromaBits bad;
    bad.t[1] = 3;  // a curve has no t2
    EXPECT_THROW(encodeChroma(img, coords, bad), InputError);
    bad = ChromaBits{};
    bad.t[0] = 17;
    EXPECT_THROW(encodeChroma(img, coords, bad), InputError);
    bad = ChromaBits{};
    bad.t[0] = 0;
    EXPECT_THROW(encodeChroma(img, coords, bad), InputError);
    for (int step : {0, 5}) {
        bad = ChromaBits{};
        bad.chromaStep = step;
        EXPECT_THROW(encodeChroma(img, coords, bad), InputError);
    }
    const std::vector<uint8_t> shortMask(3, 1);
    EXPECT_THROW(encodeChroma(img, coords, ChromaBits{}, shortMask), InputError);
    EXPECT_THROW(quantizeLabChroma(img, 0, 3, 3, shortMask), InputError);
    EXPECT_THROW(quantizeSrgb(img, 0), InputError);
    ChromaCodes truncated = encodeChroma(img, coords, ChromaBits{});
    truncated.codes[kCodeT1].pop_back();
    EXPECT_THROW(decodeChroma(truncated, coords), InputError);
}

}  // namespace
}  // namespace appear
