#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <appear/subspace/edit.h>
#include <appear/subspace/image_edit.h>
#include <appear/subspace/stroke_folds.h>
#include <appear/subspace/subspace_render.h>
#include <appear/subspace/transfer.h>
#include <appear/util/error.h>

using namespace appear;

namespace {

const float kWhite[3] = {1, 1, 1};

Image disc(int size, float r, float g, float b, double radius = 0.3, double cx = 0.5) {
    Image c(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double u = (x + 0.5) / size - cx, v = (y + 0.5) / size - 0.5;
            const bool in = u * u + v * v < radius * radius;
            float* p = c.pixel(x, y);
            p[0] = in ? r : 1, p[1] = in ? g : 1, p[2] = in ? b : 1, p[3] = in ? 1.0f : 0.0f;
        }
    return c;
}

// A class of discs whose colour runs red -> green and whose position runs left -> right
// together (colour and shape correlated), with known backward flows (a shift).
struct Class {
    std::vector<Image> canvases;
    Subspace subspace;
};
Class discClass(int size = 48, bool colourFollows = true) {
    Class c;
    CollectionAlignment al;
    const int n = 5;
    al.graph =
        buildAlignmentGraph(std::vector<std::vector<double>>(n, std::vector<double>(n, 0.0)));
    for (int k = 0; k < n; ++k) {
        const double t = double(k) / (n - 1);
        const double cx = 0.4 + 0.2 * t;
        const double tc = colourFollows ? t : 0.0;
        c.canvases.push_back(
            disc(size, float(0.9 - 0.8 * tc), float(0.1 + 0.8 * tc), 0.2f, 0.3, cx));
        Flow f(size, size);  // reference (k = 0, centre 0.4) -> image k: a shift right
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) f.set(x, y, float((cx - 0.4) * size), 0.0f);
        al.backward.push_back(f), al.forward.push_back(f);
    }
    al.kept.assign(n, true), al.ssim.assign(n, 1.0);
    SubspaceParams p;
    p.resolution = 8;
    c.subspace = buildSubspace(c.canvases, al, p, kWhite, 2);
    return c;
}

Flow shift(int size, float dx) {
    Flow f(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) f.set(x, y, dx, 0.0f);
    return f;
}

}  // namespace

TEST(SolveEdit, ATrainingImageIsItsOwnClosestPoint) {
    const Class c = discClass();
    const EditTarget t =
        editTarget(c.subspace, c.canvases[2], shift(48, 0.1f * 48), Image(), {}, EditParams{}, 2);
    const std::vector<float> x = solveEdit(c.subspace, t, EditParams{});
    ASSERT_EQ(x.size(), c.subspace.coordinates[2].size());
    // The main coordinate matches (the minor ones carry the edge samples' differences between
    // the filled training vector and the query's, and the prior holds them near 0).
    EXPECT_NEAR(x[0], c.subspace.coordinates[2][0], 0.05 * std::sqrt(c.subspace.eigenvalues[0]));
    // The reconstruction reproduces the image where it is opaque.
    std::vector<float> alpha;
    const std::vector<float> v = imageVector(c.canvases[2], shift(48, 0.1f * 48), 8, &alpha);
    const std::vector<float> r = reconstruct(c.subspace, x);
    for (int i = 0; i < 64; ++i) {
        if (alpha[size_t(i)] <= 0.99f) continue;
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(r[size_t(3 * i + k)], v[size_t(3 * i + k)], 0.03) << i;
    }
}

TEST(SolveEdit, AGreenStrokeMovesTheDiscRightToo) {
    // Colour and position are correlated in the class: painting the reference disc green makes
    // the plausible result a green disc further right (colour and shape locked together).
    const Class c = discClass();
    Image strokes(48, 48, 4, 0.0f);
    for (int y = 14; y < 34; ++y)
        for (int x = 10; x < 28; ++x)
            strokes.at(x, y, 1) = 0.9f, strokes.at(x, y, 0) = 0.1f, strokes.at(x, y, 2) = 0.2f,
                             strokes.at(x, y, 3) = 1;
    const EditTarget t =
        editTarget(c.subspace, c.canvases[0], Flow(48, 48), strokes, {}, EditParams{}, 2);
    const std::vector<float> v = reconstruct(c.subspace, solveEdit(c.subspace, t, EditParams{}));
    const int centre = 4 * 8 + 3;                          // inside the disc on the 8 x 8 grid
    EXPECT_GT(v[size_t(3 * centre + 1)], 0.6f);            // green
    EXPECT_GT(v[size_t(3 * 64 + 2 * centre)] * 48, 3.0f);  // moved right by several pixels
}

