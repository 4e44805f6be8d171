#include <appear/manifold/histogram.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

TEST(Histogram3, BinsSamplesAndKeepsTheirMean) {
    Histogram3 h(SourceSpace::LinearRgb, 16);
    h.add({0.01, 0.02, 0.03});
    h.add({0.03, 0.04, 0.05}, 3.0);
    EXPECT_DOUBLE_EQ(h.totalWeight(), 4.0);
    EXPECT_DOUBLE_EQ(h.weight(0, 0, 0), 4.0);
    const Rgb m = h.binMean(0, 0, 0);
    EXPECT_NEAR(m.r, (0.01 + 3 * 0.03) / 4, 1e-15);
    EXPECT_NEAR(m.b, (0.03 + 3 * 0.05) / 4, 1e-15);
    // The upper edge belongs to the last bin, not outside.
    h.add({1.0, 1.0, 1.0});
    EXPECT_DOUBLE_EQ(h.weight(15, 15, 15), 1.0);
}

TEST(Histogram3, OutOfRangeAndNaNAreCountedNotBinned) {
    Histogram3 h(SourceSpace::Lab, 16);
    h.add({50, 0, 0});
    h.add({120, 0, 0});
    h.add({NAN, 0, 0});
    h.add({50, 200, 0});
    EXPECT_DOUBLE_EQ(h.totalWeight(), 1.0);
    EXPECT_DOUBLE_EQ(h.outOfRangeWeight(), 3.0);
    EXPECT_THROW(h.add({50, 0, 0}, 0.0), InputError);
    EXPECT_THROW(h.add({50, 0, 0}, NAN), InputError);
}

TEST(Histogram3, MergingShardsEqualsOneHistogramOfEverything) {
    Rng rng(9);
    Histogram3 all(SourceSpace::SrgbEncoded, 12), a(SourceSpace::SrgbEncoded, 12),
        b(SourceSpace::SrgbEncoded, 12);
    for (int i = 0; i < 5000; ++i) {
        const Rgb c{rng.uniformDouble(), rng.uniformDouble() * 0.5,
                    0.2 + 0.1 * rng.uniformDouble()};
        all.add(c);
        (i % 3 ? a : b).add(c);
    }
    a.merge(b);
    EXPECT_EQ(a.weights(), all.weights());
    for (size_t i = 0; i < all.sums().size(); ++i) EXPECT_NEAR(a.sums()[i], all.sums()[i], 1e-9);
    EXPECT_THROW(a.merge(Histogram3(SourceSpace::Lab, 12)), InputError);
    EXPECT_THROW(a.merge(Histogram3(SourceSpace::SrgbEncoded, 16)), InputError);
}

TEST(Histogram3, RawRoundTripAndValidation) {
    Histogram3 h(SourceSpace::LinearRgb, 8);
    h.add({0.5, 0.5, 0.5}, 2.0);
    const Histogram3 back = Histogram3::fromRaw(h.space(), h.bins(), h.weights(), h.sums(), 1.5);
    EXPECT_EQ(back.weights(), h.weights());
    EXPECT_DOUBLE_EQ(back.totalWeight(), 2.0);
    EXPECT_DOUBLE_EQ(back.outOfRangeWeight(), 1.5);
    std::vector<double> bad = h.weights();
    bad[3] = -1;
    EXPECT_THROW(Histogram3::fromRaw(h.space(), 8, bad, h.sums(), 0), InputError);
    EXPECT_THROW(Histogram3::fromRaw(h.space(), 8, {1.0}, h.sums(), 0), InputError);
    EXPECT_THROW(Histogram3(SourceSpace::Lab, 7), InputError);
    EXPECT_THROW(Histogram3(SourceSpace::Lab, 65), InputError);
}

TEST(CompactColors, KeepsTheDensestFractionAndClampsDensities) {
    // 20 filled bins with weights 1..20; keep 15% -> the 3 densest (ceil(0.15 * 20)).
    Histogram3 h(SourceSpace::LinearRgb, 16);
    for (int i = 0; i < 20; ++i) h.add(h.binCentre(i % 16, i / 16, 3), double(i + 1));
    const CompactColors c = compactColors(h);
    ASSERT_EQ(c.points.size(), 3u);
    double mean = (18 + 19 + 20) / 3.0;
    for (size_t k = 0; k < 3; ++k) {
        const double w = h.weight(c.cells[k][0], c.cells[k][1], c.cells[k][2]);
        EXPECT_GE(w, 18.0);
        EXPECT_NEAR(c.density[k], w / mean, 1e-12);
    }
    // With everything kept, the sparse bins are lifted to 0.1 x mean and the dense capped at 2x.
    Histogram3 skew(SourceSpace::LinearRgb, 8);
    skew.add(skew.binCentre(0, 0, 0), 1000.0);
    for (int i = 1; i < 8; ++i) skew.add(skew.binCentre(i, 0, 0), 1.0);
    DensityParams all;
    all.keepFraction = 1.0;
    const CompactColors s = compactColors(skew, all);
    ASSERT_EQ(s.points.size(), 8u);
    EXPECT_DOUBLE_EQ(s.density[0], 2.0);
    for (size_t k = 1; k < 8; ++k) EXPECT_DOUBLE_EQ(s.density[k], 0.1);
}

TEST(CompactColors, EmptyHistogramAndBadParamsAreInputErrors) {
    Histogram3 h(SourceSpace::Lab, 16);
    EXPECT_THROW(compactColors(h), InputError);
    h.add({50, 10, 10});
    DensityParams p;
    p.keepFraction = 0;
    EXPECT_THROW(compactColors(h, p), InputError);
    p = {};
    p.clampHigh = 0.05;
    EXPECT_THROW(compactColors(h, p), InputError);
    EXPECT_EQ(compactColors(h).points.size(), 1u) << "one filled bin is always kept";
}

TEST(SourceSpace, ConversionsRoundTripAndParse) {
    for (auto s : {SourceSpace::LinearRgb, SourceSpace::SrgbEncoded, SourceSpace::Lab}) {
        const Rgb c{0.3, 0.6, 0.1};
        const Rgb back = fromSourceSpace(s, toSourceSpace(s, c));
        EXPECT_NEAR(back.r, c.r, 1e-12);
        EXPECT_NEAR(back.g, c.g, 1e-12);
        EXPECT_EQ(parseSourceSpace(toString(s)), s);
    }
    EXPECT_THROW(parseSourceSpace("hsv"), InputError);
}

}  // namespace
}  // namespace appear
