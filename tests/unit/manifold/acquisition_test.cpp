#include <appear/manifold/acquisition.h>

#include <atomic>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

// A collection of known inputs: images with alpha (an opaque warm square on transparency), an
// HDR image without alpha (a bright square on a dark border, so background removal keeps it),
// and a colour list.
AcquisitionInput input(size_t i) {
    AcquisitionInput in;
    in.name = "input" + std::to_string(i);
    if (i % 3 == 2) {
        in.kind = "colour list";
        in.colours = {{0.5, 0.2, 0.1}, {0.6, 0.3, 0.1}};
        in.weights = {1, 3};
        return in;
    }
    const bool alpha = i % 3 == 0;
    in.hasAlpha = alpha;
    in.floatStorage = !alpha;
    in.image = Image(32, 24, alpha ? 4 : 3, 0.0f);
    for (int y = 6; y < 18; ++y)
        for (int x = 8; x < 24; ++x) {
            const float v = alpha ? 0.5f : 8.0f;  // the HDR one is exposed down to ~1
            in.image.at(x, y, 0) = v * (0.6f + 0.01f * float(i)), in.image.at(x, y, 1) = v * 0.3f,
                              in.image.at(x, y, 2) = v * 0.1f;
            if (alpha) in.image.at(x, y, 3) = 1;
        }
    return in;
}

AcquisitionParams params() {
    AcquisitionParams p;
    p.samples = 20000;
    return p;
}

TEST(Acquisition, TheHistogramIsTheSameAtOneAndTwoThreadsBitForBit) {
    const std::vector<size_t> all = {0, 1, 2, 3, 4, 5, 6};
    const Acquisition one = acquireCollection(7, all, input, params(), 1);
    const Acquisition two = acquireCollection(7, all, input, params(), 2);
    EXPECT_EQ(one.histogram.weights(), two.histogram.weights());
    EXPECT_EQ(one.histogram.sums(), two.histogram.sums());
    ASSERT_EQ(one.inputs.size(), 7u);
    EXPECT_GT(one.histogram.totalWeight(), 0);
}

TEST(Acquisition, ShardsMergedGiveTheWholeRunsHistogram) {
    const Acquisition whole = acquireCollection(7, {0, 1, 2, 3, 4, 5, 6}, input, params(), 2);
    Acquisition even = acquireCollection(7, {0, 2, 4, 6}, input, params(), 2);
    const Acquisition odd = acquireCollection(7, {1, 3, 5}, input, params(), 1);
    even.histogram.merge(odd.histogram);
    for (size_t b = 0; b < whole.histogram.weights().size(); ++b)
        ASSERT_NEAR(even.histogram.weights()[b], whole.histogram.weights()[b], 1e-9) << b;
}

// A bad input stops the run, or with skipBadInputs is recorded and left out: the others give
// exactly the histogram they give without it (each input's share is of the whole collection).
TEST(Acquisition, ABadInputStopsTheRunOrIsSkippedLeavingTheOthersAsTheyWere) {
    const InputReader withABadOne = [](size_t i) {
        if (i == 3) throw InputError("input3: 64 pixel values are NaN or infinite");
        return input(i);
    };
    EXPECT_THROW(acquireCollection(7, {0, 1, 2, 3, 4, 5, 6}, withABadOne, params(), 2), InputError);
    AcquisitionParams p = params();
    p.skipBadInputs = true;
    const Acquisition skipped = acquireCollection(7, {0, 1, 2, 3, 4, 5, 6}, withABadOne, p, 2);
    const Acquisition without = acquireCollection(7, {0, 1, 2, 4, 5, 6}, input, params(), 2);
    ASSERT_EQ(skipped.inputs.size(), 7u);
    EXPECT_EQ(skipped.inputs[3].error, "input3: 64 pixel values are NaN or infinite");
    for (size_t i : {0, 1, 2, 4, 5, 6}) EXPECT_TRUE(skipped.inputs[i].error.empty()) << i;
    EXPECT_EQ(skipped.histogram.weights(), without.histogram.weights());
    EXPECT_EQ(skipped.histogram.sums(), without.histogram.sums());
    EXPECT_EQ(p.toString(7), params().toString(7));  // not a setting: shards still merge
}

