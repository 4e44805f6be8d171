// Stroke painting (the JSON polylines, the graph picture's edges) and hole filling (what an
// in-place instance edit leaves behind).
#include <appear/image/draw.h>
#include <appear/image/fill_holes.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

TEST(DrawPolyline, CoversItsWidthAntialiasedAndNoMore) {
    Image img(40, 20, 4, 0.0f);
    const float red[4] = {1, 0, 0, 1};
    const Point2 line[2] = {{5, 10}, {35, 10}};
    drawPolyline(img.view(), line, 4, red);
    EXPECT_FLOAT_EQ(img.at(20, 9, 3), 1.0f);  // centre 9.5: 0.5 from the line
    EXPECT_FLOAT_EQ(img.at(20, 9, 0), 1.0f);
    EXPECT_FLOAT_EQ(img.at(20, 7, 3), 0.0f);  // centre 7.5: 2.5 from the line, width/2 + 0.5 = 2.5
    EXPECT_NEAR(img.at(20, 8, 3), 1.0f,
                1e-6);  // 1.5 from the line: fully inside the 2-pixel half width
    EXPECT_FLOAT_EQ(img.at(20, 2, 3), 0.0f);
    EXPECT_FLOAT_EQ(img.at(38, 10, 3), 0.0f);  // past the round cap
    EXPECT_GT(img.at(36, 10, 3), 0.0f);        // within it
}

TEST(DrawPolyline, JointsAreNotPaintedTwiceAndOverKeepsWhatIsBelow) {
    Image img(30, 30, 4, 0.0f);
    const float half[4] = {0, 0, 1, 0.5f};
    const Point2 corner[3] = {{5, 5}, {15, 15}, {25, 5}};
    drawPolyline(img.view(), corner, 3, half);
    EXPECT_NEAR(img.at(15, 14, 3), 0.5f, 1e-6);  // at the joint: once, not 0.75
    // Half-transparent blue over opaque green: half each, alpha 1.
    Image green(8, 8, 4, 0.0f);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) green.at(x, y, 1) = 1, green.at(x, y, 3) = 1;
    const Point2 dot[1] = {{4, 4}};
    drawPolyline(green.view(), dot, 6, half);
    EXPECT_NEAR(green.at(4, 4, 1), 0.5f, 1e-6);
    EXPECT_NEAR(green.at(4, 4, 2), 0.5f, 1e-6);
    EXPECT_FLOAT_EQ(green.at(4, 4, 3), 1.0f);
}

TEST(DrawPolyline, BadInputIsRefusedAndPointsOutsideAreClipped) {
    Image img(10, 10, 4, 0.0f);
    const float c[4] = {1, 1, 1, 1};
    const Point2 far[2] = {{-100, -100}, {-50, -60}};
    drawPolyline(img.view(), far, 3, c);
    for (float v : img.values()) EXPECT_EQ(v, 0.0f);
    const Point2 across[2] = {{-100, 5}, {100, 5}};
    drawPolyline(img.view(), across, 2, c);
    EXPECT_FLOAT_EQ(img.at(0, 4, 3), 1.0f);
    const Point2 bad[1] = {{NAN, 1}};
    EXPECT_THROW(drawPolyline(img.view(), bad, 2, c), InputError);
    EXPECT_THROW(drawPolyline(img.view(), across, 0, c), InputError);
    Image rgb(4, 4, 3);
    EXPECT_THROW(drawPolyline(rgb.view(), across, 2, c), InputError);
}

TEST(PaintStrokes, PaintsInOrderOnTransparent) {
    Stroke a, b;
    a.points = {{2, 5}, {18, 5}}, a.width = 4;
    a.rgba[0] = 1;
    b.points = {{10, 0}, {10, 10}}, b.width = 2;
    b.rgba[2] = 1;
    const Image img = paintStrokes(20, 10, {a, b});
    EXPECT_FLOAT_EQ(img.at(10, 5, 2), 1.0f);  // b over a
    EXPECT_FLOAT_EQ(img.at(4, 5, 0), 1.0f);
    EXPECT_FLOAT_EQ(img.at(4, 9, 3), 0.0f);
}

TEST(FillHoles, FillsFromAroundAndKeepsKnownPixels) {
    // A horizontal ramp with a hole in the middle.
    Image img(32, 16, 3);
    std::vector<float> known(32 * 16, 1.0f);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) {
            for (int k = 0; k < 3; ++k) img.at(x, y, k) = float(x) / 31.0f;
            if (x >= 12 && x < 20 && y >= 4 && y < 12) {
                known[size_t(y) * 32 + x] = 0.0f;
                img.at(x, y, 0) = 100.0f;  // what was there must not leak
            }
        }
    const Image out = fillHoles(img.view(), known);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) {
            if (known[size_t(y) * 32 + x] == 1.0f) {
                EXPECT_EQ(out.at(x, y, 0), img.at(x, y, 0));
            } else {
                // Between the hole's borders' values, ordered left to right within a tolerance.
                EXPECT_GE(out.at(x, y, 0), 11.0f / 31 - 0.05f);
                EXPECT_LE(out.at(x, y, 0), 20.0f / 31 + 0.05f);
            }
        }
    EXPECT_LT(out.at(13, 8, 1), out.at(18, 8, 1));
}

TEST(FillHoles, NothingKnownNaNWeightsAndOddSizesStayFinite) {
    Image img(7, 5, 4, 0.25f);
    std::vector<float> none(35, 0.0f);
    const Image same = fillHoles(img.view(), none);
    EXPECT_EQ(same.values(), img.values());
    std::vector<float> weird(35, 1.0f);
    weird[3] = NAN, weird[4] = -2.0f, weird[5] = 7.0f;
    img.at(3, 0, 0) = 9;
    const Image out = fillHoles(img.view(), weird);
    EXPECT_EQ(countNonFinite(out.view()), 0);
    EXPECT_NEAR(out.at(3, 0, 0), 0.25f, 1e-5);  // NaN weight: filled from the 0.25 around
    // A weight count that is not the pixel count is the caller's bug: a check, not bad input.
    EXPECT_THROW(fillHoles(img.view(), std::vector<float>(3, 1.0f)), InvariantError);
}

}  // namespace
}  // namespace appear
