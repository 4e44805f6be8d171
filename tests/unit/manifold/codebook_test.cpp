#include <appear/manifold/codebook.h>

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

double mse(const ScalarCodebook& cb, const std::vector<float>& v) {
    double s = 0;
    for (float x : v) {
        const double d = cb.value(cb.code(x)) - x;
        s += d * d;
    }
    return s / double(v.size());
}

std::vector<float> gaussian(uint64_t seed, size_t n, double sigma) {
    Rng rng(seed);
    std::vector<float> v(n);
    for (float& x : v) x = float(sigma * rng.normal());
    return v;
}

CodebookPrior noPrior() {
    CodebookPrior p;
    p.uniformShare = 0;
    return p;
}

TEST(ScalarCodebook, LloydPutsOneLevelOnEachClusterAndWeightsMoveIt) {
    std::vector<float> v, w;
    for (int i = 0; i < 100; ++i)
        v.push_back(float(-2.0 + 0.001 * i)), v.push_back(float(5.0 + 0.001 * i));
    const ScalarCodebook cb = ScalarCodebook::fit(v, {}, 1, noPrior());
    ASSERT_EQ(cb.levels().size(), 2u);
    EXPECT_NEAR(cb.levels()[0], -2.0 + 0.0495, 1e-4);
    EXPECT_NEAR(cb.levels()[1], 5.0 + 0.0495, 1e-4);
    // Three points in one cell, the last weighted 8x: the level is the weighted mean.
    const std::vector<float> x = {0.0f, 1.0f, 2.0f, 100.0f}, wx = {1.0f, 1.0f, 8.0f, 1.0f};
    const ScalarCodebook weighted = ScalarCodebook::fit(x, wx, 1, noPrior());
    EXPECT_NEAR(weighted.levels()[0], (0 + 1 + 16) / 10.0, 1e-6);
    EXPECT_NEAR(weighted.levels()[1], 100.0, 1e-6);
}

TEST(ScalarCodebook, OnAPeakedDistributionItBeatsAUniformQuantiserOnNewSamples) {
    // Trained on one draw, scored on another: fewer large errors in the dense middle outweigh
    // coarser tails.
    const std::vector<float> train = gaussian(1, 20000, 1.0), test = gaussian(2, 20000, 1.0);
    for (int bits : {2, 3, 4}) {
        const ScalarCodebook lloyd = ScalarCodebook::fit(train, {}, bits, noPrior());
        const float lo = *std::min_element(train.begin(), train.end()),
                    hi = *std::max_element(train.begin(), train.end());
        std::vector<double> uniform(size_t(1) << bits);
        for (size_t k = 0; k < uniform.size(); ++k)
            uniform[k] = lo + (hi - lo) * double(k) / double(uniform.size() - 1);
        const double gain = mse(ScalarCodebook(uniform), test) / mse(lloyd, test);
        EXPECT_GT(gain, 1.5) << bits << " bits";
    }
    // Max's optimum for a unit Gaussian at 2 bits: levels +-0.4528, +-1.510; MSE 0.1175.
    const ScalarCodebook two = ScalarCodebook::fit(train, {}, 2, noPrior());
    EXPECT_NEAR(two.levels()[2], 0.4528, 0.03);
    EXPECT_NEAR(two.levels()[3], 1.510, 0.05);
    EXPECT_NEAR(mse(two, test), 0.1175, 0.006);
}

TEST(ScalarCodebook, ThePriorKeepsLevelsWhereTheTrainingSamplesWereSparse) {
    // 99% of the mass near 0, 1% near 10: without the prior nearly every level sits at 0 and a
    // new value at 6 is coded far off; with it some levels are spread over the range.
    std::vector<float> v = gaussian(3, 9900, 0.1);
    for (int i = 0; i < 100; ++i) v.push_back(10.0f);
    const ScalarCodebook bare = ScalarCodebook::fit(v, {}, 3, noPrior());
    const ScalarCodebook prior = ScalarCodebook::fit(v, {}, 3);
    EXPECT_GT(std::abs(bare.value(bare.code(6.0)) - 6.0), 2.5);
    EXPECT_LT(std::abs(prior.value(prior.code(6.0)) - 6.0), 1.0);
}

