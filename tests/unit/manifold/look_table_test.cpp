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

// A later process takes the nodes an earlier one evaluated: it evaluates none of them again and
// gives the same floats, and a set from another look, size or damaged is refused whole.
TEST(LookTableOnDemand, AdoptsNodesOfAnEarlierRunAndRefusesForeignOnes) {
    LookParams p;
    p.strength = 0.7;
    const ManifoldLook look(curve(), p);
    const int size = 17;
    const PackedLookTable first = PackedLookTable::onDemand(look, HdrShaper{}, size);
    std::vector<float> a = clustered(20000, 5);
    first.apply(a.data(), a.size() / 3, 3, 2);
    const LookTableNodes kept = first.evaluatedNodes();
    ASSERT_EQ(kept.index.size(), first.nodesEvaluated());
    ASSERT_EQ(kept.value.size(), 3 * kept.index.size());

    const PackedLookTable later = PackedLookTable::onDemand(look, HdrShaper{}, size);
    ASSERT_TRUE(later.adoptNodes(kept));
    EXPECT_EQ(later.nodesEvaluated(), kept.index.size());
    std::vector<float> b = clustered(20000, 5);
    later.apply(b.data(), b.size() / 3, 3, 2);
    EXPECT_EQ(b, a);
    EXPECT_EQ(later.nodesEvaluated(), kept.index.size());  // nothing evaluated again
    // New colours still evaluate what they need, the same as a fresh table.
    std::vector<float> c = clustered(3000, 99);
    for (float& v : c) v = std::isfinite(v) ? 0.5f * v + 0.2f : v;
    std::vector<float> d = c;
    later.apply(c.data(), c.size() / 3, 3, 2);
    const PackedLookTable whole(tabulateLook(look, HdrShaper{}, size, 2));
    whole.apply(d.data(), d.size() / 3, 3, 2);
    EXPECT_EQ(c, d);

    LookParams other = p;
    other.strength = 0.7000001;
    const ManifoldLook otherLook(curve(), other);
    EXPECT_FALSE(PackedLookTable::onDemand(otherLook, HdrShaper{}, size).adoptNodes(kept, 64));
    EXPECT_FALSE(PackedLookTable::onDemand(look, HdrShaper{}, size + 2).adoptNodes(kept));
    LookTableNodes damaged = kept;
    damaged.value[1] = NAN;
    EXPECT_FALSE(PackedLookTable::onDemand(look, HdrShaper{}, size).adoptNodes(damaged));
    damaged = kept;
    std::swap(damaged.index[0], damaged.index[1]);  // not ascending
    EXPECT_FALSE(PackedLookTable::onDemand(look, HdrShaper{}, size).adoptNodes(damaged));
    damaged = kept;
    damaged.index.back() = uint32_t(size * size * size);  // out of range
    EXPECT_FALSE(PackedLookTable::onDemand(look, HdrShaper{}, size).adoptNodes(damaged));
    damaged = kept;
    damaged.value[3 * (kept.index.size() / 2)] += 0.25f;  // a changed value under a spot check
    EXPECT_FALSE(PackedLookTable::onDemand(look, HdrShaper{}, size)
                     .adoptNodes(damaged, int(kept.index.size())));
    const PackedLookTable refused = PackedLookTable::onDemand(look, HdrShaper{}, size);
    EXPECT_FALSE(refused.adoptNodes(damaged, int(kept.index.size())));
    EXPECT_EQ(refused.nodesEvaluated(), 0u);  // a refused set leaves the table as it was
}

}  // namespace
}  // namespace appear
