#include <appear/manifold/two_nearest.h>

#include <vector>

#include <gtest/gtest.h>

#include <appear/util/rng.h>

namespace appear {
namespace {

struct Nodes {
    std::vector<float> L, a, b;
};

// n random nodes; with `twins`, every node after the first is a copy of the one before it half
// the time, so equal distances (ties) are common.
Nodes randomNodes(size_t n, Rng& rng, bool twins) {
    Nodes g;
    for (size_t k = 0; k < n; ++k) {
        if (twins && k > 0 && rng.uniformDouble() < 0.5) {
            g.L.push_back(g.L.back()), g.a.push_back(g.a.back()), g.b.push_back(g.b.back());
            continue;
        }
        g.L.push_back(float(100 * rng.uniformDouble()));
        g.a.push_back(float(200 * rng.uniformDouble() - 100));
        g.b.push_back(float(200 * rng.uniformDouble() - 100));
    }
    return g;
}

// The SSE2 kernel and the scalar scan agree exactly, ties included, for every node count
// around the kernel's width of 4 (the remainder loops) and on random colours.
TEST(TwoNearest, TheSse2KernelEqualsTheScalarScanTiesIncluded) {
    Rng rng(11);
    std::vector<float> scratch;
    int ties = 0;
    for (bool twins : {false, true})
        for (size_t n : {size_t(1), size_t(2), size_t(3), size_t(4), size_t(5), size_t(7),
                         size_t(8), size_t(9), size_t(128), size_t(131)}) {
            const Nodes g = randomNodes(n, rng, twins);
            for (int q = 0; q < 200; ++q) {
                const float qL = float(100 * rng.uniformDouble()),
                            qa = float(200 * rng.uniformDouble() - 100),
                            qb = float(200 * rng.uniformDouble() - 100);
                const TwoNearest s =
                    twoNearestScalar(g.L.data(), g.a.data(), g.b.data(), n, qL, qa, qb);
                const TwoNearest v =
                    twoNearestSse2(g.L.data(), g.a.data(), g.b.data(), n, qL, qa, qb, scratch);
                ASSERT_EQ(v.first, s.first) << "n " << n << " query " << q;
                ASSERT_EQ(v.second, s.second) << "n " << n << " query " << q;
                ASSERT_EQ(v.firstDistance, s.firstDistance);
                ASSERT_EQ(v.secondDistance, s.secondDistance);
                ties += n > 1 && s.firstDistance == s.secondDistance;
            }
        }
    EXPECT_GT(ties, 0) << "the twin nodes should have produced ties";
}

TEST(TwoNearest, KnownNearestAndOneNode) {
    const std::vector<float> L = {0, 10, 20, 10}, a = {0, 0, 0, 0}, b = {0, 0, 0, 0};
    std::vector<float> scratch;
    const TwoNearest t = twoNearestSse2(L.data(), a.data(), b.data(), 4, 11, 0, 0, scratch);
    EXPECT_EQ(t.first, 1);   // 10 (the first of the two at distance 1)
    EXPECT_EQ(t.second, 3);  // the tie, at the larger index
    EXPECT_EQ(t.firstDistance, 1.0f);
    const TwoNearest one = twoNearestScalar(L.data(), a.data(), b.data(), 1, 5, 0, 0);
    EXPECT_EQ(one.first, 0);
    EXPECT_EQ(one.second, 0);
    EXPECT_EQ(one.secondDistance, 25.0f);
}

}  // namespace
}  // namespace appear