TEST(SolveEdit, AMoveAsksForItsOwnOffsetWhereverItLiesBetweenSamples) {
    // The class's shape is a shift right, its colour the same throughout. A move by 4.8 px asks
    // for that offset at its point, with the fall-off around it, so the solved shift must not
    // depend on where between the subspace samples the point lies (centres at 15 and 21 here):
    // the rule it replaced moved the nearest sample's centre onto the target instead, which asked
    // for 2 px from x = 18.2 and for 4.8 px from x = 21.
    const Class c = discClass(48, false);
    EditParams p;
    auto shiftFor = [&](double fromX) {
        const std::vector<PointMove> moves = {{fromX, 24.0, fromX + 4.8, 24.0}};
        const EditTarget t =
            editTarget(c.subspace, c.canvases[0], Flow(48, 48), Image(), moves, p, 2);
        const std::vector<float> v = reconstruct(c.subspace, solveEdit(c.subspace, t, p));
        return double(v[size_t(3 * 64 + 2 * (4 * 8 + 3))]) *
               48;  // the class's shift, read at one sample
    };
    const double between = shiftFor(18.2), onCentre = shiftFor(21.0);
    EXPECT_NEAR(between, onCentre, 0.1 * onCentre);
    // The fall-off and the floor that keeps the rest in place share the move: the uniform shift is
    // the weighted mean of the wanted offsets, here about 0.45 of it.
    EXPECT_GT(between, 0.35 * 4.8);
    EXPECT_LT(between, 4.8);
}

TEST(SolveEdit, HardCasesStayFinite) {
    const Class c = discClass();
    // Strokes entirely outside the query's alpha, a move from outside the canvas, μ = 0, and
    // colourising with no stroke at all: documented, finite results.
    Image strokes(48, 48, 4, 0.0f);
    for (int x = 0; x < 48; ++x) strokes.at(x, 0, 0) = 1, strokes.at(x, 0, 3) = 1;
    EditParams p;
    p.prior = 0;
    const std::vector<PointMove> moves = {{-30, -30, 200, 10}};
    const EditTarget t = editTarget(c.subspace, c.canvases[1], Flow(48, 48), strokes, moves, p, 2);
    for (float x : solveEdit(c.subspace, t, p)) EXPECT_TRUE(std::isfinite(x));
    p.colourise = true;
    const EditTarget none = editTarget(c.subspace, c.canvases[1], Flow(48, 48), Image(), {}, p, 2);
    for (float x : solveEdit(c.subspace, none, p)) EXPECT_TRUE(std::isfinite(x));
    PointMove bad{0, NAN, 1, 1};
    EXPECT_THROW(editTarget(c.subspace, c.canvases[1], Flow(48, 48), Image(), {bad}, p, 2),
                 InputError);
    EditParams negative;
    negative.prior = -1;
    EXPECT_THROW(negative.validate(), InputError);
}

TEST(TransferEdit, MeanGuidanceRecolourKeepsShapeWhenAskedAndIsFinite) {
    const Class c = discClass();
    const std::vector<float> green = reconstruct(c.subspace, c.subspace.coordinates[4]);
    TransferParams colourOnly;
    colourOnly.applyShape = false;
    // At twice the canvas resolution, as for a full-size query.
    const Image query = disc(96, 0.9f, 0.1f, 0.2f, 0.3, 0.4);
    const Image out = transferEdit(c.subspace, query, Flow(48, 48), green, colourOnly, 2);
    ASSERT_EQ(out.width(), 96);
    // Same alpha (shape kept), green inside.
    EXPECT_EQ(out.at(38, 48, 3), 1.0f);
    EXPECT_GT(out.at(38, 48, 1), 0.6f);
    EXPECT_LT(out.at(38, 48, 0), 0.4f);
    for (float v : out.values()) ASSERT_TRUE(std::isfinite(v));
    // With the shape applied the disc moves right: its left edge becomes transparent.
    const Image moved = transferEdit(c.subspace, query, Flow(48, 48), green, TransferParams{}, 2);
    EXPECT_LT(moved.at(14, 48, 3), 0.5f);
    EXPECT_GT(moved.at(60, 48, 3), 0.5f);
}