TEST(Acquisition, AutoMaskUsesAlphaOrRemovesTheBackgroundAndExposesHdr) {
    const Acquisition a = acquireCollection(3, {0, 1, 2}, input, params(), 2);
    EXPECT_EQ(a.inputs[0].mask, MaskChoice::Alpha);
    EXPECT_EQ(a.inputs[0].samples.kept, 16 * 12);  // the opaque square
    EXPECT_EQ(a.inputs[1].mask, MaskChoice::Background);
    // Exposed so the bright square (the 99th percentile) has luminance 1.
    const double squareLuminance = 8 * (0.2126 * 0.61 + 0.7152 * 0.3 + 0.0722 * 0.1);
    EXPECT_NEAR(a.inputs[1].exposureScale * squareLuminance, 1.0, 1e-5);
    EXPECT_GT(a.inputs[1].samples.kept, 0);
    EXPECT_LT(a.inputs[1].samples.kept, 32 * 24) << "the dark border is background";
    EXPECT_EQ(a.inputs[2].kind, "colour list");
    EXPECT_EQ(a.inputs[2].samples.kept, 2);
}

TEST(Acquisition, TopHalfOnlyKeepsTheUpperRowsAndMasksAreObserved) {
    AcquisitionParams p = params();
    p.mask = MaskChoice::None;
    p.topHalfOnly = true;
    std::atomic<int> seen{0};
    const Acquisition a = acquireCollection(
        3, {1}, input, p, 1, {}, [&](size_t index, const std::vector<uint8_t>& mask, int w, int h) {
            EXPECT_EQ(index, 1u);
            EXPECT_EQ(mask.size(), size_t(w) * size_t(h));
            EXPECT_EQ(mask.front(), 1);
            EXPECT_EQ(mask.back(), 0);
            ++seen;
        });
    EXPECT_EQ(a.inputs[0].samples.kept, 32 * 12);
    EXPECT_EQ(seen.load(), 1);
}

TEST(Acquisition, AFailingInputStopsTheRunWithItsName) {
    AcquisitionParams p = params();
    p.mask = MaskChoice::Alpha;  // input 1 has no alpha
    try {
        acquireCollection(3, {0, 1, 2}, input, p, 2);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "input1: mask alpha, but the image has no alpha");
    }
    const auto unreadable = [](size_t) -> AcquisitionInput { throw InputError("x.png: broken"); };
    EXPECT_THROW(acquireCollection(1, {0}, unreadable, params()), InputError);
    EXPECT_THROW(acquireCollection(0, {}, input, params()), InputError);
    p.bins = 4;
    EXPECT_THROW(acquireCollection(3, {0}, input, p), InputError);
    EXPECT_EQ(parseMaskChoice("background"), MaskChoice::Background);
    EXPECT_THROW(parseMaskChoice("alfa"), InputError);
}

TEST(MaskWarning, ABackgroundMaskThatKeptTooLittleIsSaidAndNothingElseIs) {
    InputAcquired in;
    in.kind = "image", in.mask = MaskChoice::Background;
    in.samples.pixels = 1000, in.samples.kept = 70;  // opencv's orange.jpg kept 7%
    EXPECT_NE(maskWarning(in).find("kept 7% of the image (under 10%)"), std::string::npos);
    in.samples.kept = 100;  // the threshold itself is fine
    EXPECT_EQ(maskWarning(in), "");
    in.samples.kept = 10, in.mask = MaskChoice::Alpha;  // a cut-out's alpha is the truth
    EXPECT_EQ(maskWarning(in), "");
    in.mask = MaskChoice::Background, in.kind = "colour list";
    EXPECT_EQ(maskWarning(in), "");
    in.kind = "image", in.error = "unreadable";
    EXPECT_EQ(maskWarning(in), "");
    in.error.clear(), in.samples.pixels = 0, in.samples.kept = 0;
    EXPECT_EQ(maskWarning(in), "");
}

}  // namespace
}  // namespace appear
