#include <gtest/gtest.h>

#include <cmath>

#include <appear/color/convert_image.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/collection_alignment.h>
#include <appear/util/error.h>
#include "fixtures/alignment_ground_truth.h"

#include "textured_lab.h"

using namespace appear;

namespace {

// A textured object (an ellipse with alpha) on the canvas: the base of synthetic collections.
Image texturedCanvas(int size, uint32_t seed) {
    Image rgba = test::texturedRgba(size, seed);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double u = (x + 0.5) / size - 0.5, v = (y + 0.5) / size - 0.5;
            rgba.at(x, y, 3) = u * u / 0.16 + v * v / 0.1 < 1 ? 1.0f : 0.0f;
        }
    return toCanvas(rgba.view(), CanvasParams{size});
}

CollectionParams smallParams() {
    CollectionParams p;
    p.pair.searchRadius = 0.2;
    p.distanceSize = 32;
    return p;
}

}  // namespace

TEST(AlignCollection, OneImageIsItsOwnReference) {
    const SyntheticCollection c =
        makeSyntheticCollection(texturedCanvas(48, 1).view(), SyntheticCollectionParams{1}, 2);
    const CollectionAlignment al = alignCollection(c.labs, smallParams(), 2);
    EXPECT_EQ(al.graph.reference, 0);
    EXPECT_EQ(al.edgesAligned, 0);
    EXPECT_TRUE(al.kept[0]);
    EXPECT_LT(meanEndPointError(al.backward[0], Flow(48, 48)), 1e-9);
}

TEST(AlignCollection, IdenticalImagesAlignWithZeroFlowAndSsimOne) {
    const Image lab = canvasLab(texturedCanvas(48, 2).view());
    const CollectionAlignment al = alignCollection({lab, lab, lab}, smallParams(), 2);
    for (int i = 0; i < 3; ++i) {
        EXPECT_LT(meanEndPointError(al.backward[size_t(i)], Flow(48, 48)), 1e-4);
        EXPECT_NEAR(al.ssim[size_t(i)], 1.0, 1e-6);
    }
}

TEST(AlignCollection, AFamilyAlignsBetterThanNoAlignmentAndStaysFinite) {
    SyntheticCollectionParams sp;
    sp.images = 5, sp.deformation = 0.3, sp.hueTurn = 1.0;
    const SyntheticCollection c = makeSyntheticCollection(texturedCanvas(64, 3).view(), sp, 2);
    const CollectionAlignment al = alignCollection(c.labs, smallParams(), 2);
    const AlignmentScore s = scoreAlignment(al, c, 1.0, 2);
    // Against the identity (no alignment) the error is the deformation itself.
    double identity = 0;
    for (size_t i = 0; i < 5; ++i)
        if (int(i) != al.graph.reference)
            identity += meanEndPointError(Flow(64, 64),
                                          trueFlow(c.deformation[size_t(al.graph.reference)],
                                                   c.deformation[i], 2),
                                          c.object[size_t(al.graph.reference)]) /
                        4;
    // At 64 px with turned hues the gain is modest (1.28 against 1.74 px when written); the
    // ground-truth sweep measures it at 256.
    EXPECT_LT(s.mean, 0.85 * identity) << "identity " << identity;
    EXPECT_EQ(al.edgesAligned, 4);
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_TRUE(int(i) == al.graph.reference ? std::isnan(s.endPointError[i])
                                                 : std::isfinite(s.endPointError[i]));
        for (float v : al.forward[i].field.values()) ASSERT_TRUE(std::isfinite(v));
    }
}

TEST(AlignCollection, TwoImagesAndBadInput) {
    const SyntheticCollection c =
        makeSyntheticCollection(texturedCanvas(48, 4).view(), SyntheticCollectionParams{2}, 2);
    const CollectionAlignment al = alignCollection(c.labs, smallParams(), 2);
    EXPECT_EQ(al.edgesAligned, 1);
    EXPECT_THROW(alignCollection({}, smallParams()), InputError);
    EXPECT_THROW(alignCollection({c.labs[0], Image(40, 48, 3)}, smallParams()), InputError);
    CollectionParams bad = smallParams();
    bad.minSsim = 2;
    EXPECT_THROW(alignCollection(c.labs, bad), InputError);
}

TEST(TrueFlow, InvertsTheDeformations) {
    SyntheticCollectionParams sp;
    sp.images = 3;
    const SyntheticCollection c = makeSyntheticCollection(texturedCanvas(48, 5).view(), sp, 2);
    // Going 0 -> 2 and back lands where it started.
    const Flow there = trueFlow(c.deformation[0], c.deformation[2], 2),
               back = trueFlow(c.deformation[2], c.deformation[0], 2);
    EXPECT_LT(meanEndPointError(composeFlows(there, back), Flow(48, 48)), 0.05);
    // To itself: the identity, up to the bilinear sampling of the inverse.
    EXPECT_LT(meanEndPointError(trueFlow(c.deformation[1], c.deformation[1], 2), Flow(48, 48)),
              1e-3);
}

namespace appear {
namespace {

TEST(AlignCollection, OneThreadAndTwoGiveTheSameAlignmentBitForBit) {
    SyntheticCollectionParams sp;
    sp.images = 4, sp.deformation = 0.3, sp.hueTurn = 1.0;
    const SyntheticCollection c = makeSyntheticCollection(texturedCanvas(48, 5).view(), sp, 2);
    const CollectionAlignment one = alignCollection(c.labs, smallParams(), 1);
    const CollectionAlignment two = alignCollection(c.labs, smallParams(), 2);
    EXPECT_EQ(one.graph.reference, two.graph.reference);
    EXPECT_EQ(one.kept, two.kept);
    EXPECT_EQ(one.ssim, two.ssim);
    ASSERT_EQ(one.backward.size(), two.backward.size());
    for (size_t i = 0; i < one.backward.size(); ++i) {
        EXPECT_EQ(one.backward[i].field.values(), two.backward[i].field.values()) << i;
        EXPECT_EQ(one.forward[i].field.values(), two.forward[i].field.values()) << i;
    }
}

}  // namespace
}  // namespace appear
