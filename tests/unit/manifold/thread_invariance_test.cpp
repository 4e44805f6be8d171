// The thread count changes how fast, never what: reductions and baked tables at 1 and 2
// threads, compared bit for bit.
#include <vector>

#include <gtest/gtest.h>

#include "synthetic_manifold.h"

#include <appear/manifold/look_table.h>
#include <appear/manifold/reduce.h>
#include "fixtures/synthetic.h"

namespace appear {
namespace {

std::vector<float> nodeValues(const Manifold& m) {
    std::vector<float> v;
    for (const Rgb& c : m.nodes()) v.insert(v.end(), {float(c.r), float(c.g), float(c.b)});
    for (double d : m.density()) v.push_back(float(d));
    return v;
}

TEST(ThreadCount, ReductionsGiveTheSameManifoldAtOneAndTwoThreads) {
    for (ReductionMethod method : {ReductionMethod::Mds, ReductionMethod::Som})
        for (int dim : {1, 2}) {
            Histogram3 h(SourceSpace::LinearRgb, 16);
            const SyntheticShape shape =
                dim == 1 ? SyntheticShape::Helix : SyntheticShape::SwissRoll;
            for (const auto& s : syntheticColours(shape, 20000, true, 3)) h.add(s.rgb);
            DensityParams dp;
            dp.keepFraction = 1;
            const CompactColors colours = compactColors(h, dp);
            ReductionParams p;
            p.method = method, p.dim = dim;
            p.som.steps1D = p.som.steps2D = 400;
            const Manifold one = reduce(colours, p, 1), two = reduce(colours, p, 2);
            EXPECT_EQ(nodeValues(one), nodeValues(two)) << toString(method) << " " << dim << "D";
        }
}

TEST(ThreadCount, ABakedTableIsTheSameAtOneAndTwoThreads) {
    const Manifold& m = test::helixCurve();
    LookParams p;
    p.strength = 0.7;
    const ManifoldLook look(m, p);
    const LookTable one = tabulateLook(look, HdrShaper{}, 17, 1);
    const LookTable two = tabulateLook(look, HdrShaper{}, 17, 2);
    EXPECT_EQ(one.table.table(), two.table.table());
}

}  // namespace
}  // namespace appear
