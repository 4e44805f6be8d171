#include <gtest/gtest.h>

#include <cmath>

#include <appear/subspace/suggest.h>
#include <appear/util/error.h>

using namespace appear;

namespace {

// A subspace by hand: eigenvalues 4, 1, 0.25 of a total 6 (so 70% needs the first two).
Subspace handMade() {
    Subspace s;
    s.resolution = 2;
    s.mean.assign(20, 0.5f);
    s.eigenvalues = {4, 1, 0.25};
    s.totalVariance = 6;
    for (int j = 0; j < 3; ++j) {
        s.basis.emplace_back(20, 0.0f);
        s.basis.back()[size_t(j)] = 1;
    }
    s.coordinates = {
        {2, 0, 0}, {0, -1.5f, 0}, {-1, 0.5f, 0.1f}};  // whitened norms over 2 dims: 1, 1.5, ~0.707
    return s;
}

}  // namespace

TEST(Suggest, DirectionsCoverTheVarianceShare) {
    const Subspace s = handMade();
    EXPECT_EQ(suggestionDirections(s, 0.5), 1);  // 4 / 6 = 67%
    EXPECT_EQ(suggestionDirections(s, 0.7), 2);  // 5 / 6 = 83%
    EXPECT_EQ(suggestionDirections(s, 1.0), 3);
    Subspace empty = s;
    empty.basis.clear(), empty.eigenvalues.clear();
    EXPECT_EQ(suggestionDirections(empty, 0.7), 0);
}

TEST(Suggest, PointsLieOnTheSphereOfTheMostExtremeTrainingImage) {
    const Subspace s = handMade();
    const std::vector<float> q = {0, 0, 0.2f};
    const std::vector<Suggestion> sg = suggest(s, q);
    ASSERT_EQ(sg.size(), 4u);  // two directions, both ways
    for (const Suggestion& g : sg) {
        const double z0 = g.coordinates[0] / 2.0, z1 = g.coordinates[1] / 1.0;
        EXPECT_NEAR(std::sqrt(z0 * z0 + z1 * z1), 1.5, 1e-5);  // ρ = 1.5
        EXPECT_FLOAT_EQ(g.coordinates[2], 0.2f);               // beyond n_d: the query's
    }
    EXPECT_NEAR(sg[0].step, -1.5, 1e-9);
    EXPECT_NEAR(sg[1].step, 1.5, 1e-9);
}

TEST(Suggest, AQueryOutsideTheSphereGetsOnlyTheLinesThatMeetIt) {
    const Subspace s = handMade();
    SuggestionParams p;
    p.radiusScale = 1.0;
    // z = (0, 3): along direction 0 the line z1 = 3 misses the sphere of radius 1.5; along
    // direction 1 it crosses it twice.
    const std::vector<Suggestion> sg = suggest(s, {0, 3, 0}, p);
    ASSERT_EQ(sg.size(), 2u);
    for (const Suggestion& g : sg) EXPECT_EQ(g.direction, 1);
    EXPECT_THROW(suggest(s, {0, 0}), InputError);
    p.varianceShare = 0;
    EXPECT_THROW(suggest(s, {0, 0, 0}, p), InputError);
}
