#include <gtest/gtest.h>

#include <cmath>

#include <appear/subspace/alignment_pictures.h>
#include <appear/subspace/subspace.h>
#include <appear/util/error.h>

#include "smooth_warp.h"

using namespace appear;

namespace {

const float kWhite[3] = {1, 1, 1};

// A flat-coloured disc canvas: colour (r, g, b), radius as a fraction of the canvas.
Image disc(int size, float r, float g, float b, double radius = 0.35) {
    Image c(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double u = (x + 0.5) / size - 0.5, v = (y + 0.5) / size - 0.5;
            const bool in = u * u + v * v < radius * radius;
            float* p = c.pixel(x, y);
            p[0] = in ? r : 1, p[1] = in ? g : 1, p[2] = in ? b : 1, p[3] = in ? 1.0f : 0.0f;
        }
    return c;
}

// An alignment that keeps every image with the given backward flows (identity by default).
CollectionAlignment alignmentOf(size_t n, int size, std::vector<Flow> flows = {}) {
    CollectionAlignment al;
    al.graph =
        buildAlignmentGraph(std::vector<std::vector<double>>(n, std::vector<double>(n, 0.0)));
    al.backward = flows.empty() ? std::vector<Flow>(n, Flow(size, size)) : flows;
    al.forward.assign(n, Flow(size, size));
    al.kept.assign(n, true), al.ssim.assign(n, 1.0);
    return al;
}

}  // namespace

TEST(Subspace, OneColourDirectionIsOneBasisVector) {
    // Discs whose colour moves along one line in RGB: one direction explains all the variance.
    std::vector<Image> canvases;
    for (int k = 0; k < 5; ++k)
        canvases.push_back(disc(32, 0.2f + 0.1f * float(k), 0.5f, 0.6f - 0.1f * float(k)));
    SubspaceParams p;
    p.resolution = 8;
    const Subspace s = buildSubspace(canvases, alignmentOf(5, 32), p, kWhite, 2);
    s.validate();
    ASSERT_GE(s.size(), 1);
    EXPECT_NEAR(varianceExplained(s, 1).colour, 1.0, 1e-6);
    EXPECT_NEAR(varianceExplained(s, 1).total, 1.0, 1e-6);
    EXPECT_EQ(s.deformationVariance, 0.0);
    // A training image is reproduced from its coordinates.
    // A training image is reproduced from its coordinates where it is opaque; where no image is,
    // the colour is the background.
    std::vector<float> alpha;
    const std::vector<float> v = imageVector(canvases[3], Flow(32, 32), 8, &alpha);
    const std::vector<float> r = reconstruct(s, s.coordinates[3]);
    for (int i = 0; i < 3 * 64; ++i) {
        const float a = alpha[size_t(i / 3)];
        if (a > 0.99f || a == 0.0f) {
            EXPECT_NEAR(r[size_t(i)], a > 0 ? v[size_t(i)] : 1.0f, 1e-4) << i;
        }
    }
}

TEST(Subspace, FewerImagesThanBasisVectorsAndOneImageRefused) {
    std::vector<Image> canvases = {disc(32, 0.9f, 0.2f, 0.1f), disc(32, 0.2f, 0.9f, 0.1f, 0.3),
                                   disc(32, 0.1f, 0.2f, 0.9f, 0.25)};
    SubspaceParams p;
    p.resolution = 8;
    const Subspace s = buildSubspace(canvases, alignmentOf(3, 32), p, kWhite, 2);
    EXPECT_EQ(s.size(), 2);  // m = N − 1, not 20
    EXPECT_NEAR(varianceExplained(s, 2).total, 1.0, 1e-6);
    // One image spans nothing: refused, rather than a subspace with no basis that claims to
    // explain all the variance. So is a collection whose alignment kept only one image.
    try {
        buildSubspace({canvases[0]}, alignmentOf(1, 32), p, kWhite, 2);
        FAIL() << "one image accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("at least 2 usable images"), std::string::npos)
            << e.what();
    }
    CollectionAlignment oneKept = alignmentOf(3, 32);
    oneKept.kept[1] = oneKept.kept[2] = false;
    EXPECT_THROW(buildSubspace(canvases, oneKept, p, kWhite, 2), InputError);
}

TEST(Subspace, IdenticalImagesHaveNoVarianceAndStayFinite) {
    const Image c = disc(32, 0.4f, 0.5f, 0.6f);
    SubspaceParams p;
    p.resolution = 8;
    const Subspace s = buildSubspace({c, c, c, c}, alignmentOf(4, 32), p, kWhite, 2);
    EXPECT_EQ(s.size(), 0);
    const VarianceExplained v = varianceExplained(s, 20);
    EXPECT_EQ(v.total, 1.0);  // nothing to explain: documented as all of it
    s.validate();
}

