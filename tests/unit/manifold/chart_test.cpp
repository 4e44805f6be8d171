#include <appear/manifold/chart.h>

#include <cmath>

#include <gtest/gtest.h>

#include "synthetic_manifold.h"

#include <appear/color/lab.h>
#include <appear/manifold/reduce.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

namespace appear {
namespace {

Manifold synthetic(int dim) {
    return test::syntheticManifold(dim == 1 ? SyntheticShape::Helix : SyntheticShape::SwissRoll,
                                   dim, ReductionMethod::Som, 2);
}

double distance(const Lab& a, const Lab& b) {
    return std::hypot(a.L - b.L, a.a - b.a, a.b - b.b);
}

TEST(Chart, DecodeOfEncodeIsTheColourEverywhereInTheCube) {
    for (int dim : {1, 2}) {
        const Manifold m = synthetic(dim);
        const ManifoldChart chart(m);
        Rng rng(11);
        double worst = 0;
        for (int i = 0; i < 400; ++i) {
            // The whole cube, plus HDR and slightly negative colours (beyond the manifold's ends).
            const double scale = i % 4 == 0 ? 16.0 : 1.0;
            const Lab c =
                linearRgbToLab({scale * rng.uniformDouble() - 0.05, scale * rng.uniformDouble(),
                                scale * rng.uniformDouble()});
            worst = std::max(worst, distance(chart.decode(chart.encode(c)), c));
        }
        // A curve's residual is exactly normal; a patch's Newton polish near its edges stops
        // a little short (documented in chart.h).
        EXPECT_LT(worst, dim == 1 ? 1e-6 : 1e-2) << dim << "D";
    }
}

TEST(Chart, ColoursOnTheManifoldHaveZeroOffsetAndTheirOwnT) {
    for (int dim : {1, 2}) {
        const Manifold m = synthetic(dim);
        const ManifoldChart chart(m);
        for (double t : {0.05, 0.3, 0.62, 0.95}) {
            const double t2 = dim == 2 ? 0.4 : 0.0;
            const ChartCoords x = chart.encode(m.evaluateLab(t, t2));
            EXPECT_NEAR(x.t[0], t, 1e-6) << dim << "D";
            EXPECT_NEAR(x.t[1], t2, 1e-6);
            EXPECT_NEAR(x.offset[0], 0, 1e-6);
            EXPECT_NEAR(x.offset[1], 0, 1e-6);
        }
    }
}

TEST(Chart, InsideTheTubeEncodeInvertsDecode) {
    const Manifold m = synthetic(1);
    const ManifoldChart chart(m);
    for (double t : {0.1, 0.4, 0.8})
        for (double u : {-1.0, 0.5, 1.5}) {
            ChartCoords x;
            x.t[0] = t, x.offset[0] = u, x.offset[1] = -0.5 * u;
            const ChartCoords y = chart.encode(chart.decode(x));
            EXPECT_NEAR(y.t[0], t, 1e-6);
            EXPECT_NEAR(y.offset[0], x.offset[0], 1e-5);
            EXPECT_NEAR(y.offset[1], x.offset[1], 1e-5);
        }
}

TEST(Chart, BeyondTheEndsTContinuesOutsideTheUnitInterval) {
    const Manifold m = synthetic(1);
    const ManifoldChart chart(m);
    const Lab end = chart.pointAt(1.0, 0);
    const Lab past = chart.pointAt(1.05, 0);
    const ChartCoords x = chart.encode(past);
    EXPECT_NEAR(x.t[0], 1.05, 1e-6);
    EXPECT_GT(distance(end, past), 0.1);
    EXPECT_LT(chart.encode(chart.pointAt(-0.05, 0)).t[0], 0);
}

TEST(Chart, ADegenerateCurveOfRepeatedNodesStillDecodesWhatItEncodes) {
    // Every node the same colour but two: the tangent vanishes on most of the curve.
    std::vector<Rgb> nodes(16, Rgb{0.3, 0.2, 0.1});
    nodes[7] = {0.4, 0.25, 0.1};
    nodes[8] = {0.5, 0.3, 0.1};
    const Manifold m(SourceSpace::LinearRgb, 1, 16, 1, nodes, std::vector<double>(16, 1.0));
    const ManifoldChart chart(m);
    Rng rng(3);
    for (int i = 0; i < 50; ++i) {
        const Lab c =
            linearRgbToLab({rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()});
        const ChartCoords x = chart.encode(c);
        for (double v : {x.t[0], x.offset[0], x.offset[1]}) EXPECT_TRUE(std::isfinite(v));
        const Lab back = chart.decode(x);
        EXPECT_TRUE(std::isfinite(back.L) && std::isfinite(back.a) && std::isfinite(back.b));
    }
}

}  // namespace
}  // namespace appear
