#include <gtest/gtest.h>

#include <cmath>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/manifold/reduce.h>
#include <appear/subspace/colourisation.h>
#include <appear/subspace/edit_evaluation.h>
#include <appear/subspace/edit_quality.h>
#include <appear/subspace/edit_tasks.h>
#include <appear/util/error.h>

using namespace appear;

namespace {

Lab labAt(const Image& im, int x, int y) {
    return linearRgbToLab(Rgb{im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2)});
}

// An opaque ellipse on a transparent frame whose colour runs from `left` to `right` across it
// (shading, so that a warp and a recolouring are visible), the rest transparent garbage RGB.
Image ellipse(int w, int h, const float left[3], const float right[3], double rx = 0.35) {
    Image im(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double u = (x + 0.5) / w - 0.5, v = (y + 0.5) / h - 0.5;
            const bool in = (u / rx) * (u / rx) + (v / 0.3) * (v / 0.3) < 1;
            const float t = float((x + 0.5) / w);
            for (int c = 0; c < 3; ++c)
                im.at(x, y, c) = in ? (1 - t) * left[c] + t * right[c] : 0.37f;
            im.at(x, y, 3) = in ? 1.0f : 0.0f;
        }
    return im;
}

}  // namespace

TEST(ColouriseLevin, EachRegionTakesItsStrokesChromaAndKeepsItsLightness) {
    const int w = 40, h = 20;
    Image q(w, h, 4), strokes(w, h, 4, 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = x < 20 ? 0.2f : 0.6f;  // two grey regions, a sharp edge between
            for (int c = 0; c < 3; ++c) q.at(x, y, c) = v;
            q.at(x, y, 3) = y == 0 ? 0.0f : 1.0f;  // the top row is outside the instance
        }
    const float red[3] = {0.5f, 0.05f, 0.05f}, blue[3] = {0.1f, 0.2f, 0.8f};
    for (int y = 8; y < 12; ++y)
        for (int x = 4; x < 8; ++x)
            for (int c = 0; c < 4; ++c)
                strokes.at(x, y, c) = c < 3 ? red[c] : 1,
                                 strokes.at(x + 28, y, c) = c < 3 ? blue[c] : 1;
    EXPECT_EQ(colouriseLevin(q.view(), Image(w, h, 4, 0.0f).view()).values(), q.values());
    const Image out = colouriseLevin(q.view(), strokes.view());
    const Lab r = linearRgbToLab(Rgb{red[0], red[1], red[2]}),
              b = linearRgbToLab(Rgb{blue[0], blue[1], blue[2]});
    // Lightness kept everywhere; beside each stroke its chroma; across the whole region nearer
    // its own stroke's chroma than the other's (the sharp edge holds the colours apart, though
    // with a 4 x 4 stroke in a 20-column region some of the other leaks in, as in the paper).
    auto chromaDistance = [](const Lab& c, const Lab& s) {
        return std::hypot(c.a - s.a, c.b - s.b);
    };
    for (int x = 0; x < w; ++x) {
        const Lab c = labAt(out, x, 15), o = labAt(q, x, 15);
        EXPECT_NEAR(c.L, o.L, 0.5) << x;
        const Lab& own = x < 20 ? r : b;
        const Lab& other = x < 20 ? b : r;
        EXPECT_LT(chromaDistance(c, own), chromaDistance(c, other)) << x;
        if (x == 3 || x == 8 || x == 31 || x == 36) {
            EXPECT_LT(chromaDistance(c, own), 3) << x;
        }
    }
    for (int x = 0; x < w; ++x)
        for (int c = 0; c < 4; ++c) ASSERT_EQ(out.at(x, 0, c), q.at(x, 0, c));  // outside: as is
    for (float v : out.values()) ASSERT_TRUE(std::isfinite(v));
    EXPECT_THROW(colouriseLevin(q.view(), Image(w, h, 3).view()), InputError);
    EXPECT_THROW(colouriseLevin(q.view(), Image(w + 1, h, 4).view()), InputError);
}

