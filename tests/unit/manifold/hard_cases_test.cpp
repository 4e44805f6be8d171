// Numerically hard inputs: each gives a documented result or a clear error, never NaN.

#include <cmath>

#include <gtest/gtest.h>

#include <appear/manifold/acquire.h>
#include <appear/manifold/palette.h>
#include <appear/manifold/projection.h>
#include <appear/manifold/quality.h>
#include <appear/manifold/reduce.h>
#include <appear/util/error.h>

namespace appear {
namespace {

void expectFinite(const Manifold& m, const std::string& what) {
    for (const Rgb& c : m.nodes())
        ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << what;
    for (double d : m.density()) ASSERT_TRUE(std::isfinite(d) && d >= 0 && d <= 1) << what;
    for (double t : {0.0, 0.37, 1.0}) {
        const Lab l = m.evaluateLab(t, t);
        ASSERT_TRUE(std::isfinite(l.L) && std::isfinite(l.a) && std::isfinite(l.b)) << what;
    }
}

CompactColors fromColours(const std::vector<Rgb>& labColours,
                          const std::vector<double>& weights = {}) {
    Histogram3 h(SourceSpace::Lab, 16);
    for (size_t i = 0; i < labColours.size(); ++i)
        h.add(labColours[i], weights.empty() ? 1.0 : weights[i]);
    DensityParams dp;
    dp.keepFraction = 1;
    return compactColors(h, dp);
}

// Every method and dimension, on one input.
void forAll(const CompactColors& c,
            const std::function<void(const Manifold&, const std::string&)>& check) {
    for (int dim : {1, 2})
        for (ReductionMethod method :
             {ReductionMethod::Pca, ReductionMethod::Mds, ReductionMethod::Som}) {
            ReductionParams p;
            p.method = method;
            p.dim = dim;
            p.som.steps1D = p.som.steps2D = 300;
            const std::string what =
                std::string(toString(method)) + " " + std::to_string(dim) + "D";
            const Manifold m = reduce(c, p);
            expectFinite(m, what);
            check(m, what);
        }
}

TEST(HardCases, ASingleColourGivesAConstantManifold) {
    const CompactColors c = fromColours({{60, 20, 30}});
    forAll(c, [](const Manifold& m, const std::string& what) {
        for (const Rgb& n : m.nodes()) {
            EXPECT_NEAR(n.r, 60, 0.01) << what;
            EXPECT_NEAR(n.g, 20, 0.01) << what;
            EXPECT_NEAR(n.b, 30, 0.01) << what;
        }
        const ManifoldQuality q = measureQuality(m, fromColours({{60, 20, 30}}));
        EXPECT_LT(q.coverageMean, 0.01) << what;
        EXPECT_EQ(q.turningAngleDeg, 0.0) << what;  // no direction, no angle
        EXPECT_EQ(equalArcLengthPalette(m, 4).size(), m.dim() == 1 ? 4u : 16u);
    });
}

TEST(HardCases, TwoColoursAreBothReachedByEveryMethod) {
    // Neighbouring lattice cells: one component, every method reaches both colours.
    const CompactColors near = fromColours({{40, 0, 10}, {46, 0, 10}});
    forAll(near, [&](const Manifold& m, const std::string& what) {
        EXPECT_LT(measureQuality(m, near).coverageMean, 1.0) << what;
    });
    // Far apart: MDS's lattice graph has two components; the bridge joins them, so MDS spans
    // both colours like PCA and SOM (the RBF reconstruction ends within a few units of each).
    const CompactColors far = fromColours({{30, -20, 10}, {70, 20, 40}});
    forAll(far, [&](const Manifold& m, const std::string& what) {
        const ManifoldQuality q = measureQuality(m, far);
        EXPECT_LT(q.coverageMean, m.info().method == ReductionMethod::Mds ? 3.0 : 1.0) << what;
        if (m.info().method == ReductionMethod::Mds) {
            ASSERT_FALSE(m.info().provenance.empty());
            EXPECT_NE(m.info().provenance.front().find("2 connected components"), std::string::npos)
                << m.info().provenance.front();
        }
    });
}

TEST(HardCases, ColoursOnAPlaneAndMoreDimensionsThanColours) {
    std::vector<Rgb> plane;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j)
            plane.push_back({50, -40 + 10.0 * i, -40 + 10.0 * j});  // L constant
    // A patch covers the plane (measured: PCA 0.001, SOM 0.39, MDS 1.74 mean); a curve cannot,
    // the SOM's snaking one best (3.3, against 11 to 14 for the MDS and PCA lines).
    const CompactColors colours = fromColours(plane);
    forAll(colours, [&](const Manifold& m, const std::string& what) {
        const ManifoldQuality q = measureQuality(m, colours);
        const bool som = m.info().method == ReductionMethod::Som;
        if (m.dim() == 2) {
            EXPECT_LT(q.coverageMean, 2.5) << what;
            EXPECT_LT(q.coverageP95, 7.0) << what;
        } else {
            EXPECT_GT(q.coverageMean, 2.5) << what << ": a curve covering a plane?";
            EXPECT_LT(q.coverageMean, som ? 5.0 : 20.0) << what;
        }
    });
}

TEST(HardCases, ADisconnectedLatticeIsBridgedSoMdsCoversEveryColour) {
    // A curved class (a quarter turn of hue with rising lightness) photographed in three
    // separate parts: the lattice graph has three components. Keeping only the largest left the
    // other parts tens of Delta E00 from the manifold; bridged, the curve runs through all three.
    std::vector<Rgb> c;
    for (int deg = 0; deg <= 90; deg += 2) {
        if ((deg > 20 && deg < 40) || (deg > 60 && deg < 74)) continue;  // the two gaps
        const double th = deg * 3.14159265358979 / 180;
        c.push_back({25 + 0.6 * deg, 60 * std::cos(th), 60 * std::sin(th)});
    }
    const CompactColors colours = fromColours(c);
    ReductionParams p;
    p.method = ReductionMethod::Mds;
    const Manifold m = reduce(colours, p);
    expectFinite(m, "mds");
    ASSERT_FALSE(m.info().provenance.empty());
    const std::string note = m.info().provenance.front();
    EXPECT_NE(note.find("3 connected components"), std::string::npos) << note;
    EXPECT_NE(note.find("all " + std::to_string(colours.points.size()) + " colours kept"),
              std::string::npos)
        << note;
    // Every colour near the curve: the 95th percentile as well as the mean.
    const ManifoldQuality q = measureQuality(m, colours);
    EXPECT_LT(q.coverageMean, 3.0);
    EXPECT_LT(q.coverageP95, 6.0);
}

TEST(HardCases, AnExtremelySkewedDensityIsClampedAndTheLineStillCovered) {
    std::vector<Rgb> c;
    std::vector<double> w;
    for (int i = 0; i < 20; ++i)
        c.push_back({30 + 2.5 * i, 10, -10}), w.push_back(i == 3 ? 1e12 : 1e-6);
    const CompactColors cc = fromColours(c, w);
    for (double d : cc.density) EXPECT_TRUE(d >= 0.1 && d <= 2.0);
    // The colours lie on a line, which every method still reaches despite the weights (MDS's
    // reconstruction ends a few units off at the far end: p95 5.9 measured).
    forAll(cc, [&](const Manifold& m, const std::string& what) {
        const ManifoldQuality q = measureQuality(m, cc);
        const bool mds = m.info().method == ReductionMethod::Mds;
        EXPECT_LT(q.coverageMean, 1.0) << what;
        EXPECT_LT(q.coverageP95, mds ? 8.0 : 0.1) << what;
    });
}

TEST(HardCases, NonFiniteQueriesAndPixelsNeverProduceNaN) {
    const Manifold m =
        reduce(fromColours({{30, 0, 0}, {60, 10, 10}, {90, 0, 20}}), ReductionParams{});
    const ManifoldProjector proj(m);
    for (const Lab q :
         {Lab{NAN, 0, 0}, Lab{INFINITY, 0, 0}, Lab{50, -INFINITY, NAN}, Lab{1e30, 1e30, -1e30}}) {
        const Projection p = proj.project(q);
        EXPECT_TRUE(std::isfinite(p.t[0]) && std::isfinite(p.lab.L) && std::isfinite(p.coords.r));
    }
    Image img(8, 8, 3, 0.5f);
    img.at(1, 1, 0) = NAN;
    img.at(2, 2, 1) = INFINITY;
    Histogram3 h(SourceSpace::Lab, 16);
    const ImageSamples s = addImageSamples(h, img, {}, 1000, 1, 0);
    EXPECT_EQ(s.nonFinite, 2);
    EXPECT_EQ(s.kept, 62);
    EXPECT_EQ(h.outOfRangeWeight(), 0.0);
    const std::vector<uint8_t> mask = removeBackground(img);
    EXPECT_EQ(mask.size(), 64u);
}

TEST(HardCases, AllPixelsMaskedGiveAnEmptyHistogramThatCannotBeReduced) {
    Image img(16, 16, 3, 0.3f);
    Histogram3 h(SourceSpace::Lab, 16);
    const ImageSamples s = addImageSamples(h, img, std::vector<uint8_t>(256, 0), 1000, 1, 0);
    EXPECT_EQ(s.kept, 0);
    EXPECT_EQ(s.drawn, 0);
    EXPECT_DOUBLE_EQ(s.removedFraction(), 1.0);
    EXPECT_THROW(compactColors(h), InputError);
}

TEST(HardCases, BadParametersAreInputErrors) {
    const CompactColors c = fromColours({{50, 0, 0}, {60, 0, 0}});
    ReductionParams p;
    p.dim = 3;
    EXPECT_THROW(reduce(c, p), InputError);
    p = {};
    p.dim = 2;
    p.som.minRadius2D = 20;  // > h/2 = 16: the thesis's own bound
    EXPECT_THROW(reduce(c, p), InputError);
    p = {};
    p.som.batch = 0;
    EXPECT_THROW(reduce(c, p), InputError);
    EXPECT_THROW(reduce(CompactColors{}, ReductionParams{}), InputError);
    EXPECT_THROW(equalArcLengthPalette(reduce(c, ReductionParams{}), 0), InputError);
}

}  // namespace
}  // namespace appear

