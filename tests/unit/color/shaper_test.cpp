#include <appear/color/shaper.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

TEST(Shaper, RoundTripsOverTheWholeRangeAndClampsOutsideIt) {
    const HdrShaper s;
    EXPECT_DOUBLE_EQ(s.maxLinear(), 16.0);
    for (double x : {0.0, 1e-4, 0.003, 0.18, 0.5, 1.0, 1.5, 4.0, 15.9, 16.0})
        EXPECT_NEAR(s.decode(s.encode(x)), x, 1e-12 * std::max(1.0, x)) << x;
    EXPECT_DOUBLE_EQ(s.encode(1.0), 0.85);
    EXPECT_DOUBLE_EQ(s.encode(16.0), 1.0);
    EXPECT_DOUBLE_EQ(s.encode(1000.0), 1.0);
    EXPECT_DOUBLE_EQ(s.encode(-3.0), 0.0);
    EXPECT_DOUBLE_EQ(s.encode(std::numeric_limits<double>::quiet_NaN()), 0.0);
    // Monotonic and continuous at the knee.
    EXPECT_LT(s.encode(0.999999), s.encode(1.000001));
    EXPECT_NEAR(s.encode(0.999999), s.encode(1.000001), 1e-5);
}

TEST(Shaper, WithoutHighlightsItIsPlainLightness) {
    HdrShaper s;
    s.stops = 0;
    s.sdrFraction = 1;
    s.validate();
    EXPECT_NEAR(s.encode(0.18), 0.4949610, 1e-6);                       // L*(0.18) = 49.496
    EXPECT_NEAR(s.encode(0.001), 24389.0 / 27.0 * 0.001 / 100, 1e-12);  // the linear toe
    EXPECT_DOUBLE_EQ(s.encode(2.0), 1.0);
}

TEST(Shaper, RejectsInconsistentSettings) {
    HdrShaper s;
    s.stops = 17;
    EXPECT_THROW(s.validate(), InputError);
    s.stops = 4, s.sdrFraction = 1;
    EXPECT_THROW(s.validate(), InputError);
    s.stops = 0, s.sdrFraction = 0.5;
    EXPECT_THROW(s.validate(), InputError);
}

}  // namespace
}  // namespace appear