TEST(EditTasks, StartsAreKnownTransformsOfTheMemberAndStrokesAndMovesComeFromIt) {
    const float a[3] = {0.6f, 0.3f, 0.1f}, b[3] = {0.1f, 0.4f, 0.2f};
    const Image member = ellipse(80, 60, a, b), other = ellipse(80, 60, b, a);
    EditTaskParams p;
    const std::vector<EditTask> tasks = makeEditTasks(member.view(), p, 0, &other);
    ASSERT_EQ(tasks.size(), 4u);  // hue +120, hue +240, palette, warp
    const EditTask& hue = tasks[0];
    EXPECT_EQ(hue.label, "hue +120");
    const int pad = int(std::lround(p.padding * 80));
    EXPECT_EQ(hue.target.width(), 80 + 2 * pad);
    int discs = 0;
    for (int y = 0; y < hue.target.height(); ++y)
        for (int x = 0; x < hue.target.width(); ++x) {
            if (hue.target.at(x, y, 3) < 1) {
                ASSERT_EQ(hue.start.at(x, y, 3), hue.target.at(x, y, 3));
                continue;
            }
            // A hue turn keeps lightness (up to the clip into the cube) and turns the hue.
            const Lab s = labAt(hue.start, x, y), t = labAt(hue.target, x, y);
            EXPECT_NEAR(s.L, t.L, 1.5);
            if (hue.strokes.at(x, y, 3) > 0) {
                ++discs;
                EXPECT_LT(deltaE2000(labAt(hue.strokes, x, y), t), 6);  // the member's own colour
            }
        }
    EXPECT_GT(discs, 3 * 10);  // three discs of radius 4
    EXPECT_EQ(tasks[2].label, "palette");
    const EditTask& warp = tasks[3];
    ASSERT_EQ(warp.kind, EditTaskKind::Warp);
    ASSERT_EQ(warp.moves.size(), 3u);
    for (const PointMove& m : warp.moves) {  // the start's point shows what the target has there
        const Lab s = labAt(warp.start, int(m.fromX), int(m.fromY));
        const Lab t = labAt(warp.target, int(std::floor(m.toX)), int(std::floor(m.toY)));
        EXPECT_LT(deltaE2000(s, t), 4);
        EXPECT_GT(std::hypot(m.toX - m.fromX, m.toY - m.fromY), 0.0);
    }
    // Seeded: the same tasks again; another member index, other strokes.
    EXPECT_EQ(makeEditTasks(member.view(), p, 0, &other)[0].strokes.values(), hue.strokes.values());
    EXPECT_NE(makeEditTasks(member.view(), p, 1, &other)[0].strokes.values(), hue.strokes.values());
    EXPECT_THROW(makeEditTasks(Image(10, 10, 3).view(), p), InputError);
    EXPECT_THROW(makeEditTasks(Image(10, 10, 4, 0.0f).view(), p), InputError);
}

TEST(EditTasks, TheClassShapeTaskUndoesItsShareOfTheMembersOwnDeformation) {
    // A member shifted by 8 canvas pixels from the reference (f constant): the start keeps half
    // the shift, so its pixel x is the member's at x + 4 canvas pixels, in the member's pixels.
    const float a[3] = {0.6f, 0.3f, 0.1f}, b[3] = {0.1f, 0.4f, 0.2f};
    const Image member = ellipse(80, 60, a, b), other = ellipse(80, 60, b, a);
    EditTaskParams p;
    const Image padded = paddedMember(member.view(), p.padding);
    const int canvas = 64;
    Flow f(canvas, canvas);
    for (int y = 0; y < canvas; ++y)
        for (int x = 0; x < canvas; ++x) f.set(x, y, 8.0f, -2.0f);
    const Flow d = classShapeWarp(f, padded.width(), padded.height(), 0.5);
    ASSERT_EQ(d.width(), padded.width());
    ASSERT_EQ(d.height(), padded.height());
    const double k = double(padded.width()) / canvas;  // member pixels per canvas pixel
    for (int y = 0; y < d.height(); y += 7)
        for (int x = 0; x < d.width(); x += 7) {
            ASSERT_NEAR(d.dx(x, y), 4 * k, 0.05) << x << "," << y;
            ASSERT_NEAR(d.dy(x, y), -1 * k, 0.05) << x << "," << y;
        }
    const Flow whole = classShapeWarp(f, padded.width(), padded.height(), 1.0);
    EXPECT_NEAR(whole.dx(40, 40), 8 * k, 0.05);  // all undone: the start on the reference
    const std::vector<EditTask> tasks = makeEditTasks(member.view(), p, 0, &other, &d);
    ASSERT_EQ(tasks.size(), 5u);  // hue +120, hue +240, palette, warp, class shape
    EXPECT_EQ(tasks[3].label, "warp");
    EXPECT_EQ(tasks[3].moves.size(), makeEditTasks(member.view(), p, 0, &other)[3].moves.size());
    const EditTask& shape = tasks[4];
    EXPECT_EQ(shape.label, "class shape");
    ASSERT_EQ(shape.kind, EditTaskKind::Shape);
    ASSERT_EQ(shape.moves.size(), 3u);
    for (const PointMove& m : shape.moves) {
        EXPECT_NEAR(m.toX - m.fromX, 4 * k, 0.05);
        EXPECT_NEAR(m.toY - m.fromY, -k, 0.05);
    }
    // The start is the member moved left by the warp: its left rim lies 4k pixels left of it.
    auto leftRim = [](const Image& im, int y) {
        for (int x = 0; x < im.width(); ++x)
            if (im.at(x, y, 3) >= 0.5f) return x;
        return -1;
    };
    const int y = padded.height() / 2;
    EXPECT_NEAR(leftRim(shape.target, y) - leftRim(shape.start, y + int(std::lround(k))), 4 * k,
                1.5);
    EXPECT_THROW(makeEditTasks(member.view(), p, 0, &other, &f), InputError);  // wrong size
    p.classShapeShare = 0;
    EXPECT_THROW(p.validate(), InputError);
}

