#include <gtest/gtest.h>

#include <appear/subspace/alignment_graph.h>
#include <appear/subspace/flow.h>
#include <appear/util/error.h>

#include "textured_lab.h"

using namespace appear;

TEST(MinPooledDistance, ZeroForIdenticalAndSmallShifts) {
    const Image a = test::texturedLab(48, 48, 3);
    EXPECT_DOUBLE_EQ(minPooledDistance(a.view(), a.view(), 1), 0.0);
    Flow shift(48, 48);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) shift.set(x, y, 1, 0);
    const Image b = warpByFlow(a.view(), shift);
    // A 1 px shift is within the pooling of s = 1 (the pair y = 0, z = -1 matches exactly)...
    EXPECT_LT(minPooledDistance(a.view(), b.view(), 1), 1e-4);
    // ... but not without pooling; and the distance is symmetric.
    const double d0 = minPooledDistance(a.view(), b.view(), 0);
    EXPECT_GT(d0, 0.5);  // ΔE
    EXPECT_NEAR(d0, minPooledDistance(b.view(), a.view(), 0), 1e-9);
    EXPECT_THROW(minPooledDistance(a.view(), test::texturedLab(40, 48, 3).view(), 1),
                 InvariantError);  // canvases have one size: a caller's bug
}

TEST(MinPooledDistance, GrowsWithAppearanceDifference) {
    const Image a = test::texturedLab(32, 32, 4), b = test::texturedLab(32, 32, 5);
    EXPECT_GT(minPooledDistance(a.view(), b.view(), 1),
              minPooledDistance(a.view(), a.view(), 1) + 5.0);  // ΔE
}

TEST(AlignmentGraph, ChainPicksTheMiddleAndShortcutsThroughNeighbours) {
    // Five images on a line: neighbours are 1 apart, far pairs much further (a poor direct match).
    std::vector<std::vector<double>> d(5, std::vector<double>(5));
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            d[size_t(i)][size_t(j)] = i == j                 ? 0
                                      : std::abs(i - j) == 1 ? 1.0
                                                             : 10.0 * std::abs(i - j);
    const AlignmentGraph g = buildAlignmentGraph(d, 0.1);
    EXPECT_EQ(g.reference, 2);
    EXPECT_EQ(g.pathToReference(0), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(g.pathToReference(4), (std::vector<int>{4, 3, 2}));
    EXPECT_EQ(g.parent[2], -1);
    EXPECT_NEAR(g.pathLength[0], 2.2, 1e-12);
}

TEST(AlignmentGraph, EpsilonPrefersDirectEdgesOnTies) {
    // Direct 0-2 costs 2, via 1 costs 1 + 1: equal without ε, the direct edge wins with it.
    std::vector<std::vector<double>> d = {{0, 1, 2}, {1, 0, 1}, {2, 1, 0}};
    const AlignmentGraph g = buildAlignmentGraph(d, 0.1);
    EXPECT_EQ(g.reference, 1);
    const AlignmentGraph h = buildAlignmentGraph({{0, 1, 1.9}, {1, 0, 5}, {1.9, 5, 0}}, 0.1);
    EXPECT_EQ(h.pathToReference(1), (std::vector<int>{1, 0}));
}

TEST(AlignmentGraph, OneImageAndBadMatrices) {
    const AlignmentGraph g = buildAlignmentGraph({{0}});
    EXPECT_EQ(g.reference, 0);
    EXPECT_EQ(g.pathToReference(0), std::vector<int>{0});
    EXPECT_THROW(buildAlignmentGraph({}), InvariantError);
    EXPECT_THROW(buildAlignmentGraph({{0, 1}, {2, 0}}), InputError);
    EXPECT_THROW(buildAlignmentGraph({{0, -1}, {-1, 0}}), InputError);
    EXPECT_THROW(buildAlignmentGraph({{0, 1}}), InvariantError);
    EXPECT_THROW(buildAlignmentGraph({{0, NAN}, {NAN, 0}}), InputError);
}