#include <appear/manifold/family.h>

namespace appear {
namespace {

TEST(Family, InterpolatesBetweenMembersAndClampsAtTheEnds) {
    auto line = [](double L) {
        return Manifold(SourceSpace::Lab, 1, 2, 1, {{L, 0, 0}, {L, 40, 40}}, {1, 1});
    };
    const ManifoldFamily f({0.5, 0.0}, {line(60), line(20)});  // unsorted on purpose
    EXPECT_EQ(f.params().front(), 0.0);
    EXPECT_TRUE(f.at(-1) == f.members().front());
    EXPECT_TRUE(f.at(0.5) == f.members().back());
    EXPECT_NEAR(f.at(0.25).node(0).r, 40, 0.01);
    EXPECT_NEAR(f.at(0.25).node(1).g, 40, 0.01);
    EXPECT_THROW(ManifoldFamily({0, 0}, {line(1), line(2)}), InputError);
    EXPECT_THROW(
        ManifoldFamily({0, 1}, {line(1), Manifold(SourceSpace::Lab, 1, 3, 1,
                                                  {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, {1, 1, 1})}),
        InputError);
    EXPECT_THROW(ManifoldFamily({NAN}, {line(1)}), InputError);
}

TEST(Family, ExposureMakesHdrMapsShareALattice) {
    Image img(10, 10, 3, 40.0f);
    img.at(0, 0, 0) = NAN;
    const double scale = exposeToPercentile(img, 0.99);
    EXPECT_NEAR(scale, 1.0 / 40.0, 1e-6);
    EXPECT_NEAR(img.at(5, 5, 1), 1.0f, 1e-5);
    Image black(4, 4, 3, 0.0f);
    EXPECT_EQ(exposeToPercentile(black), 1.0);
}

}  // namespace
}  // namespace appear