TEST(EditQuality, TheTargetScoresZeroAndChangesAreCounted) {
    const float a[3] = {0.6f, 0.3f, 0.1f}, b[3] = {0.5f, 0.35f, 0.1f};
    const std::vector<EditTask> tasks = makeEditTasks(ellipse(60, 40, a, b).view(), {});
    CompactColors colours;
    const Lab o = linearRgbToLab(Rgb{0.55, 0.32, 0.1});
    colours.space = SourceSpace::Lab;
    colours.points = {Rgb{o.L, o.a, o.b}};
    colours.density = {1};
    colours.cells = {{0, 0, 0}};
    ReductionParams rp;
    rp.dim = 1;
    const ManifoldProjector orange(reduce(colours, rp));
    const EditTask& t = tasks[0];
    const EditQuality exact = measureEdit(t, t.target.view(), orange);
    EXPECT_EQ(exact.deltaE, 0.0);
    EXPECT_EQ(exact.alphaIoU, 1.0);
    EXPECT_EQ(exact.outsideChanged, 0);
    EXPECT_LT(exact.strokeDeltaE, 3);
    EXPECT_EQ(exact.implausible, 0.0);  // every colour near the one orange
    const EditQuality none = measureEdit(t, t.start.view(), orange);
    EXPECT_GT(none.deltaE, 10);
    EXPECT_GT(none.strokeDeltaE, 10);
    EXPECT_GT(none.implausible, 0.9);  // the turned hue is far from orange
    Image touched = t.target;
    touched.at(0, 0, 0) += 0.25f;  // a transparent pixel's colour
    EXPECT_EQ(measureEdit(t, touched.view(), orange).outsideChanged, 1);
    EXPECT_THROW(measureEdit(t, Image(3, 3, 4).view(), orange), InputError);
}

TEST(EditEvaluation, EveryMemberHeldOutOnceWithEveryMethodMeasured) {
    const float colours[4][3] = {
        {0.6f, 0.2f, 0.1f}, {0.5f, 0.3f, 0.1f}, {0.4f, 0.35f, 0.1f}, {0.55f, 0.25f, 0.15f}};
    std::vector<Image> members;
    for (int k = 0; k < 4; ++k)
        members.push_back(ellipse(48, 36, colours[k], colours[(k + 1) % 4], 0.3 + 0.03 * k));
    EditEvaluationParams p;
    p.canvas.size = 48;
    p.subspace.resolution = 8;
    p.tasks.hueRotations = {180};
    p.colourSamples = 20000;
    const EditEvaluation ev = evaluateEdits(members, p, 2);
    EXPECT_EQ(ev.members, 4);
    // Per member: 2 colour tasks (hue, palette) x 4 methods, 2 shape tasks (warp, class shape)
    // x 3 methods.
    EXPECT_EQ(ev.records.size(), 4u * (2 * 4 + 2 * 3));
    ASSERT_EQ(ev.summary.size(), 10u);  // colour 4 methods, shape and warp 3 each
    for (const EditSummary& s : ev.summary) {
        EXPECT_TRUE(std::isfinite(s.deltaE)) << s.method;
        if (s.kind == EditTaskKind::Colour) {
            EXPECT_EQ(s.outsideChanged, 0) << s.method;
        }
    }
    int wins = 0;
    for (const EditSummary& s : ev.summary) wins += s.wins;
    EXPECT_EQ(wins, 4 * 4);  // one winner per task
    ASSERT_EQ(ev.worst.size(), 3u);
    EXPECT_EQ(ev.worst[0].pictures.size(), 2u + 4);  // start, target, 4 methods
    members.pop_back(), members.pop_back();
    EXPECT_THROW(evaluateEdits(members, p), InputError);
}

