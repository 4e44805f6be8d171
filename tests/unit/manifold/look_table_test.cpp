// A look table evaluated on demand against the one built whole: the same values bit for bit,
// at a fraction of the evaluations for an image of few colours, from concurrent applications.
#include <appear/manifold/look_table.h>

#include <cmath>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "synthetic_manifold.h"

#include <appear/manifold/reduce.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

namespace appear {
namespace {

const Manifold& curve() {
    return test::helixCurve();
}

// n packed RGB pixels: colours near a few bases (a photograph's clusters), plus hard values.
std::vector<float> clustered(size_t n, uint64_t seed) {
    Rng rng(seed);
    const float bases[3][3] = {{0.6f, 0.3f, 0.1f}, {0.1f, 0.4f, 0.2f}, {0.8f, 0.8f, 0.7f}};
    std::vector<float> px(3 * n);
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c)
            px[3 * i + size_t(c)] = bases[i % 3][c] * float(0.8 + 0.4 * rng.uniformDouble());
    px[0] = NAN, px[4] = INFINITY, px[8] = -1, px[9] = 40;  // NaN, Inf, below 0, beyond the shaper
    return px;
}

TEST(LookTableOnDemand, GivesTheWholeTablesValuesEvaluatingOnlyTheNodesItNeeds) {
    LookParams p;
    p.strength = 0.7;
    p.radius = 10;
    const ManifoldLook look(curve(), p);
    const int size = 33;
    const PackedLookTable whole(tabulateLook(look, HdrShaper{}, size, 2));
    const PackedLookTable lazy = PackedLookTable::onDemand(look, HdrShaper{}, size);
    EXPECT_EQ(lazy.nodesEvaluated(), 0u);
    std::vector<float> a = clustered(20000, 3), b = a;
    whole.apply(a.data(), a.size() / 3, 3, 2);
    lazy.apply(b.data(), b.size() / 3, 3, 2);
    EXPECT_EQ(a, b);  // the same nodes, the same interpolation: identical floats
    const size_t first = lazy.nodesEvaluated();
    EXPECT_GT(first, 0u);
    EXPECT_LT(first, size_t(size) * size * size / 4);
    // The same colours again: nothing new to evaluate.
    std::vector<float> c = clustered(20000, 3);
    lazy.apply(c.data(), c.size() / 3, 3, 2);
    EXPECT_EQ(lazy.nodesEvaluated(), first);
    EXPECT_EQ(c, a);
}

TEST(LookTableOnDemand, ConcurrentApplicationsAgreeWithTheWholeTable) {
    LookParams p;
    p.strength = 1.0;
    const ManifoldLook look(curve(), p);
    const PackedLookTable whole(tabulateLook(look, HdrShaper{}, 17, 2));
    const PackedLookTable lazy = PackedLookTable::onDemand(look, HdrShaper{}, 17);
    std::vector<std::vector<float>> inputs, outputs;
    for (uint64_t s = 0; s < 4; ++s) inputs.push_back(clustered(5000, 10 + s));
    outputs = inputs;
    std::vector<std::thread> threads;
    for (auto& o : outputs)
        threads.emplace_back([&lazy, &o] { lazy.apply(o.data(), o.size() / 3, 3, 1); });
    for (auto& t : threads) t.join();
    for (size_t k = 0; k < inputs.size(); ++k) {
        whole.apply(inputs[k].data(), inputs[k].size() / 3, 3, 1);
        EXPECT_EQ(inputs[k], outputs[k]) << k;
        for (float v : outputs[k]) ASSERT_TRUE(std::isfinite(v));
    }
}

}  // namespace
}  // namespace appear
