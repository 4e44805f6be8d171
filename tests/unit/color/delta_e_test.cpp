#include <appear/color/delta_e.h>
#include <appear/color/delta_e_batch.h>
#include <appear/color/delta_e_fast.h>
#include <appear/util/rng.h>

#include "fixtures/reference_data.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "measured_property.h"

namespace appear {
namespace {

TEST(DeltaE2000, MatchesSharmaWuDalalTableToTheFourPublishedDecimals) {
    int pair = 1;
    double maxError = 0;
    for (const Ciede2000TestPair& p : sharma2005TestPairs()) {
        // The table is rounded to 4 decimals, so a correct formula is within 5e-5 (< 1e-4).
        EXPECT_NEAR(deltaE2000(p.a, p.b), p.deltaE, 1e-4) << "pair " << pair;
        EXPECT_NEAR(deltaE2000(p.b, p.a), p.deltaE, 1e-4) << "pair " << pair << " swapped";
        maxError = std::max({maxError, std::fabs(deltaE2000(p.a, p.b) - p.deltaE),
                             std::fabs(deltaE2000(p.b, p.a) - p.deltaE)});
        ++pair;
    }
    EXPECT_EQ(pair, 35);
    // What the report (scripts/report) shows from this test's JSON output.
    RecordProperty("pairs", pair - 1);
    recordMeasured("max_error", maxError);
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

namespace appear {
namespace {

// The batch against deltaE2000Fast pair by pair: random colours around a query (near and far,
// in and beyond the CIELAB ranges of HDR input), achromatic ones, hues opposite to the query's
// and exactly the query; counts that are not multiples of the 64-colour block. Where the two
// differ by more than a ten-thousandth (hues more than 150 degrees apart, where deltaE2000Fast
// takes its mean hue from approximate angles), the batch is the nearer to deltaE2000.
TEST(DeltaE2000FastBatch, EqualsThePairwiseFunctionWithinATenThousandth) {
    Rng rng(11);
    double worst = 0, worstLoss = 0;
    int beyond = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const float qL =
            float(trial % 7 == 0 ? 300 * rng.uniformDouble() : 100 * rng.uniformDouble());
        const float qa = float(256 * rng.uniformDouble() - 128),
                    qb = float(256 * rng.uniformDouble() - 128);
        const size_t n = size_t(1 + rng.uniformInt(300));
        std::vector<float> L(n), a(n), b(n), chroma(n), out(n);
        for (size_t k = 0; k < n; ++k) {
            const double r = k % 3 == 0 ? 4.0 : 150.0;
            L[k] = float(qL + r * (rng.uniformDouble() - 0.5));
            a[k] = float(qa + r * (rng.uniformDouble() - 0.5));
            b[k] = float(qb + r * (rng.uniformDouble() - 0.5));
            if (k % 17 == 0) a[k] = b[k] = 0;                           // achromatic
            if (k % 19 == 0) a[k] = -qa, b[k] = -qb;                    // the opposite hue
            if (k % 23 == 0) a[k] = -0.999f * qa, b[k] = -1.001f * qb;  // almost opposite
            if (k % 29 == 0) L[k] = qL, a[k] = qa, b[k] = qb;           // the query itself
            chroma[k] = std::sqrt(a[k] * a[k] + b[k] * b[k]);
        }
        const float smallest = deltaE2000FastBatch(qL, qa, qb, L.data(), a.data(), b.data(),
                                                   chroma.data(), n, out.data());
        float expectedSmallest = INFINITY;
        for (size_t k = 0; k < n; ++k) {
            const float one = deltaE2000Fast(qL, qa, qb, L[k], a[k], b[k]);
            const double ref = deltaE2000({qL, qa, qb}, {L[k], a[k], b[k]});
            ASSERT_TRUE(std::isfinite(out[k])) << k;
            const double apart = std::abs(out[k] - one);
            if (apart > 1e-4) {
                ++beyond;
                worstLoss = std::max(worstLoss, std::abs(out[k] - ref) - std::abs(one - ref));
            }
            worst = std::max(worst, apart);
            expectedSmallest = std::min(expectedSmallest, out[k]);
        }
        EXPECT_EQ(smallest, expectedSmallest);
    }
    EXPECT_LT(worst, 1e-3);      // half the fast function's own error bound
    EXPECT_LT(worstLoss, 1e-5);  // never farther from deltaE2000 where they differ
    EXPECT_LT(beyond, 200);      // of 60,000 pairs, most of them beyond 150 degrees apart
    const float none =
        deltaE2000FastBatch(50, 0, 0, nullptr, nullptr, nullptr, nullptr, 0, nullptr);
    EXPECT_TRUE(std::isinf(none));
}

}  // namespace
}  // namespace appear