TEST(PropagateResidualLevin, AStrokeCorrectsTheWholeRegionItLiesInAndNothingElse) {
    const int w = 30, h = 16;
    Image image(w, h, 4), strokes(w, h, 4, 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float shade = 0.3f + 0.01f * float(x % 3);  // a little texture
            image.at(x, y, 0) = shade, image.at(x, y, 1) = 0.5f * shade,
                           image.at(x, y, 2) = 0.2f * shade,
                           image.at(x, y, 3) = x < 2 ? 0.0f : 1.0f;
        }
    EXPECT_EQ(propagateResidualLevin(image.view(), strokes.view()).values(), image.values());
    // A stroke that agrees with the image changes nothing.
    for (int y = 6; y < 10; ++y)
        for (int x = 20; x < 24; ++x) {
            for (int c = 0; c < 3; ++c) strokes.at(x, y, c) = image.at(x, y, c);
            strokes.at(x, y, 3) = 1;
        }
    const Image agree = propagateResidualLevin(image.view(), strokes.view());
    for (size_t i = 0; i < agree.values().size(); ++i)
        ASSERT_NEAR(agree.values()[i], image.values()[i], 1e-4);
    // A darker, bluer stroke: the whole (connected, near-uniform) instance follows, lightness
    // too, far from the stroke as well; outside the instance nothing moves.
    for (int y = 6; y < 10; ++y)
        for (int x = 20; x < 24; ++x)
            strokes.at(x, y, 0) = 0.05f, strokes.at(x, y, 1) = 0.08f, strokes.at(x, y, 2) = 0.2f;
    const Image out = propagateResidualLevin(image.view(), strokes.view());
    const Lab want = linearRgbToLab(Rgb{0.05, 0.08, 0.2});
    for (int x : {3, 10, 22, 29}) {
        const Lab got = labAt(out, x, 2), was = labAt(image, x, 2);
        const Lab expected{was.L + want.L - labAt(image, 21, 7).L, want.a, want.b};
        EXPECT_LT(deltaE2000(got, expected), 3) << x;
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < 2; ++x)
            for (int c = 0; c < 4; ++c) ASSERT_EQ(out.at(x, y, c), image.at(x, y, c));
    for (float v : out.values()) ASSERT_TRUE(std::isfinite(v));
    EXPECT_THROW(propagateResidualLevin(image.view(), Image(w, h, 3).view()), InputError);
}

TEST(ColouriseLevin, APieceNoStrokeReachesKeepsItsColourAndTheSystemStaysSolvable) {
    // Two blobs separated by transparent pixels (a fruit and its detached stalk); strokes on the
    // first only. Without an anchor the second blob's rows would make the system singular.
    const int w = 20, h = 8;
    Image q(w, h, 4), strokes(w, h, 4, 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            q.at(x, y, 0) = 0.2f, q.at(x, y, 1) = 0.5f, q.at(x, y, 2) = 0.1f;
            q.at(x, y, 3) = (x < 8 || x > 11) ? 1.0f : 0.0f;
        }
    for (int y = 2; y < 5; ++y)
        for (int x = 2; x < 5; ++x)
            strokes.at(x, y, 0) = 0.6f, strokes.at(x, y, 1) = 0.1f, strokes.at(x, y, 3) = 1;
    for (const Image& out : {colouriseLevin(q.view(), strokes.view()),
                             propagateResidualLevin(q.view(), strokes.view())}) {
        EXPECT_LT(deltaE2000(labAt(out, 15, 4), labAt(q, 15, 4)), 0.5);  // the other piece
        EXPECT_GT(deltaE2000(labAt(out, 6, 6), labAt(q, 6, 6)), 20);     // the stroked one
        for (float v : out.values()) ASSERT_TRUE(std::isfinite(v));
    }
}
