#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include <appear/subspace/baselines.h>
#include <appear/util/error.h>

using namespace appear;

TEST(RigidMls, IdentityTranslationAndRotation) {
    EXPECT_EQ(meanEndPointError(rigidMlsFlow(20, 20, {}), Flow(20, 20)), 0.0);
    // One move: a translation everywhere (backward: the output samples the source 3 px left).
    // Every pixel: with one move μ is rounding noise, and once its direction was taken for a
    // rotation, scattering pixels of a 131 x 100 image (the demo's fish) across it.
    for (const auto& [w, h, m] : {std::tuple{20, 20, PointMove{5.5, 5.5, 8.5, 5.5}},
                                  std::tuple{131, 100, PointMove{10, 45, 10, 30}}}) {
        const Flow t = rigidMlsFlow(w, h, {m});
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                ASSERT_NEAR(t.dx(x, y), m.fromX - m.toX, 1e-4) << x << "," << y;
                ASSERT_NEAR(t.dy(x, y), m.fromY - m.toY, 1e-4) << x << "," << y;
            }
    }
    // Two moves of a quarter turn about (10.5, 10.5): (20.5, 10.5) -> (10.5, 20.5) keeps the
    // centre; the output point (10.5, 15.5) comes from the source point (15.5, 10.5).
    const Flow r = rigidMlsFlow(32, 32, {{10.5, 10.5, 10.5, 10.5}, {20.5, 10.5, 10.5, 20.5}});
    EXPECT_NEAR(10.5 + r.dx(10, 15), 15.5, 1e-4);
    EXPECT_NEAR(15.5 + r.dy(10, 15), 10.5, 1e-4);
    // On a control point the map is exact.
    EXPECT_NEAR(10.5 + r.dx(10, 20), 20.5, 1e-6);
    EXPECT_THROW(rigidMlsFlow(4, 4, {{NAN, 0, 0, 0}}), InputError);
}

TEST(RigidMls, OnePointIsTheFlowsMapThere) {
    const std::vector<PointMove> moves = {
        {10.5, 10.5, 12.5, 9.5}, {20.5, 10.5, 11.5, 21.5}, {5.5, 25.5, 7.5, 24.5}};
    const Flow f = rigidMlsFlow(32, 32, moves);
    for (int y = 0; y < 32; y += 5)
        for (int x = 0; x < 32; x += 3) {
            const auto [sx, sy] = rigidMlsSource(32, 32, moves, x + 0.5, y + 0.5);
            ASSERT_NEAR(sx, x + 0.5 + f.dx(x, y), 1e-4) << x << "," << y;
            ASSERT_NEAR(sy, y + 0.5 + f.dy(x, y), 1e-4) << x << "," << y;
        }
    const auto [ox, oy] = rigidMlsSource(32, 32, moves, 11.5, 21.5);  // on a control point
    EXPECT_EQ(ox, 20.5);
    EXPECT_EQ(oy, 10.5);
    const auto [ix, iy] = rigidMlsSource(32, 32, {}, 3.25, 4.75);  // no move: the identity
    EXPECT_EQ(ix, 3.25);
    EXPECT_EQ(iy, 4.75);
    EXPECT_THROW(rigidMlsSource(4, 4, {{0, 0, INFINITY, 0}}, 1, 1), InputError);
}

TEST(PropagateStrokes, NoStrokeKeepsTheQueryAndAStrokeColoursItsRegion) {
    const int w = 48, h = 24;
    Image q(w, h, 4), strokes(w, h, 4, 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = x < 24 ? 0.3f : 0.7f;  // two grey regions
            q.at(x, y, 0) = q.at(x, y, 1) = q.at(x, y, 2) = v, q.at(x, y, 3) = 1;
        }
    const Image same = propagateStrokes(q.view(), strokes.view());
    for (int64_t i = 0; i < same.pixelCount(); ++i)
        for (int c = 0; c < 4; ++c) ASSERT_NEAR(same.data()[4 * i + c], q.data()[4 * i + c], 1e-4);
    for (int y = 8; y < 16; ++y)
        for (int x = 4; x < 10; ++x)
            strokes.at(x, y, 0) = 0.8f, strokes.at(x, y, 1) = 0.1f, strokes.at(x, y, 2) = 0.1f,
                             strokes.at(x, y, 3) = 1;
    const Image red = propagateStrokes(q.view(), strokes.view());
    EXPECT_GT(red.at(18, 12, 0), red.at(18, 12, 1) + 0.05f);  // the stroke's region turns red
    EXPECT_LT(std::abs(red.at(40, 12, 0) - red.at(40, 12, 1)), 0.05f);  // across the edge, grey
    for (float v : red.values()) EXPECT_TRUE(std::isfinite(v));
}

// The common approach is its two steps in order: nothing asked gives the instance back; the
// strokes alone are propagateStrokes; a move alone is the rigid MLS warp.
TEST(CommonApproachEdit, IsTheStrokeSpreadThenTheMlsWarp) {
    const int w = 32, h = 16;
    Image q(w, h, 4), strokes(w, h, 4, 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            q.at(x, y, 0) = 0.1f + 0.02f * float(x), q.at(x, y, 1) = 0.4f, q.at(x, y, 2) = 0.3f,
                       q.at(x, y, 3) = 1;
    EXPECT_EQ(commonApproachEdit(q.view(), Image(), {}).values(), q.values());
    for (int x = 2; x < 8; ++x) strokes.at(x, 8, 0) = 0.9f, strokes.at(x, 8, 3) = 1;
    EXPECT_EQ(commonApproachEdit(q.view(), strokes, {}, 2).values(),
              propagateStrokes(q.view(), strokes.view(), {}, 2).values());
    const std::vector<PointMove> moves = {{16, 8, 20, 8}};
    EXPECT_EQ(commonApproachEdit(q.view(), Image(), moves, 2).values(),
              warpRgbaByFlow(q.view(), rigidMlsFlow(w, h, moves, 2), 2).values());
}
