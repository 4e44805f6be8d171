#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <appear/image/components.h>
#include <appear/image/metrics.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

TEST(Components, LabelsRegionsOfEqualValue) {
    // 0 0 1 1
    // 0 1 1 0
    // 2 2 0 0   -> with 4-connectivity: {0s top-left}, {1s}, {2s}, {0s bottom-right + right}
    const int v[12] = {0, 0, 1, 1, 0, 1, 1, 0, 2, 2, 0, 0};
    const Components c =
        connectedComponents(4, 3, [&](int64_t a, int64_t b) { return v[a] == v[b]; });
    EXPECT_EQ(c.count, 4);
    EXPECT_EQ(c.labels[0], 0);
    EXPECT_EQ(c.labels[2], 1);
    EXPECT_EQ(c.labels[8], 3);
    EXPECT_EQ(c.labels[7], c.labels[11]);
    EXPECT_EQ(c.sizes[0], 3);
    int64_t total = 0;
    for (auto s : c.sizes) total += s;
    EXPECT_EQ(total, 12);
}

TEST(Components, EightConnectivityJoinsDiagonals) {
    const int v[4] = {1, 0, 0, 1};
    auto same = [&](int64_t a, int64_t b) { return v[a] == v[b]; };
    EXPECT_EQ(connectedComponents(2, 2, same, Connectivity::Four).count, 4);
    EXPECT_EQ(connectedComponents(2, 2, same, Connectivity::Eight).count, 2);
}

TEST(Components, ExcludedPixelsGetMinusOne) {
    ComponentLabeler labeler(3, 1);
    const Components c =
        labeler.label([](int64_t i) { return i != 1; }, [](int64_t, int64_t) { return true; });
    EXPECT_EQ(c.count, 2);
    EXPECT_EQ(c.labels[1], -1);
}

TEST(Components, ASnakeIsOneComponent) {
    // A serpentine path forces many unions across rows.
    const int w = 50, h = 50;
    std::vector<int> v(size_t(w * h), 0);
    for (int y = 0; y < h; y += 2)
        for (int x = 0; x < w; ++x) v[size_t(y * w + x)] = 1;
    for (int y = 1; y < h; y += 2) v[size_t(y * w + ((y / 2) % 2 ? 0 : w - 1))] = 1;
    const Components c = connectedComponents(
        w, h, [&](int64_t a, int64_t b) { return v[size_t(a)] == v[size_t(b)]; });
    EXPECT_EQ(c.labels[0], c.labels[size_t((h - 2) * w)]);
}

Image noisy(int w, int h, double sigma, uint64_t seed, const Image* base = nullptr) {
    Image img(w, h, 3);
    Rng rng(seed);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const float b = base
                                    ? base->at(x, y, c)
                                    : float(0.5 + 0.3 * std::sin(x * 0.2 + c) * std::cos(y * 0.15));
                img.at(x, y, c) = b + float(sigma * rng.normal());
            }
    return img;
}

TEST(Metrics, PsnrOfKnownNoise) {
    const Image a = noisy(64, 64, 0.0, 1);
    const Image b = noisy(64, 64, 0.01, 2, &a);
    // MSE ~ 1e-4 -> 40 dB.
    EXPECT_NEAR(psnr(a, b), 40.0, 0.3);
    EXPECT_TRUE(std::isinf(psnr(a, a)));
}

TEST(Metrics, SsimIsOneForIdenticalAndDropsWithNoise) {
    const Image a = noisy(64, 64, 0.0, 1);
    EXPECT_NEAR(ssim(a, a), 1.0, 1e-6);
    const double small = ssim(a, noisy(64, 64, 0.01, 3, &a));
    const double large = ssim(a, noisy(64, 64, 0.1, 4, &a));
    EXPECT_LT(small, 1.0);
    EXPECT_GT(small, large);
    EXPECT_GT(large, 0.0);
}

// A mask restricts each metric to its pixels: noise only outside the mask is not seen.
TEST(Metrics, AMaskRestrictsEveryMetricToItsPixels) {
    const Image a = noisy(64, 64, 0.0, 1);
    Image b = a;
    std::vector<uint8_t> mask(64 * 64, 0);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            if (x < 32)
                mask[size_t(y) * 64 + size_t(x)] = 1;
            else
                b.at(x, y, 0) += 0.3f;
        }
    EXPECT_EQ(meanSquaredError(a, b, mask), 0.0);
    EXPECT_GT(meanSquaredError(a, b), 0.0);
    EXPECT_TRUE(std::isinf(psnr(a, b, 1.0, mask)));
    // SSIM's windows reach across the mask's edge, so the masked mean is below 1 but far above
    // the unmasked one.
    EXPECT_GT(ssim(a, b, 1.0, 1, mask), ssim(a, b, 1.0, 1));
    EXPECT_EQ(meanSquaredError(a, b, std::vector<uint8_t>(64 * 64, 0)), 0.0);  // none selected
    EXPECT_THROW(psnr(a, b, 1.0, std::vector<uint8_t>(5, 1)), InputError);
}

TEST(Metrics, RejectMismatchedImages) {
    Image a(4, 4, 3), b(4, 5, 3), g(4, 4, 1);
    EXPECT_THROW(psnr(a, b), InputError);
    EXPECT_THROW(ssim(a, g), InputError);
}

}  // namespace
}  // namespace appear
