#include <gtest/gtest.h>

#include <cmath>

#include <appear/subspace/flow.h>
#include <appear/util/error.h>

#include "smooth_warp.h"
#include "textured_lab.h"

using namespace appear;

namespace {}  // namespace

TEST(Flow, IntegerShiftWarpsExactlyInside) {
    const Image a = test::texturedLab(40, 30, 1);
    const Image out = warpByFlow(a.view(), test::constantFlow(40, 30, 3, -2));
    for (int y = 2; y < 30; ++y)
        for (int x = 0; x < 37; ++x)
            for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(out.at(x, y, c), a.at(x + 3, y - 2, c));
}

TEST(Flow, ComposingShiftsAddsThem) {
    const Flow f =
        composeFlows(test::constantFlow(20, 20, 1.5f, 0), test::constantFlow(20, 20, -4, 2));
    EXPECT_NEAR(f.dx(10, 10), -2.5f, 1e-6);
    EXPECT_NEAR(f.dy(10, 10), 2.0f, 1e-6);
}

TEST(Flow, ComposingFollowsTheFirstFlow) {
    // The second flow varies with x: composition must sample it where the first flow lands.
    Flow second(32, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 32; ++x) second.set(x, y, float(x), 0);
    const Flow f = composeFlows(test::constantFlow(32, 8, 5, 0), second);
    EXPECT_NEAR(f.dx(10, 4), 5 + 15, 1e-5);
}

TEST(Flow, ResizeScalesDisplacements) {
    const Flow f = resizeFlow(test::constantFlow(64, 32, 4, -2), 32, 64);
    EXPECT_NEAR(f.dx(5, 5), 2.0f, 1e-5);
    EXPECT_NEAR(f.dy(5, 5), -4.0f, 1e-5);
}

TEST(Flow, EndPointErrorOverMask) {
    const Flow a = test::constantFlow(4, 4, 3, 4), b(4, 4);
    EXPECT_DOUBLE_EQ(meanEndPointError(a, b), 5.0);
    std::vector<uint8_t> none(16, 0);
    EXPECT_DOUBLE_EQ(meanEndPointError(a, b, none), 0.0);
    EXPECT_THROW(meanEndPointError(a, Flow(3, 4)), InvariantError);
    EXPECT_THROW(warpByFlow(test::texturedLab(5, 5, 2).view(), a), InvariantError);
}

TEST(Flow, InverseUndoesASmoothFlowAndStaysFiniteOnFolds) {
    Flow f(40, 40), fold(40, 40);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            f.set(x, y, float(2 * std::sin(0.1 * x + 0.05 * y)), float(1.5 * std::cos(0.08 * y)));
            fold.set(x, y, float(30 * std::sin(0.5 * x)), 0.0f);  // gradient 15: folds over
        }
    EXPECT_LT(meanEndPointError(composeFlows(invertFlow(f), f), Flow(40, 40)), 0.01);
    const Flow inv = invertFlow(fold);
    for (float v : inv.field.values()) EXPECT_TRUE(std::isfinite(v));
}

TEST(Flow, RgbaWarpsKeepHiddenColourOutOfTheSilhouette) {
    // Left half transparent white, right half opaque red; a half-pixel shift puts the edge
    // between samples.
    Image img(8, 4, 4, 0.0f);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            float* p = img.pixel(x, y);
            if (x < 4)
                p[0] = p[1] = p[2] = 1, p[3] = 0;
            else
                p[0] = 1, p[1] = p[2] = 0, p[3] = 1;
        }
    Flow half(8, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) half.set(x, y, 0.5f, 0.0f);
    const Image plain = warpByFlow(img.view(), half, 1), rgba = warpRgbaByFlow(img.view(), half, 1);
    EXPECT_NEAR(plain.at(3, 1, 1), 0.5f, 1e-5);  // straight alpha: white bleeds into the edge
    EXPECT_NEAR(rgba.at(3, 1, 3), 0.5f, 1e-5);   // the same coverage
    EXPECT_NEAR(rgba.at(3, 1, 0), 1.0f, 1e-5);   // but pure red
    EXPECT_NEAR(rgba.at(3, 1, 1), 0.0f, 1e-5);
    EXPECT_EQ(rgba.at(0, 1, 0), 0.0f);  // nothing there: colour 0, not NaN
    EXPECT_EQ(countNonFinite(rgba.view()), 0);
}
