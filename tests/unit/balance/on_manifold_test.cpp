#include <appear/balance/on_manifold.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <appear/balance/baselines.h>
#include <appear/balance/white_balance.h>
#include <appear/color/angular_error.h>
#include <appear/manifold/reduce.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

// A "skin-like" class: warm, moderately saturated colours over a range of shading and hue
// (a band in the RGB cube), and its 1D SOM manifold.
Rgb classColour(double t, double shade) {
    return {shade * (0.55 + 0.25 * t), shade * (0.35 + 0.15 * t), shade * (0.25 + 0.05 * t)};
}

const Manifold& classManifold() {
    static const Manifold m = [] {
        Histogram3 h(SourceSpace::LinearRgb, 16);
        Rng rng(2);
        for (int i = 0; i < 20000; ++i) {
            const Rgb c = classColour(rng.uniformDouble(), 0.3 + 0.7 * rng.uniformDouble());
            h.add(c);
        }
        ReductionParams p;
        p.method = ReductionMethod::Som;
        return reduce(compactColors(h, DensityParams{}), p, 2);
    }();
    return m;
}

const OnManifoldClass& classTable() {
    static const OnManifoldClass c(classManifold(), OnManifoldParams{}, 2);
    return c;
}

// An image: the class in the middle (mask), a grey-ish background around, all lit by `l`, noise.
Image scene(const Rgb& l, std::vector<uint8_t>& mask, uint64_t seed = 3) {
    const int w = 80, h = 60;
    Image img(w, h, 3);
    mask.assign(size_t(w * h), 0);
    Rng rng(seed);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            const bool in = std::hypot(x - 40.0, y - 30.0) < 22;
            Rgb c =
                in ? classColour(double(x) / w, 0.35 + 0.6 * double(y) / h)
                   : Rgb{0.2 + 0.3 * rng.uniformDouble(), 0.25, 0.2 + 0.4 * rng.uniformDouble()};
            mask[i] = in ? 1 : 0;
            const double noise = 0.005 * (rng.uniformDouble() - 0.5);
            img.values()[3 * i] = float(c.r * l.r + noise);
            img.values()[3 * i + 1] = float(c.g * l.g + noise);
            img.values()[3 * i + 2] = float(c.b * l.b + noise);
        }
    return img;
}

TEST(OnManifold, RecoversACastWhereGreyWorldIsFooledByTheClassColour) {
    for (const Rgb& l : {Rgb{1, 1, 1}, Rgb{1.25, 1.0, 0.6}, Rgb{0.75, 1.0, 1.3}}) {
        std::vector<uint8_t> mask;
        const Image img = scene(l, mask);
        const OnManifoldEstimate e = estimateOnManifold(img, {{&classTable(), mask}}, 2);
        ASSERT_FALSE(e.fallback);
        const double err = angularErrorDegrees(e.illuminant, l);
        const double grey = angularErrorDegrees(
            estimateBaseline(img, mask, BaselineMethod::GreyWorld).illuminant, l);
        EXPECT_LT(err, 2.0) << l;
        EXPECT_LT(err, 0.5 * grey) << l;
        EXPECT_GT(e.confidence, 0.0);
        EXPECT_LE(e.confidence, 1.0);
    }
}

TEST(OnManifold, AnImageAlreadyOnTheManifoldComesOutWhite) {
    std::vector<uint8_t> mask;
    const Image img = scene({1, 1, 1}, mask);
    const OnManifoldEstimate e = estimateOnManifold(img, {{&classTable(), mask}}, 2);
    EXPECT_LT(angularErrorDegrees(e.illuminant, {1, 1, 1}), 2.0);
}

TEST(OnManifold, APriorOfWeightZeroChangesNothingAndAStrongOneKeepsTheEstimateOnItsLocus) {
    std::vector<uint8_t> mask;
    const Rgb cast{1.2, 1.0, 0.75};
    const Image img = scene(cast, mask);
    const OnManifoldEstimate plain = estimateOnManifold(img, {{&classTable(), mask}}, 2);
    IlluminantPrior zero = lightLocusRec709(0.0);
    const OnManifoldEstimate same = estimateOnManifold(img, {{&classTable(), mask}}, 2, zero);
    EXPECT_EQ(same.illuminant.r, plain.illuminant.r);
    EXPECT_EQ(same.illuminant.b, plain.illuminant.b);
    // A locus through a point away from the true cast, and a weight that dominates: the estimate
    // lands on the locus (within the search's final step), and the cost reports the penalty.
    IlluminantPrior line;
    line.weight = 1e6;
    line.locus = {{-0.5, 0.2}, {0.5, 0.2}};
    const OnManifoldEstimate held = estimateOnManifold(img, {{&classTable(), mask}}, 2, line);
    const Rgb n = normaliseIlluminant(held.illuminant);
    EXPECT_NEAR(std::log(n.b / n.g), 0.2, 2e-3);
    EXPECT_GT(held.cost, plain.cost);
    IlluminantPrior bad;
    bad.weight = -1;
    EXPECT_THROW(estimateOnManifold(img, {{&classTable(), mask}}, 2, bad), InputError);
}

