#include <appear/balance/error_stats.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace appear {
namespace {

TEST(AngularErrorStats, MatchTheirDefinitionsOnAKnownSample) {
    // 1..8: mean 4.5, median 4.5, quartiles 2.75 / 6.25 -> trimean 4.5, best 25% (1, 2) 1.5,
    // worst 25% (7, 8) 7.5. A NaN is ignored.
    const AngularErrorStats s =
        summarizeAngularErrors({8, 1, 7, 2, 6, 3, 5, 4, std::numeric_limits<double>::quiet_NaN()});
    EXPECT_EQ(s.count, 8);
    EXPECT_DOUBLE_EQ(s.mean, 4.5);
    EXPECT_DOUBLE_EQ(s.median, 4.5);
    EXPECT_DOUBLE_EQ(s.trimean, 4.5);
    EXPECT_DOUBLE_EQ(s.best25, 1.5);
    EXPECT_DOUBLE_EQ(s.worst25, 7.5);
    EXPECT_DOUBLE_EQ(s.max, 8);
    const AngularErrorStats skew = summarizeAngularErrors({0, 0, 0, 10});
    EXPECT_DOUBLE_EQ(skew.median, 0);
    EXPECT_DOUBLE_EQ(skew.worst25, 10);
    EXPECT_EQ(summarizeAngularErrors({}).count, 0);
}

TEST(AngularErrorStats, TellMeanMedianAndTrimeanApartOnASkewedSample) {
    // 1 1 2 3 5 8 13 21 (a long tail, as angular errors have): mean 54 / 8 = 6.75; median at
    // 3.5 -> 3 + 0.5 (5 - 3) = 4; Q1 at 1.75 -> 1.75, Q3 at 5.25 -> 8 + 0.25 (13 - 8) = 9.25;
    // trimean (1.75 + 8 + 9.25) / 4 = 4.75; best 25% (1, 1) 1, worst 25% (13, 21) 17.
    const AngularErrorStats s = summarizeAngularErrors({13, 1, 21, 2, 8, 1, 5, 3});
    EXPECT_DOUBLE_EQ(s.mean, 6.75);
    EXPECT_DOUBLE_EQ(s.median, 4.0);
    EXPECT_DOUBLE_EQ(s.trimean, 4.75);
    EXPECT_DOUBLE_EQ(s.best25, 1.0);
    EXPECT_DOUBLE_EQ(s.worst25, 17.0);
    EXPECT_DOUBLE_EQ(s.max, 21.0);
}

}  // namespace
}  // namespace appear
