#include <appear/manifold/projection.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "synthetic_manifold.h"

#include <appear/color/delta_e.h>
#include <appear/color/delta_e_fast.h>
#include <appear/color/lab.h>
#include <appear/manifold/palette.h>
#include <appear/manifold/reduce.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

namespace appear {
namespace {

Manifold helix(int dim) {
    return test::syntheticManifold(dim == 1 ? SyntheticShape::Helix : SyntheticShape::SwissRoll,
                                   dim, ReductionMethod::Mds);
}

// The brute force: CIEDE2000 to f at 64 samples per grid segment (8 per cell side in 2D).
double bruteForce(const Manifold& m, const Lab& q) {
    double best = INFINITY;
    const int n1 = (m.width() - 1) * (m.dim() == 1 ? 64 : 8) + 1;
    const int n2 = m.dim() == 1 ? 1 : (m.height() - 1) * 8 + 1;
    for (int j = 0; j < n2; ++j)
        for (int i = 0; i < n1; ++i)
            best =
                std::min(best, deltaE2000(q, m.evaluateLab(double(i) / (n1 - 1),
                                                           n2 > 1 ? double(j) / (n2 - 1) : 0.0)));
    return best;
}

TEST(Projection, IsNeverMoreThanAHundredthOfADeltaEWorseThanBruteForce) {
    for (int dim : {1, 2}) {
        const Manifold m = helix(dim);
        const ManifoldProjector proj(m);
        Rng rng(8);
        double worst = -INFINITY;
        for (int i = 0; i < (dim == 1 ? 150 : 25); ++i) {
            const Lab q =
                linearRgbToLab({rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()});
            const Projection p = proj.project(q);
            EXPECT_NEAR(p.deltaE, deltaE2000(q, m.evaluateLab(p.t[0], p.t[1])), 1e-12);
            worst = std::max(worst, p.deltaE - bruteForce(m, q));
        }
        EXPECT_LE(worst, 0.01) << dim << "D";
    }
}

// The soft nearest colour by its definition, written plainly: deltaE2000Fast to every dense
// sample of f (4 per segment on a curve, 1 on a patch), weights e^-(dE - dEmin) / softness in
// double, samples beyond 30 softness units left out.
Lab softNearestByDefinition(const Manifold& m, const Lab& q, double softness, double& nearest) {
    const int sw = (m.width() - 1) * (m.dim() == 1 ? 4 : 1) + 1;
    const int sh = m.dim() == 1 ? 1 : m.height();
    std::vector<Lab> samples;
    std::vector<double> d;
    for (int j = 0; j < sh; ++j)
        for (int i = 0; i < sw; ++i) {
            const Lab c = m.evaluateLab(double(i) / (sw - 1), sh > 1 ? double(j) / (sh - 1) : 0.0);
            const Lab f{float(c.L), float(c.a), float(c.b)};
            samples.push_back(f);
            d.push_back(deltaE2000Fast(float(q.L), float(q.a), float(q.b), float(f.L), float(f.a),
                                       float(f.b)));
        }
    nearest = *std::min_element(d.begin(), d.end());
    double sum = 0, L = 0, a = 0, b = 0;
    for (size_t k = 0; k < d.size(); ++k) {
        const double gap = (d[k] - nearest) / softness;
        if (gap > 30) continue;
        const double w = std::exp(-gap);
        sum += w, L += w * samples[k].L, a += w * samples[k].a, b += w * samples[k].b;
    }
    return {L / sum, a / sum, b / sum};
}

TEST(Projection, TheVectorisedSoftNearestIsItsDefinitionWithinATenThousandth) {
    // What the exact PROJECT look computes for every pixel: the vectorised kernels must leave
    // it where the plain definition puts it, for colours in the cube, HDR and far off.
    for (int dim : {1, 2}) {
        const Manifold m = helix(dim);
        const ManifoldProjector proj(m);
        Rng rng(21);
        double worst = 0, worstNearest = 0;
        for (int i = 0; i < 300; ++i) {
            const double scale = i % 5 == 0 ? 8.0 : 1.0;
            const Lab q = linearRgbToLab({scale * rng.uniformDouble(), scale * rng.uniformDouble(),
                                          scale * rng.uniformDouble()});
            for (double softness : {0.25, 1.0, 4.0}) {
                double nearest = 0, expectedNearest = 0;
                const Lab got = proj.softNearest(q, softness, nearest);
                const Lab want = softNearestByDefinition(m, q, softness, expectedNearest);
                worst = std::max(worst, deltaE2000(got, want));
                worstNearest = std::max(worstNearest, std::abs(nearest - expectedNearest));
            }
        }
        EXPECT_LT(worst, 1e-4) << dim << "D";
        EXPECT_LT(worstNearest, 1e-3) << dim << "D";
    }
}

TEST(Projection, ColoursOnTheManifoldProjectToThemselves) {
    const Manifold m = helix(1);
    const ManifoldProjector proj(m);
    for (double t : {0.0, 0.1, 0.5, 0.77, 1.0}) {
        const Projection p = proj.project(m.evaluateLab(t));
        EXPECT_LT(p.deltaE, 1e-3);
        EXPECT_NEAR(p.t[0], t, 2e-3);
    }
}

TEST(Projection, TheLookupTableReportsItsError) {
    const ManifoldProjector proj(helix(1));
    const Lut3D small = projectionLut(proj, 9), large = projectionLut(proj, 17);
    const LutAccuracy a = projectionLutAccuracy(small, proj, LutInterpolation::Tetrahedral, 1500);
    const LutAccuracy b = projectionLutAccuracy(large, proj, LutInterpolation::Tetrahedral, 1500);
    EXPECT_GT(a.mean, b.mean);  // a finer table is closer to the exact projection
    EXPECT_TRUE(std::isfinite(b.max));
    EXPECT_LE(b.p95, b.max);
}

TEST(Palette, IsEquallySpacedInPerceptualArcLength) {
    const Manifold m = helix(1);
    const auto pal = equalArcLengthPalette(m, 9);
    ASSERT_EQ(pal.size(), 9u);
    EXPECT_DOUBLE_EQ(pal.front().t[0], 0.0);
    EXPECT_NEAR(pal.back().t[0], 1.0, 1e-9);
    // Arc length between successive entries, summed finely along f, is the same for all.
    std::vector<double> gaps;
    for (size_t i = 1; i < pal.size(); ++i) {
        double len = 0;
        Lab prev = m.evaluateLab(pal[i - 1].t[0]);
        for (int k = 1; k <= 200; ++k) {
            const Lab c =
                m.evaluateLab(pal[i - 1].t[0] + (pal[i].t[0] - pal[i - 1].t[0]) * k / 200.0);
            len += deltaE2000(prev, c);
            prev = c;
        }
        gaps.push_back(len);
    }
    for (double g : gaps) EXPECT_NEAR(g, gaps.front(), 0.02 * gaps.front());
}

}  // namespace
}  // namespace appear
