#include <gtest/gtest.h>

#include <cmath>

#include <appear/subspace/pairwise_alignment.h>
#include <appear/util/error.h>

#include "smooth_warp.h"
#include "textured_lab.h"

using namespace appear;

namespace {

// The pixels at least `margin` from the border.
std::vector<uint8_t> interior(int w, int h, int margin) {
    std::vector<uint8_t> m(size_t(w) * size_t(h), 0);
    for (int y = margin; y < h - margin; ++y)
        for (int x = margin; x < w - margin; ++x) m[size_t(y) * size_t(w) + size_t(x)] = 1;
    return m;
}

PairwiseParams smallParams(int levels) {
    PairwiseParams p;
    p.searchRadius = 12.0 / 64.0;
    p.levels = levels;
    return p;
}

}  // namespace

TEST(MatchPatches, FindsAnIntegerShiftExhaustivelyAndCoarseToFine) {
    const Image a = test::texturedLab(64, 64, 7);
    const Flow truth = test::constantFlow(64, 64, 5, -3);
    const Image b = warpByFlow(a.view(), truth);
    const auto mask = interior(64, 64, 12);
    for (int levels : {1, 2, 3}) {
        const PatchMatch m = matchPatches(b.view(), a.view(), smallParams(levels), 2);
        // Exact except where the texture is too flat for the data term to outweigh the prior
        // towards small flows (w_mag).
        int exact = 0, total = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                if (mask[size_t(y) * 64 + size_t(x)])
                    exact += m.flow.dx(x, y) == 5.0f && m.flow.dy(x, y) == -3.0f, ++total;
        EXPECT_GT(double(exact) / total, 0.97) << "levels " << levels;
        EXPECT_GT(m.curvature.at(32, 32, 0), 0.0f);
    }
}

TEST(MatchPatches, CoarseToFineAgreesWithExhaustiveOnASmoothWarp) {
    const Image a = test::texturedLab(64, 64, 8);
    const Flow truth = test::smoothWarp(64, 64, 4, 1);
    const Image b = warpByFlow(a.view(), truth);
    const auto mask = interior(64, 64, 10);
    const PatchMatch exhaustive = matchPatches(b.view(), a.view(), smallParams(1), 2);
    const PatchMatch pyramid = matchPatches(b.view(), a.view(), smallParams(3), 2);
    // Integer displacements against a sub-pixel truth: within a pixel on average.
    EXPECT_LT(meanEndPointError(exhaustive.flow, truth, mask), 0.8);
    EXPECT_LT(meanEndPointError(pyramid.flow, exhaustive.flow, mask), 0.3);
}

TEST(MatchPatches, RefusesBadInput) {
    const Image a = test::texturedLab(16, 16, 1);
    Image nan = a;
    nan.at(3, 3, 1) = NAN;
    EXPECT_THROW(matchPatches(a.view(), nan.view(), PairwiseParams{}), InputError);
    EXPECT_THROW(matchPatches(a.view(), test::texturedLab(16, 12, 1).view(), PairwiseParams{}),
                 InvariantError);
    PairwiseParams bad;
    bad.levels = 0;
    EXPECT_THROW(matchPatches(a.view(), a.view(), bad), InputError);
}

TEST(ConfidenceBlur, NoConfidenceGivesTheIdentityNotNaN) {
    const Flow f = test::constantFlow(32, 32, 3, 3);
    const Flow g = confidenceBlur(f, Image(32, 32, 1, 0.0f), PairwiseParams{});
    for (float v : g.field.values()) EXPECT_EQ(v, 0.0f);
}

TEST(ConfidenceBlur, FillsUnconfidentPixelsFromConfidentOnes) {
    Flow f = test::constantFlow(48, 48, 2, -1);
    Image c(48, 48, 1, 1.0f);
    for (int y = 20; y < 28; ++y)
        for (int x = 20; x < 28; ++x)
            f.set(x, y, 40, 40), c.at(x, y, 0) = 0.0f;  // wrong and unconfident
    const Flow g = confidenceBlur(f, c, PairwiseParams{});
    EXPECT_NEAR(g.dx(24, 24), 2.0f, 1e-4);
    EXPECT_NEAR(g.dy(24, 24), -1.0f, 1e-4);
    // One confident pixel far from the others: its value is spread, finite everywhere.
    Image one(48, 48, 1, 0.0f);
    one.at(0, 0, 0) = 1.0f;
    const Flow h = confidenceBlur(f, one, PairwiseParams{});
    EXPECT_NEAR(h.dx(47, 47), 2.0f, 1e-4);
}

TEST(RigidRegularize, KeepsARotationAndRemovesShear) {
    const int w = 64, h = 64;
    Flow rot(w, h), shear(w, h);
    const double t = 0.1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double px = x + 0.5 - 32, py = y + 0.5 - 32;
            rot.set(x, y, float(std::cos(t) * px - std::sin(t) * py - px + 2),
                    float(std::sin(t) * px + std::cos(t) * py - py - 1));
            shear.set(x, y, float(0.3 * py), 0.0f);
        }
    const Flow r = rigidRegularize(rot, 32);
    EXPECT_LT(meanEndPointError(r, rot), 1e-3);
    // A shear is not rigid: the fit moves it (the mean error against the shear is not small),
    // and the result is locally a rotation: its divergence stays near zero.
    const Flow s = rigidRegularize(shear, 32);
    EXPECT_GT(meanEndPointError(s, shear), 0.3);
    const double div = (s.dx(33, 32) - s.dx(31, 32)) / 2 + (s.dy(32, 33) - s.dy(32, 31)) / 2;
    EXPECT_NEAR(div, 0.0, 0.02);
}

TEST(AlignPair, RecoversASmoothWarp) {
    const Image a = test::texturedLab(96, 96, 11);
    const Flow truth = test::smoothWarp(96, 96, 5, 2);
    const Image b = warpByFlow(a.view(), truth);
    PairwiseParams p;
    p.searchRadius = 16.0 / 96.0;
    const PairAlignment al = alignPair(a.view(), b.view(), p, 2);
    const auto mask = interior(96, 96, 12);
    const double identity = meanEndPointError(Flow(96, 96), truth, mask);
    const double err = meanEndPointError(al.ba, truth, mask);
    EXPECT_LT(err, 0.4 * identity) << "identity " << identity;
    for (float v : al.ab.field.values()) EXPECT_TRUE(std::isfinite(v));
}

TEST(AlignPair, IdenticalImagesGiveZeroFlow) {
    const Image a = test::texturedLab(48, 48, 12);
    PairwiseParams p;
    p.searchRadius = 0.2;
    const PairAlignment al = alignPair(a.view(), a.view(), p, 2);
    EXPECT_LT(meanEndPointError(al.ba, Flow(48, 48)), 1e-4);
}
