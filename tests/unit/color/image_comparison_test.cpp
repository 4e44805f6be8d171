// Comparing images as they are seen: stored colours under fully transparent pixels do not count
// under the default policy, coverage differences do, and each policy is what it says.
#include <appear/color/image_comparison.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

// A 16x8 RGBA cut-out: the left half opaque (a gradient), the right half transparent with the
// colour `under` stored there.
Image cutout(float under) {
    Image img(16, 8, 4);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
            const bool covered = x < 8;
            const float v = covered ? 0.05f + 0.1f * float(x) : under;
            img.at(x, y, 0) = v, img.at(x, y, 1) = 0.5f * v, img.at(x, y, 2) = 0.2f;
            img.at(x, y, 3) = covered ? 1.f : 0.f;
        }
    return img;
}

TEST(ImageComparison, CoveredPixelsOnlyByDefault) {
    const Image a = cutout(0.9f), b = cutout(0.0f);
    const ImageComparison c = compareImages(a, b);
    EXPECT_EQ(c.alpha, AlphaPolicy::Covered);
    EXPECT_EQ(c.pixels, 128u);
    EXPECT_EQ(c.comparedPixels, 64u);
    EXPECT_EQ(c.stats.max, 0.0);
    EXPECT_TRUE(std::isinf(c.psnrDb));
    EXPECT_NEAR(c.ssim, 1.0, 1e-6);  // the windows' float moments round
    // Composited over any background the transparent half is the background in both.
    ComparisonParams p;
    p.alpha = AlphaPolicy::Composite;
    p.background = {0.3, 0.6, 0.1};
    const ImageComparison all = compareImages(a, b, p);
    EXPECT_EQ(all.comparedPixels, 128u);
    EXPECT_EQ(all.stats.max, 0.0);
    // Ignoring alpha sees the stored colours: the old behaviour, on request.
    p.alpha = AlphaPolicy::Ignore;
    const ImageComparison stored = compareImages(a, b, p);
    EXPECT_GT(stored.stats.mean, 5.0);
    EXPECT_TRUE(std::isfinite(stored.psnrDb));
    EXPECT_LT(stored.ssim, 1.0);
}

TEST(ImageComparison, ACoverageDifferenceIsADifference) {
    Image a = cutout(0.5f), b = a;
    b.at(12, 3, 3) = 1.f;  // covered in b only: over black, b shows its colour there
    const ImageComparison c = compareImages(a, b);
    EXPECT_EQ(c.comparedPixels, 65u);
    EXPECT_GT(c.stats.max, 1.0);
    EXPECT_GT(c.deltaE.at(12, 3, 0), 1.0f);
    EXPECT_EQ(c.deltaE.at(13, 3, 0), 0.0f);  // not compared: 0 in the map
    EXPECT_TRUE(std::isfinite(c.psnrDb));
}

TEST(ImageComparison, WithoutAlphaEveryPixelCountsAndFullyTransparentImagesAgree) {
    Image a(8, 8, 3), b(8, 8, 3);
    a.at(2, 2, 0) = 0.5f;
    const ImageComparison c = compareImages(a, b);
    EXPECT_EQ(c.alpha, AlphaPolicy::Ignore);  // as applied
    EXPECT_EQ(c.comparedPixels, 64u);
    EXPECT_GT(c.stats.max, 1.0);
    Image ta(8, 8, 4), tb(8, 8, 4);  // all alpha 0, different colours
    tb.at(1, 1, 0) = 1.f;
    const ImageComparison t = compareImages(ta, tb);
    EXPECT_EQ(t.comparedPixels, 0u);
    EXPECT_EQ(t.stats.max, 0.0);
    EXPECT_TRUE(std::isinf(t.psnrDb));
    EXPECT_DOUBLE_EQ(t.ssim, 1.0);
}

TEST(ImageComparison, RefusesOtherChannelCountsAndSizes) {
    EXPECT_THROW(compareImages(Image(4, 4, 1), Image(4, 4, 1)), InputError);
    EXPECT_THROW(compareImages(Image(4, 4, 3), Image(5, 4, 3)), InputError);
}

}  // namespace
}  // namespace appear
