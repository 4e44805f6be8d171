#include <appear/balance/confidence_calibration.h>

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

// Known answer: the three least confident estimates are the bad ones (10 degrees), the others
// good (1 degree): below 0.3 every bad one and no good one falls back, J = 1. The means follow.
TEST(ConfidenceCalibration, FindsTheThresholdThatSeparatesBadEstimatesFromGoodOnes) {
    const std::vector<double> confidence = {0.05, 0.5, 0.1, 0.3, 0.2};
    const std::vector<double> onManifold = {10, 1, 10, 1, 10};
    const std::vector<double> baseline = {3, 4, 3, 4, 3};
    const ConfidenceThreshold t = calibrateConfidence(confidence, onManifold, baseline);
    EXPECT_DOUBLE_EQ(t.threshold, 0.3);
    EXPECT_DOUBLE_EQ(t.separation, 1.0);
    EXPECT_EQ(t.good, 2);
    EXPECT_EQ(t.bad, 3);
    EXPECT_DOUBLE_EQ(t.meanOnManifold, 32.0 / 5);
    EXPECT_DOUBLE_EQ(t.meanBaseline, 17.0 / 5);
    EXPECT_DOUBLE_EQ(t.meanWithFallback, 11.0 / 5);
    EXPECT_DOUBLE_EQ(t.fallbackShare, 0.6);
    EXPECT_EQ(errorsWithFallback(confidence, onManifold, baseline, t.threshold),
              (std::vector<double>{3, 1, 3, 1, 3}));
}

// Overlapping classes: below 0.6 all three bad estimates and one good one fall back (J = 2/3),
// beating below 0.2 (J = 1/3); all good or all bad: nothing to separate, threshold 0; the good
// error is a parameter; ties move together.
TEST(ConfidenceCalibration, OverlapsAllGoodAllBadAndTies) {
    const std::vector<double> c = {0.1, 0.3, 0.2, 0.6, 0.7, 0.35};
    const std::vector<double> e = {5, 5, 1, 1, 1, 5};  // bad at 0.1, 0.3, 0.35; good at 0.2, ...
    const ConfidenceThreshold t = calibrateConfidence(c, e, e);
    EXPECT_DOUBLE_EQ(t.threshold, 0.6);
    EXPECT_NEAR(t.separation, 1.0 - 1.0 / 3, 1e-12);
    const std::vector<double> ones(6, 1.0), fives(6, 5.0);
    EXPECT_DOUBLE_EQ(calibrateConfidence(c, ones, fives).threshold, 0.0);
    EXPECT_DOUBLE_EQ(calibrateConfidence(c, fives, ones).threshold, 0.0);
    EXPECT_DOUBLE_EQ(calibrateConfidence(c, fives, ones, 6.0).bad, 0);
    const std::vector<double> tied = {0.2, 0.2, 0.6};
    const ConfidenceThreshold t2 =
        calibrateConfidence(tied, std::vector<double>{9, 1, 1}, std::vector<double>{2, 2, 2});
    EXPECT_DOUBLE_EQ(t2.threshold, 0.6) << "the bad and the good estimate at 0.2 move together";
    EXPECT_NEAR(t2.separation, 0.5, 1e-12);
}

TEST(ConfidenceCalibration, RefusesMismatchedEmptyAndNonFiniteScenes) {
    const std::vector<double> two = {0.1, 0.2}, three = {1, 2, 3};
    EXPECT_THROW(calibrateConfidence(two, three, three), InputError);
    EXPECT_THROW(calibrateConfidence({}, {}, {}), InputError);
    const std::vector<double> nan = {0.1, std::numeric_limits<double>::quiet_NaN()};
    EXPECT_THROW(calibrateConfidence(nan, two, two), InputError);
    EXPECT_THROW(errorsWithFallback(two, two, three, 0.5), InputError);
    EXPECT_THROW(calibrateConfidence(two, two, two, 0.0), InputError);
}

}  // namespace
}  // namespace appear
