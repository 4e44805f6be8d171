#include <appear/color/delta_e.h>
#include <appear/color/delta_e_fast.h>
#include <appear/util/rng.h>

#include <appear/color/reference_data.h>

#include <cmath>

#include <gtest/gtest.h>

namespace appear {
namespace {

TEST(DeltaE2000, MatchesSharmaWuDalalTableToTheFourPublishedDecimals) {
    int pair = 1;
    for (const Ciede2000TestPair& p : sharma2005TestPairs()) {
        // The table is rounded to 4 decimals, so a correct formula is within 5e-5 (< 1e-4).
        EXPECT_NEAR(deltaE2000(p.a, p.b), p.deltaE, 1e-4) << "pair " << pair;
        EXPECT_NEAR(deltaE2000(p.b, p.a), p.deltaE, 1e-4) << "pair " << pair << " swapped";
        ++pair;
    }
    EXPECT_EQ(pair, 35);
}

TEST(DeltaE2000, IdenticalColoursGiveZeroAndBlackWhiteIsOneHundred) {
    EXPECT_EQ(deltaE2000({50, 10, -10}, {50, 10, -10}), 0.0);
    EXPECT_EQ(deltaE2000({0, 0, 0}, {0, 0, 0}), 0.0);
    EXPECT_NEAR(deltaE2000({100, 0.005, -0.01}, {0, 0, 0}), 100.0, 1e-4);
}

TEST(DeltaE2000, HueDiscontinuityIsBoundedAsThePaperDescribes) {
    // Pairs 9-12: an infinitesimal change of b2 across the hue-mean discontinuity changes ΔE by
    // about 0.04 (the paper's observation), and the result stays finite on either side.
    const double below = deltaE2000({50, 2.49, -0.001}, {50, -2.49, 0.0010});
    const double above = deltaE2000({50, 2.49, -0.001}, {50, -2.49, 0.0011});
    EXPECT_TRUE(std::isfinite(below) && std::isfinite(above));
    EXPECT_NEAR(above - below, 0.0403, 0.001);
}

TEST(DeltaE2000, IsFiniteOnAchromaticAndExtremeInputs) {
    const Lab extremes[] = {{0, 0, 0},        {100, 0, 0}, {50, 0, 1e-12}, {50, -1e-12, 0},
                            {1e3, 300, -300}, {-10, 0, 0}, {50, 128, 128}};
    for (const Lab& a : extremes)
        for (const Lab& b : extremes) EXPECT_TRUE(std::isfinite(deltaE2000(a, b)));
}

TEST(DeltaE76, IsEuclidean) {
    EXPECT_DOUBLE_EQ(deltaE76({50, 0, 0}, {53, 4, 0}), 5.0);
}

}  // namespace
}  // namespace appear

namespace appear {
namespace {

TEST(DeltaE2000Fast, StaysWithinTwoThousandthsOfTheReference) {
    Rng rng(3);
    double worst = 0;
    auto check = [&](const Lab& x, const Lab& y) {
        const double ref = deltaE2000(x, y);
        const double fast =
            deltaE2000Fast(float(x.L), float(x.a), float(x.b), float(y.L), float(y.a), float(y.b));
        worst = std::max(worst, std::abs(ref - fast));
    };
    for (int i = 0; i < 200000; ++i) {
        const Lab x{100 * rng.uniformDouble(), 256 * rng.uniformDouble() - 128,
                    256 * rng.uniformDouble() - 128};
        // Near pairs (what a best-matching-unit search compares) and far pairs.
        const double r = i % 2 ? 5.0 : 100.0;
        const Lab y{x.L + r * (rng.uniformDouble() - 0.5), x.a + r * (rng.uniformDouble() - 0.5),
                    x.b + r * (rng.uniformDouble() - 0.5)};
        check(x, y);
    }
    for (const auto& p : sharma2005TestPairs()) check(p.a, p.b);
    check({50, 0, 0}, {50, 0, 0});
    check({50, 0, 0}, {60, 0, 0});
    EXPECT_LT(worst, 2e-3);
}

}  // namespace
}  // namespace appear
