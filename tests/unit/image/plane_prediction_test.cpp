#include <appear/image/plane_prediction.h>

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

std::vector<uint16_t> randomCodes(size_t n, int bits, uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<uint16_t> c(n);
    for (uint16_t& v : c) v = uint16_t(rng() & ((uint32_t(1) << bits) - 1));
    return c;
}

TEST(PlanePrediction, RoundTripsExactlyAtEveryWidthAndShape) {
    const int shapes[][2] = {{1, 1}, {1, 9}, {9, 1}, {7, 5}, {64, 3}};
    for (int bits = 1; bits <= 16; ++bits)
        for (const auto& s : shapes) {
            const std::vector<uint16_t> codes =
                randomCodes(size_t(s[0]) * size_t(s[1]), bits, uint32_t(bits * 31 + s[0]));
            const std::vector<uint16_t> r = predictionResiduals(codes, s[0], s[1], bits);
            for (uint16_t v : r) ASSERT_LT(v, uint32_t(1) << bits);
            EXPECT_EQ(codesFromResiduals(r, s[0], s[1], bits), codes)
                << bits << " bits, " << s[0] << "x" << s[1];
        }
}

TEST(PlanePrediction, AHorizontalRampAndAConstantPlaneLeaveNothingBelowTheFirstRow) {
    const int w = 16, h = 4;
    std::vector<uint16_t> ramp(w * h), flat(w * h, 37);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) ramp[size_t(y * w + x)] = uint16_t(3 * x);
    const std::vector<uint16_t> r = predictionResiduals(ramp, w, h, 8);
    for (int x = 1; x < w; ++x) EXPECT_EQ(r[size_t(x)], 6) << "an error of +3 folds to 6";
    for (size_t i = w; i < r.size(); ++i) EXPECT_EQ(r[i], 0) << i;
    const std::vector<uint16_t> f = predictionResiduals(flat, w, h, 8);
    EXPECT_EQ(f[0], 74) << "the first code is predicted as 0";
    for (size_t i = 1; i < f.size(); ++i) EXPECT_EQ(f[i], 0) << i;
}

TEST(PlanePrediction, TheMedianFollowsAVerticalEdgeAndErrorsFoldBySign) {
    // Left half 10, right half 200: below the first row every code is predicted exactly, the
    // edge included (min/max of left and upper, not their mean).
    const int w = 8, h = 3;
    std::vector<uint16_t> edge(w * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) edge[size_t(y * w + x)] = x < 4 ? 10 : 200;
    const std::vector<uint16_t> r = predictionResiduals(edge, w, h, 8);
    for (size_t i = w; i < r.size(); ++i) EXPECT_EQ(r[i], 0) << i;
    // -1 folds to 1, and the error across the modulus wrap (255 then 0) is +1, folded to 2.
    EXPECT_EQ(predictionResiduals(std::vector<uint16_t>{5, 4}, 2, 1, 8)[1], 1);
    EXPECT_EQ(predictionResiduals(std::vector<uint16_t>{255, 0}, 2, 1, 8)[1], 2);
    EXPECT_EQ(predictionResiduals(std::vector<uint16_t>{0, 65535}, 2, 1, 16)[1], 1);
}

TEST(PlanePrediction, RefusesCodesWiderThanTheirBitsAndPlanesOfTheWrongSize) {
    EXPECT_THROW(predictionResiduals(std::vector<uint16_t>{0, 64}, 2, 1, 6), InputError);
    EXPECT_THROW(codesFromResiduals(std::vector<uint16_t>{0, 64}, 2, 1, 6), InputError);
    EXPECT_THROW(predictionResiduals(std::vector<uint16_t>{0, 1, 2}, 2, 2, 8), InputError);
    EXPECT_THROW(predictionResiduals(std::vector<uint16_t>{0}, 1, 1, 0), InputError);
    EXPECT_THROW(predictionResiduals(std::vector<uint16_t>{0}, 1, 1, 17), InputError);
    EXPECT_TRUE(predictionResiduals({}, 0, 0, 8).empty());
}

}  // namespace
}  // namespace appear
