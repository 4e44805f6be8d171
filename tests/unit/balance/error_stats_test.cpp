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

}  // namespace
}  // namespace appear