// A greyscale photograph of the class carries no colour evidence: the estimate falls back (and
// says why) instead of casting the grey towards the class's colours. A greyscale image with a
// few coloured pixels (5% or more) still estimates; so does the class under a faint cast.
TEST(OnManifold, AchromaticClassPixelsAreNoEvidence) {
    std::vector<uint8_t> mask;
    const Image colour = scene({1.0, 1.0, 1.0}, mask);
    Image grey = colour;
    for (int64_t i = 0; i < grey.pixelCount(); ++i) {
        float* p = grey.data() + 3 * i;
        const float y = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
        p[0] = p[1] = p[2] = y;
    }
    const OnManifoldEstimate e = estimateOnManifold(grey, {{&classTable(), mask}}, 2);
    EXPECT_TRUE(e.fallback);
    EXPECT_NE(e.reason.find("achromatic"), std::string::npos) << e.reason;
    EXPECT_DOUBLE_EQ(e.illuminant.r, 1.0);
    EXPECT_DOUBLE_EQ(e.illuminant.b, 1.0);
    // One class pixel in ten keeps its colour: evidence again.
    Image some = grey;
    for (int64_t i = 0; i < some.pixelCount(); i += 10)
        std::copy(colour.data() + 3 * i, colour.data() + 3 * i + 3, some.data() + 3 * i);
    EXPECT_FALSE(estimateOnManifold(some, {{&classTable(), mask}}, 2).fallback);
    // The tolerance is a parameter, validated.
    OnManifoldParams bad;
    bad.achromatic = 1.5;
    EXPECT_THROW(bad.validate(), InputError);
}

// The host's policy (estimateWhiteBalance): below the minimum confidence the baseline answers,
// and the reason carries the confidence; 0 always trusts the class; out of range is refused.
TEST(OnManifold, LowConfidenceHandsTheImageToTheBaseline) {
    std::vector<uint8_t> mask;
    const Image img = scene({1.2, 1.0, 0.7}, mask);
    WhiteBalanceParams params;
    params.minConfidence = 0;
    const WhiteBalanceResult trusted =
        estimateWhiteBalance(img, {{&classTable(), mask}}, params, 2);
    EXPECT_EQ(trusted.method, "on-manifold");
    EXPECT_TRUE(trusted.fallbackReason.empty());
    ASSERT_LT(trusted.confidence, 1.0);
    params.minConfidence = 1.0;  // above any estimate's confidence
    const WhiteBalanceResult handed = estimateWhiteBalance(img, {{&classTable(), mask}}, params, 2);
    EXPECT_EQ(handed.method, "white-patch");
    EXPECT_NE(handed.fallbackReason.find("low confidence"), std::string::npos)
        << handed.fallbackReason;
    EXPECT_DOUBLE_EQ(handed.confidence, trusted.confidence);
    params.minConfidence = 1.5;
    EXPECT_THROW(estimateWhiteBalance(img, {{&classTable(), mask}}, params, 2), InputError);
}

TEST(OnManifold, HardCasesFallBackOrStayFinite) {
    std::vector<uint8_t> mask;
    Image img = scene({1.2, 1.0, 0.7}, mask);
    // Empty mask, a mask of saturated pixels, of black pixels: fallback with a reason.
    const std::vector<uint8_t> empty(mask.size(), 0);
    EXPECT_TRUE(estimateOnManifold(img, {{&classTable(), empty}}, 2).fallback);
    Image sat(8, 8, 3, 1.0f), black(8, 8, 3, 0.0f),
        nan(8, 8, 3, std::numeric_limits<float>::quiet_NaN());
    for (const Image* i : {&sat, &black, &nan}) {
        const OnManifoldEstimate e = estimateOnManifold(*i, {{&classTable(), {}}}, 2);
        EXPECT_TRUE(e.fallback);
        EXPECT_FALSE(e.reason.empty());
        EXPECT_DOUBLE_EQ(e.illuminant.r, 1.0);
    }
    // A tiny mask (one pixel), a grey image, an illuminant with a zero channel, HDR: finite.
    std::vector<uint8_t> one(mask.size(), 0);
    one[size_t(30 * 80 + 40)] = 1;
    Image grey(16, 16, 3, 0.4f);
    Image zero = scene({1.0, 1.0, 0.0}, mask);
    Image hdr = scene({12.0, 10.0, 8.0}, mask);
    for (const OnManifoldEstimate& e : {estimateOnManifold(img, {{&classTable(), one}}, 2),
                                        estimateOnManifold(grey, {{&classTable(), {}}}, 2),
                                        estimateOnManifold(zero, {{&classTable(), mask}}, 2),
                                        estimateOnManifold(hdr, {{&classTable(), mask}}, 2)}) {
        EXPECT_TRUE(std::isfinite(e.illuminant.r) && std::isfinite(e.illuminant.g) &&
                    std::isfinite(e.illuminant.b));
        EXPECT_TRUE(std::isfinite(e.cost));
        EXPECT_GE(e.confidence, 0.0);
        EXPECT_LE(e.confidence, 1.0);
    }
    EXPECT_TRUE(estimateOnManifold(img, {}, 2).fallback);
    EXPECT_THROW(estimateOnManifold(img, {{&classTable(), std::vector<uint8_t>(5, 1)}}, 2),
                 InputError);
}

TEST(OnManifold, TwoClassesInOneImageShareTheIlluminant) {
    std::vector<uint8_t> mask;
    const Rgb l{1.2, 1.0, 0.7};
    const Image img = scene(l, mask);
    std::vector<uint8_t> left(mask.size(), 0), right(mask.size(), 0);
    for (size_t i = 0; i < mask.size(); ++i) (i % 80 < 40 ? left : right)[i] = mask[i];
    const OnManifoldEstimate e =
        estimateOnManifold(img, {{&classTable(), left}, {&classTable(), right}}, 2);
    EXPECT_LT(angularErrorDegrees(e.illuminant, l), 2.0);
}

}  // namespace
}  // namespace appear
