#include <appear/manifold/acquire.h>

#include <gtest/gtest.h>

#include "disc_on_stripes.h"
#include "mask_overlap.h"

#include <algorithm>

#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

// A red disc with a little texture on a flat grey-blue background.
Image discOnBackground(int size) {
    Image img(size, size, 3);
    Rng rng(2);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double dx = x - size / 2.0, dy = y - size / 2.0;
            const bool inside = dx * dx + dy * dy < (size * 0.3) * (size * 0.3);
            const float n = float(0.01 * rng.uniformDouble());
            img.at(x, y, 0) = inside ? 0.6f + n : 0.2f + n;
            img.at(x, y, 1) = inside ? 0.05f + n : 0.25f + n;
            img.at(x, y, 2) = inside ? 0.04f : 0.35f;
        }
    return img;
}

TEST(BackgroundRemoval, DropsTheBorderConnectedBackgroundAndKeepsTheObject) {
    const Image img = discOnBackground(400);
    const std::vector<uint8_t> keep = removeBackground(img);
    int64_t kept = 0, keptOutside = 0;
    for (int y = 0; y < 400; ++y)
        for (int x = 0; x < 400; ++x) {
            if (!keep[size_t(y) * 400 + size_t(x)]) continue;
            ++kept;
            const double dx = x - 200.0, dy = y - 200.0;
            if (dx * dx + dy * dy > 125.0 * 125.0) ++keptOutside;
        }
    const double discFraction = 3.14159265 * 0.09;  // pi r^2 / size^2
    EXPECT_NEAR(double(kept) / (400.0 * 400.0), discFraction, 0.02);
    EXPECT_EQ(keptOutside, 0);  // conservative: never background
}

TEST(BackgroundRemoval, TheCutFindsAnObjectOnATexturedBackdropThatTheFloodFillAloneMisses) {
    // A red disc on green and pale stripes, in linear RGB: the disc's texture bridges to them.
    const auto [img, truth] = test::discOnStripes(256, 256, {0.55f, 0.06f, 0.04f},
                                                  {0.08f, 0.3f, 0.05f}, {0.6f, 0.6f, 0.5f}, 0.08f);
    BackgroundParams floodOnly;
    floodOnly.refineRounds = 0;
    const double flood = test::intersectionOverUnion(removeBackground(img, floodOnly), truth);
    const double cut = test::intersectionOverUnion(removeBackground(img), truth);
    EXPECT_LT(flood, 0.6);
    EXPECT_GT(cut, 0.9) << "the flood fill alone: " << flood;
    BackgroundParams bad;
    bad.frame = 0.6;
    EXPECT_THROW(removeBackground(img, bad), InputError);
}

TEST(Sampling, ShardsDrawExactlyWhatTheWholeRunDraws) {
    const Image a = discOnBackground(64), b = discOnBackground(80);
    Histogram3 whole(SourceSpace::Lab, 16), shard0(SourceSpace::Lab, 16),
        shard1(SourceSpace::Lab, 16);
    addImageSamples(whole, a, {}, 500, 7, 0);
    addImageSamples(whole, b, {}, 500, 7, 1);
    addImageSamples(shard0, a, {}, 500, 7, 0);
    addImageSamples(shard1, b, {}, 500, 7, 1);
    shard0.merge(shard1);
    EXPECT_EQ(whole.weights(), shard0.weights());
    for (size_t i = 0; i < whole.sums().size(); ++i)
        EXPECT_NEAR(whole.sums()[i], shard0.sums()[i], 1e-9 * (1 + std::abs(whole.sums()[i])));
}

TEST(Sampling, SmallImagesWeighTheSameAsLargeOnes) {
    Histogram3 h(SourceSpace::Lab, 16);
    const ImageSamples small = addImageSamples(h, Image(10, 10, 3, 0.2f), {}, 1000, 1, 0);
    const ImageSamples large = addImageSamples(h, Image(100, 100, 3, 0.7f), {}, 1000, 1, 1);
    EXPECT_EQ(small.drawn, 100);
    EXPECT_EQ(large.drawn, 1000);
    EXPECT_DOUBLE_EQ(h.totalWeight(), 2000.0);
    EXPECT_THROW(addImageSamples(h, Image(4, 4, 3), std::vector<uint8_t>(3, 1), 10, 1, 0),
                 InputError);
}

}  // namespace
}  // namespace appear