TEST(ScalarCodebook, HardInputsCodeToLevelsAndBadLevelsAreRefused) {
    const std::vector<float> v = {1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN(),
                                  std::numeric_limits<float>::infinity(), 3.0f};
    const ScalarCodebook cb = ScalarCodebook::fit(v, {}, 2, noPrior());
    for (double l : cb.levels()) EXPECT_TRUE(std::isfinite(l));
    EXPECT_EQ(cb.code(std::numeric_limits<double>::quiet_NaN()), 0);
    EXPECT_EQ(cb.code(-1e30), 0);
    EXPECT_EQ(cb.code(1e30), 3);
    // Nothing usable: all levels at 0, still 2^bits of them.
    const ScalarCodebook none =
        ScalarCodebook::fit(std::vector<float>{std::numeric_limits<float>::quiet_NaN()}, {}, 3);
    EXPECT_EQ(none.levels(), std::vector<double>(8, 0.0));
    // One distinct value: every level at it, and it is reproduced.
    const ScalarCodebook one = ScalarCodebook::fit(std::vector<float>(50, 0.25f), {}, 4);
    EXPECT_DOUBLE_EQ(one.value(one.code(0.25)), 0.25);
    EXPECT_THROW(ScalarCodebook(std::vector<double>{0, 1, 2}), InputError);
    EXPECT_THROW(ScalarCodebook(std::vector<double>{1, 0}), InputError);
    EXPECT_THROW(ScalarCodebook(std::vector<double>{0, std::numeric_limits<double>::infinity()}),
                 InputError);
    EXPECT_THROW(ScalarCodebook::fit(v, {}, 0), InputError);
    EXPECT_THROW(ScalarCodebook::fit(v, {}, 17), InputError);
    EXPECT_THROW(ScalarCodebook::fit(v, std::vector<float>{1.0f}, 2), InvariantError);
}

TEST(ScalarCodebook, TheGridLookupGivesTheNearestLevelEverywhere) {
    // Against brute force over levels that are dense in places and repeated in others, at random
    // values, at every threshold and at the levels themselves.
    std::vector<double> levels;
    Rng rng(5);
    for (int k = 0; k < 64; ++k)
        levels.push_back(k < 40 ? 0.001 * k : k < 44 ? 0.5 : std::pow(double(k - 43), 2.0));
    const ScalarCodebook cb(levels);
    auto brute = [&](double v) {
        size_t best = 0;
        for (size_t k = 1; k < levels.size(); ++k)
            if (v >= 0.5 * (levels[k - 1] + levels[k])) best = k;
        return best;
    };
    std::vector<double> probes = levels;
    for (size_t k = 0; k + 1 < levels.size(); ++k)
        probes.push_back(0.5 * (levels[k] + levels[k + 1]));
    for (int i = 0; i < 20000; ++i) probes.push_back(-10 + 450 * rng.uniformDouble());
    for (double v : probes) ASSERT_EQ(cb.code(v), brute(v)) << v;
    EXPECT_DOUBLE_EQ(cb.value(cb.code(0.5)), 0.5);
}

TEST(ConditionalCodebooks, ADenseCellGetsItsOwnLevelsAndASparseOneThePooled) {
    // Cell 0: many samples near 0 with spread 0.1; cell 1: three samples. Cell 0's levels follow
    // its own spread; cell 1 falls back to the codebook of all samples.
    std::vector<float> v = gaussian(4, 4000, 0.1);
    std::vector<uint16_t> first(v.size(), 0);
    for (float x : {7.0f, 8.0f, 9.0f}) v.push_back(x), first.push_back(1);
    const std::vector<ScalarCodebook> given = fitGiven(first, 2, v, {}, 2, noPrior());
    ASSERT_EQ(given.size(), 2u);
    EXPECT_LT(given[0].levels().back(), 0.5);
    EXPECT_EQ(given[1].levels(), ScalarCodebook::fit(v, {}, 2, noPrior()).levels());
    EXPECT_THROW(fitGiven(std::vector<uint16_t>(3, 0), 1, v, {}, 2), InvariantError);
}

}  // namespace
}  // namespace appear
