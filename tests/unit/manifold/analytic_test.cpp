// Analytical checks after thesis Fig. 7.9 / 7.11: colours on known curves, with constant and
// varying density, must come back as manifolds that follow the curve parameter.

#include <cmath>

#include <gtest/gtest.h>

#include <appear/manifold/histogram.h>
#include <appear/manifold/projection.h>
#include <appear/manifold/quality.h>
#include <appear/manifold/reduce.h>
#include <appear/util/statistics.h>
#include "fixtures/synthetic.h"

namespace appear {
namespace {

struct Built {
    CompactColors colours;
    std::vector<SyntheticColour> samples;
};

// All occupied bins are kept: analytical data has no outliers to drop.
Built build(SyntheticShape shape, bool varying, int count = 20000) {
    Built b;
    b.samples = syntheticColours(shape, count, varying, 5);
    Histogram3 h(SourceSpace::LinearRgb, 16);
    for (const auto& s : b.samples) h.add(s.rgb);
    DensityParams dp;
    dp.keepFraction = 1.0;
    b.colours = compactColors(h, dp);
    return b;
}

ReductionParams params(ReductionMethod m, int dim) {
    ReductionParams p;
    p.method = m;
    p.dim = dim;
    return p;
}

// Spearman correlation between the true curve parameter and the manifold coordinate of every
// sample's projection (a subsample keeps the test fast).
double recovered(const Manifold& m, const std::vector<SyntheticColour>& s,
                 std::vector<double>* tOut = nullptr, std::vector<double>* paramOut = nullptr) {
    const ManifoldProjector proj(m);
    std::vector<double> t, param;
    for (size_t i = 0; i < s.size(); i += 20) {
        t.push_back(proj.projectLinear(s[i].rgb).t[0]);
        param.push_back(s[i].param);
    }
    if (tOut) *tOut = t;
    if (paramOut) *paramOut = param;
    return spearman(t, param);
}

// The fraction of the manifold's t range that the first half of the curve occupies.
double shareOfFirstHalf(const Manifold& m, const std::vector<SyntheticColour>& s) {
    std::vector<double> t, param;
    recovered(m, s, &t, &param);
    double lo = 1, hi = 0, all_lo = 1, all_hi = 0;
    for (size_t i = 0; i < t.size(); ++i) {
        all_lo = std::min(all_lo, t[i]), all_hi = std::max(all_hi, t[i]);
        if (param[i] < 0.5) lo = std::min(lo, t[i]), hi = std::max(hi, t[i]);
    }
    return (hi - lo) / (all_hi - all_lo);
}

class NonCyclicCurves
    : public ::testing::TestWithParam<std::tuple<SyntheticShape, ReductionMethod, bool>> {};

TEST_P(NonCyclicCurves, OneDimensionalManifoldRecoversTheParameterMonotonically) {
    const auto [shape, method, varying] = GetParam();
    const Built b = build(shape, varying);
    const Manifold m = reduce(b.colours, params(method, 1));
    const double rho = recovered(m, b.samples);
    EXPECT_GE(std::abs(rho), 0.99)
        << toString(shape) << " " << toString(method) << (varying ? " varying" : " constant");
}

INSTANTIATE_TEST_SUITE_P(
    HelixSineSpiral, NonCyclicCurves,
    ::testing::Combine(::testing::Values(SyntheticShape::Helix, SyntheticShape::Sine,
                                         SyntheticShape::Spiral),
                       ::testing::Values(ReductionMethod::Mds, ReductionMethod::Som),
                       ::testing::Bool()),
    [](const auto& p) {
        return std::string(toString(std::get<0>(p.param))) + "_" + toString(std::get<1>(p.param)) +
               (std::get<2>(p.param) ? "_varying" : "_constant");
    });

class DensityGetsLength : public ::testing::TestWithParam<ReductionMethod> {};

TEST_P(DensityGetsLength, TheDenseHalfOfTheCurveGetsMoreOfTheSliderThanWithConstantDensity) {
    const ReductionMethod method = GetParam();
    const Built constant = build(SyntheticShape::Sine, false);
    const Built varying = build(SyntheticShape::Sine, true);
    const double shareConstant =
        shareOfFirstHalf(reduce(constant.colours, params(method, 1)), constant.samples);
    const double shareVarying =
        shareOfFirstHalf(reduce(varying.colours, params(method, 1)), varying.samples);
    EXPECT_GT(shareVarying, shareConstant + 0.05) << toString(method);
}

INSTANTIATE_TEST_SUITE_P(MdsAndSom, DensityGetsLength,
                         ::testing::Values(ReductionMethod::Mds, ReductionMethod::Som),
                         [](const auto& p) { return std::string(toString(p.param)); });

TEST(CyclicDistribution, SomCoversALoopWhereMdsCannot) {
    const Built b = build(SyntheticShape::Circle, false);
    const ManifoldQuality som =
        measureQuality(reduce(b.colours, params(ReductionMethod::Som, 1)), b.colours);
    const ManifoldQuality mds =
        measureQuality(reduce(b.colours, params(ReductionMethod::Mds, 1)), b.colours);
    // MDS embeds the loop's geodesic distances on a line: both sides of the loop fold onto the
    // same coordinates and the reconstruction averages them into the loop's interior.
    EXPECT_LT(som.coverageMean, 2.0);
    EXPECT_GT(mds.coverageMean, 3.0 * som.coverageMean);
}

TEST(SwissRoll, TwoDimensionalMdsUnrollsTheSurface) {
    const Built b = build(SyntheticShape::SwissRoll, false, 40000);
    const Manifold m = reduce(b.colours, params(ReductionMethod::Mds, 2));
    const ManifoldProjector proj(m);
    std::vector<double> t1, t2, u, v;
    for (size_t i = 0; i < b.samples.size(); i += 40) {
        const Projection p = proj.projectLinear(b.samples[i].rgb);
        t1.push_back(p.t[0]), t2.push_back(p.t[1]);
        u.push_back(b.samples[i].param), v.push_back(b.samples[i].param2);
    }
    // One manifold axis follows the roll, the other its height (in either order). Measured:
    // 0.95 along the roll and 0.87 across it (the RBF's s_m = 3.5 rounds the patch's corners);
    // a patch that had not unrolled would mix the layers and stay near 0.5 along the roll.
    const double a = std::max(std::abs(spearman(t1, u)), std::abs(spearman(t2, u)));
    const double c = std::max(std::abs(spearman(t1, v)), std::abs(spearman(t2, v)));
    EXPECT_GE(a, 0.9);
    EXPECT_GE(c, 0.8);
}

}  // namespace
}  // namespace appear