TEST(Subspace, WeightsSeparateColourAndShape) {
    // Colour and deformation both vary; α = 1 keeps colour only, α = 0 shape only.
    std::vector<Image> canvases;
    std::vector<Flow> flows;
    for (int k = 0; k < 4; ++k) {
        canvases.push_back(disc(32, 0.2f + 0.2f * float(k), 0.4f, 0.3f));
        flows.push_back(test::smoothWarp(32, 32, 1.0 + k, uint32_t(k + 1)));
    }
    SubspaceParams p;
    p.resolution = 8;
    p.colourWeight = 1.0;
    const Subspace colour = buildSubspace(canvases, alignmentOf(4, 32, flows), p, kWhite, 2);
    p.colourWeight = 0.0;
    const Subspace shape = buildSubspace(canvases, alignmentOf(4, 32, flows), p, kWhite, 2);
    ASSERT_GT(colour.size(), 0);
    ASSERT_GT(shape.size(), 0);
    for (int i = 3 * 64; i < 5 * 64; ++i) EXPECT_EQ(colour.basis[0][size_t(i)], 0.0f);
    for (int i = 0; i < 3 * 64; ++i) EXPECT_EQ(shape.basis[0][size_t(i)], 0.0f);
    // Reconstruction keeps the unweighted block at the mean, finite.
    const std::vector<float> r = reconstruct(shape, shape.coordinates[0]);
    for (int i = 0; i < 3 * 64; ++i) EXPECT_EQ(r[size_t(i)], shape.mean[size_t(i)]);
    for (float v : r) EXPECT_TRUE(std::isfinite(v));
}

TEST(Subspace, TransparentSamplesTakeTheOthersMeanColour) {
    // Image 0 is a small disc, image 1 a large one: outside the small disc, image 0's colour
    // is image 1's there.
    std::vector<Image> canvases = {disc(32, 0.1f, 0.1f, 0.1f, 0.15),
                                   disc(32, 0.8f, 0.6f, 0.4f, 0.45)};
    SubspaceParams p;
    p.resolution = 8;
    const Subspace s = buildSubspace(canvases, alignmentOf(2, 32), p, kWhite, 2);
    const std::vector<float> v0 = reconstruct(s, s.coordinates[0]);
    const int px = 1 * 8 + 2;  // inside the large disc, outside the small one
    EXPECT_NEAR(v0[size_t(3 * px)], 0.8f, 0.02);
}

TEST(Subspace, RefusesBadInput) {
    SubspaceParams p;
    p.resolution = 1;
    EXPECT_THROW(buildSubspace({disc(32, 1, 0, 0)}, alignmentOf(1, 32), p, kWhite), InputError);
    CollectionAlignment none = alignmentOf(1, 32);
    none.kept[0] = false;
    EXPECT_THROW(buildSubspace({disc(32, 1, 0, 0)}, none, SubspaceParams{}, kWhite), InputError);
    EXPECT_THROW(buildSubspace({disc(32, 1, 0, 0), disc(16, 1, 0, 0)}, alignmentOf(2, 32),
                               SubspaceParams{}, kWhite),
                 InvariantError);  // canvases of two sizes: a caller's bug
}

TEST(AlignmentPictures, TheSheetHasATripleAnImageAndTheGraphAThumbnailPerImage) {
    std::vector<Image> canvases;
    for (int k = 0; k < 3; ++k) canvases.push_back(disc(32, 0.2f * float(k + 1), 0.5f, 0.4f));
    CollectionAlignment al = alignmentOf(3, 32);
    al.ssim = {1.0, 0.4, 0.9};
    const Image sheet = alignmentSheet(canvases, al, 1, 2);
    EXPECT_EQ(sheet.channels(), 4);
    EXPECT_GT(sheet.width(), 3 * 32);
    EXPECT_GT(sheet.height(), 3 * 32);
    const Image graph = alignmentGraphPicture(canvases, al, 24, 2);
    EXPECT_GT(graph.width(), 24);
    EXPECT_EQ(countNonFinite(graph.view()), 0);
    EXPECT_TRUE(alignmentGraphPicture({}, CollectionAlignment{}).empty());
    EXPECT_THROW(alignmentSheet({canvases[0]}, al), InvariantError);
}