TEST(EditImage, AnEmptyEditGivesTheImageBackAndAColourEditKeepsItsOutline) {
    const Class c = discClass();
    // A query between the class's members, with transparent pixels of arbitrary colour.
    Image query = disc(48, 0.6f, 0.45f, 0.2f, 0.3, 0.47);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x)
            if (query.at(x, y, 3) == 0) query.at(x, y, 0) = 0.123f;
    ImageEdit none;
    const ImageEditResult same = editImage(c.subspace, nullptr, query.view(), none, {}, 2);
    double worst = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            ASSERT_EQ(same.edited.at(x, y, 3), query.at(x, y, 3)) << x << "," << y;
            if (query.at(x, y, 3) == 1)
                for (int k = 0; k < 3; ++k)
                    worst = std::max(worst,
                                     double(std::abs(same.edited.at(x, y, k) - query.at(x, y, k))));
        }
    EXPECT_LT(worst, 0.02);  // the locally rigid colour transfer to the image's own colours
    // The thesis's literal transfer replaces the image by its projection instead.
    ImageEdit literal;
    literal.edit.keepResidual = false;
    EXPECT_NE(editImage(c.subspace, nullptr, query.view(), literal, {}, 2).edited.values(),
              same.edited.values());
    // A green stroke, colour only: alpha and the transparent pixels come back bit for bit, and
    // the stroke's pixels take its colour (honoured after the subspace's change).
    ImageEdit green;
    green.strokes = Image(48, 48, 4, 0.0f);
    for (int y = 20; y < 28; ++y)
        for (int x = 20; x < 28; ++x)
            green.strokes.at(x, y, 0) = 0.1f, green.strokes.at(x, y, 1) = 0.9f,
                                   green.strokes.at(x, y, 2) = 0.2f, green.strokes.at(x, y, 3) = 1;
    green.transfer.applyShape = false;
    const ImageEditResult g = editImage(c.subspace, nullptr, query.view(), green, {}, 2);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            ASSERT_EQ(g.edited.at(x, y, 3), query.at(x, y, 3));
            if (query.at(x, y, 3) == 0) {
                for (int k = 0; k < 3; ++k) ASSERT_EQ(g.edited.at(x, y, k), query.at(x, y, k));
            }
        }
    EXPECT_GT(g.edited.at(24, 24, 1), g.edited.at(24, 24, 0) + 0.3f);
    for (float v : g.edited.values()) ASSERT_TRUE(std::isfinite(v));
}

namespace {

// Two square strokes of one colour, left and right on a 48 px disc.
Image twoStrokes(float r, float g, float b) {
    Image s(48, 48, 4, 0.0f);
    for (int y = 21; y < 27; ++y)
        for (int x : {14, 15, 16, 17, 30, 31, 32, 33})
            s.at(x, y, 0) = r, s.at(x, y, 1) = g, s.at(x, y, 2) = b, s.at(x, y, 3) = 1;
    return s;
}

}  // namespace

TEST(StrokeFolds, OneFoldPerStrokeWithTheOthersLeftAndNoneForASingleStroke) {
    const Image s = twoStrokes(0.1f, 0.9f, 0.2f);
    const std::vector<StrokeFold> folds = strokeFolds(s.view());
    ASSERT_EQ(folds.size(), 2u);
    for (const StrokeFold& f : folds) {
        EXPECT_EQ(f.pixels.size(), 24u);
        for (int64_t i : f.pixels) ASSERT_EQ(f.others.at(int(i % 48), int(i / 48), 3), 0.0f);
    }
    EXPECT_EQ(folds[0].others.at(31, 22, 3), 1.0f);  // the right stroke stays in the left's fold
    EXPECT_NEAR(strokeError(s.view(), s.view(), folds[0].pixels), 0.0, 1e-9);
    Image one = s;
    for (int y = 0; y < 48; ++y)
        for (int x = 24; x < 48; ++x) one.at(x, y, 3) = 0;
    EXPECT_TRUE(strokeFolds(one.view()).empty());
}

TEST(EditImage, StrokesInAColourTheClassLacksAreNotPushedThroughTheClass) {
    // The class runs red -> green; blue strokes ask for what no member has: each stroke is
    // predicted better from the other without the class's change than with all of it.
    const Class c = discClass();
    const Image query = disc(48, 0.5f, 0.5f, 0.2f, 0.3, 0.5);
    ImageEdit blue;
    blue.strokes = twoStrokes(0.1f, 0.2f, 0.9f);
    blue.transfer.applyShape = false;
    const ImageEditResult b = editImage(c.subspace, nullptr, query.view(), blue, {}, 2);
    EXPECT_TRUE(b.colourised || b.changeShare < 1) << "share " << b.changeShare;
    EXPECT_GT(b.edited.at(24, 24, 2), b.edited.at(24, 24, 1) + 0.3f);  // blue between the strokes
    // Checking can be turned off: all of the change, as the edit was.
    blue.edit.validateChange = false;
    const ImageEditResult all = editImage(c.subspace, nullptr, query.view(), blue, {}, 2);
    EXPECT_EQ(all.changeShare, 1.0);
    EXPECT_FALSE(all.colourised);
    for (float v : b.edited.values()) ASSERT_TRUE(std::isfinite(v));
}
