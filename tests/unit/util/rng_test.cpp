#include <appear/util/rng.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace appear {
namespace {

TEST(Rng, SameSeedSameSequence) {
    Rng a(42), b(42), c(43);
    bool anyDifferent = false;
    for (int i = 0; i < 1000; ++i) {
        const uint32_t va = a.nextU32();
        EXPECT_EQ(va, b.nextU32());
        anyDifferent |= va != c.nextU32();
    }
    EXPECT_TRUE(anyDifferent);
}

TEST(Rng, KnownFirstValuesPinTheAlgorithm) {
    // PCG32 reference: seed 42, stream 54 (pcg32-global demo) starts 0xa15c02b7, 0x7b47f409.
    Rng r(42, 54);
    EXPECT_EQ(r.nextU32(), 0xa15c02b7u);
    EXPECT_EQ(r.nextU32(), 0x7b47f409u);
}

TEST(Rng, UniformsStayInRangeWithTheRightMean) {
    Rng r(7);
    double sum = 0, sumD = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const float f = r.uniformFloat();
        const double d = r.uniformDouble();
        ASSERT_GE(f, 0.0f);
        ASSERT_LT(f, 1.0f);
        ASSERT_GE(d, 0.0);
        ASSERT_LT(d, 1.0);
        sum += f;
        sumD += d;
    }
    EXPECT_NEAR(sum / n, 0.5, 0.005);
    EXPECT_NEAR(sumD / n, 0.5, 0.005);
}

TEST(Rng, UniformIntIsUnbiasedOverSmallBounds) {
    Rng r(3);
    std::vector<int> counts(7, 0);
    const int n = 70000;
    for (int i = 0; i < n; ++i) {
        const uint32_t k = r.uniformInt(7);
        ASSERT_LT(k, 7u);
        counts[k]++;
    }
    for (int c : counts) EXPECT_NEAR(c, n / 7, 400);
}

TEST(Rng, NormalHasUnitVarianceAndIsFinite) {
    Rng r(11);
    double s = 0, s2 = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double v = r.normal();
        ASSERT_TRUE(std::isfinite(v));
        s += v;
        s2 += v * v;
    }
    EXPECT_NEAR(s / n, 0.0, 0.01);
    EXPECT_NEAR(s2 / n, 1.0, 0.02);
}

}  // namespace
}  // namespace appear
