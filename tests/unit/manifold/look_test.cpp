#include <appear/manifold/look.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "synthetic_manifold.h"

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/manifold/reduce.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

namespace appear {
namespace {

const Manifold& curve() {
    return test::helixCurve();
}

LookParams project(double strength, double radius = 0, bool keepLightness = false,
                   double softness = 0) {
    LookParams p;
    p.softness = softness;
    p.style = LookStyle::Project;
    p.strength = strength;
    p.radius = radius;
    p.keepLightness = keepLightness;
    return p;
}

double dE(const Rgb& a, const Rgb& b) {
    return deltaE2000(linearRgbToLab(a), linearRgbToLab(b));
}
bool finite(const Rgb& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

TEST(Look, ProjectAtFullStrengthLandsOnTheManifoldAndAtZeroChangesNothing) {
    const ManifoldLook full(curve(), project(1)), none(curve(), project(0));
    const ManifoldProjector projector(curve());
    Rng rng(4);
    for (int i = 0; i < 40; ++i) {
        const Rgb c{rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()};
        EXPECT_LT(projector.projectLinear(full.apply(c)).deltaE, 0.02);
        EXPECT_LT(dE(none.apply(c), c), 1e-9);
    }
}

TEST(Look, HalfStrengthHalvesTheDistanceAndKeepLightnessKeepsL) {
    const ManifoldLook half(curve(), project(0.5)), keep(curve(), project(1, 0, true));
    const ManifoldProjector projector(curve());
    const Rgb c{0.6, 0.2, 0.3};
    const Lab q = linearRgbToLab(c), target = projector.projectLinear(c).lab;
    const Lab h = linearRgbToLab(half.apply(c));
    EXPECT_NEAR(h.a, 0.5 * (q.a + target.a), 1e-6);
    EXPECT_NEAR(linearRgbToLab(keep.apply(c)).L, q.L, 1e-6);
}

TEST(Look, TheRadiusLeavesUnrelatedColoursAloneAndFadesContinuously) {
    const double radius = 8;
    const ManifoldLook look(curve(), project(1, radius));
    const ManifoldProjector projector(curve());
    Rng rng(9);
    int far = 0;
    for (int i = 0; i < 200; ++i) {
        const Rgb c{rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()};
        if (projector.projectLinear(c).deltaE >= radius) {
            ++far;
            EXPECT_LT(dE(look.apply(c), c), 1e-9);
        }
    }
    EXPECT_GT(far, 20);
    // Along a ray leaving the manifold the output moves in small steps: no jump where the pull
    // fades out (radius / 2 .. radius). Steps where the nearest manifold point itself jumps (a
    // tie between two parts of the helix) are the documented exception.
    const Rgb on = curve().evaluateLinear(0.4);
    Rgb prev = look.apply(on);
    double prevT = 0.4, maxStep = 0;
    int fading = 0;
    for (int k = 1; k <= 400; ++k) {
        const double s = k / 400.0;
        const Rgb c{on.r + 0.3 * s, on.g - 0.1 * s, on.b + 0.2 * s};
        const Rgb out = look.apply(c);
        const Projection p = projector.projectLinear(c);
        if (std::abs(p.t[0] - prevT) < 0.01) maxStep = std::max(maxStep, dE(out, prev));
        if (p.deltaE > radius / 2 && p.deltaE < radius) ++fading;
        prev = out, prevT = p.t[0];
    }
    EXPECT_GT(fading, 10);
    EXPECT_LT(maxStep, 0.5);
}

TEST(Look, SoftnessStaysCloseToTheNearestColourNearTheManifoldAndMakesTiesContinuous) {
    const ManifoldLook hard(curve(), project(1)), soft(curve(), project(1, 0, false, 1.0));
    const ManifoldProjector projector(curve());
    // Near the manifold (where a radius-limited look acts) the soft target is within a fraction
    // of a CIEDE2000 unit of the nearest colour: the bias grows with distance as the basin of
    // the distance widens (about curvature x distance x softness).
    Rng rng(21);
    double worstNear = 0;
    int near = 0;
    for (int i = 0; i < 400 && near < 40; ++i) {
        const Rgb on = curve().evaluateLinear(rng.uniformDouble());
        const Rgb c{on.r + 0.04 * (rng.uniformDouble() - 0.5),
                    on.g + 0.04 * (rng.uniformDouble() - 0.5), on.b};
        if (projector.projectLinear(c).deltaE > 5) continue;
        ++near;
        worstNear = std::max(worstNear, dE(hard.apply(c), soft.apply(c)));
    }
    EXPECT_GT(near, 20);
    EXPECT_LT(worstNear, 0.5);
    // Across a tie the hard look jumps and the soft one does not: walk a segment between two
    // colours that project to different turns of the helix.
    const Rgb a = curve().evaluateLinear(0.2), b = curve().evaluateLinear(0.8);
    double hardJump = 0, softJump = 0;
    Rgb prevHard = hard.apply(a), prevSoft = soft.apply(a);
    for (int k = 1; k <= 500; ++k) {
        const double s = k / 500.0;
        const Rgb c{a.r + s * (b.r - a.r), a.g + s * (b.g - a.g), a.b + s * (b.b - a.b)};
        const Rgb h = hard.apply(c), o = soft.apply(c);
        hardJump = std::max(hardJump, dE(h, prevHard));
        softJump = std::max(softJump, dE(o, prevSoft));
        prevHard = h, prevSoft = o;
    }
    EXPECT_GT(hardJump, 5.0);
    EXPECT_LT(softJump, 0.5 * hardJump);
}

TEST(Look, HardInputsGiveFiniteOutputForEveryStyle) {
    const double inf = std::numeric_limits<double>::infinity(),
                 nan = std::numeric_limits<double>::quiet_NaN();
    const Rgb inputs[] = {{0, 0, 0},       {-0.5, -1, -0.2}, {16, 16, 16},     {40, 2, 0.1},
                          {nan, 0.5, 0.5}, {inf, -inf, 0.3}, {1e30, 1e-30, 0}, {1, 1, 1}};
    for (LookStyle style :
         {LookStyle::Project, LookStyle::Encode, LookStyle::Decode, LookStyle::Shift}) {
        LookParams p;
        p.style = style;
        p.shift[0] = 0.2;
        const ManifoldLook look(curve(), p);
        for (const Rgb& c : inputs) {
            const Rgb out = look.apply(c);
            EXPECT_TRUE(finite(out)) << toString(style) << " " << c;
        }
    }
}

TEST(Look, DecodeOfEncodeIsIdentityAndShiftZeroChangesNothing) {
    LookParams enc, dec, sh;
    enc.style = LookStyle::Encode, dec.style = LookStyle::Decode, sh.style = LookStyle::Shift;
    const ManifoldLook e(curve(), enc), d(curve(), dec), s(curve(), sh);
    Rng rng(5);
    for (int i = 0; i < 60; ++i) {
        const Rgb c{rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()};
        EXPECT_LT(dE(d.apply(e.apply(c)), c), 1e-4);
        EXPECT_LT(dE(s.apply(c), c), 1e-4);
    }
}

TEST(Look, ShiftMovesColoursOnTheCurveAlongIt) {
    LookParams sh;
    sh.style = LookStyle::Shift;
    sh.shift[0] = 0.2;
    const ManifoldLook s(curve(), sh);
    const ManifoldChart chart(curve());
    for (double t : {0.1, 0.3, 0.5}) {
        const Rgb out = s.apply(curve().evaluateLinear(t));
        EXPECT_NEAR(chart.encode(linearRgbToLab(out)).t[0], t + 0.2, 1e-5);
    }
    // At the end the shift stops at t = 1.
    EXPECT_NEAR(chart.encode(linearRgbToLab(s.apply(curve().evaluateLinear(0.9)))).t[0], 1.0, 1e-5);
}

TEST(Look, ProjectIsStableUnderTinyPerturbationsAwayFromTies) {
    const ManifoldLook look(curve(), project(1));
    Rng rng(12);
    int jumps = 0;
    for (int i = 0; i < 100; ++i) {
        const Rgb c{rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()};
        const Rgb d{c.r + 1e-6, c.g - 1e-6, c.b};
        if (dE(look.apply(c), look.apply(d)) > 1e-2) ++jumps;
    }
    // A random colour is almost never within 1e-6 of the medial axis of a fold.
    EXPECT_LE(jumps, 1);
}

TEST(Look, RejectsBadParameters) {
    EXPECT_THROW(ManifoldLook(curve(), project(1.5)), InputError);
    EXPECT_THROW(ManifoldLook(curve(), project(-0.1)), InputError);
    EXPECT_THROW(ManifoldLook(curve(), project(1, -2)), InputError);
    LookParams p;
    p.style = LookStyle::Shift;
    p.shift[1] = 0.1;  // a curve has no second coordinate
    EXPECT_THROW(ManifoldLook(curve(), p), InputError);
    EXPECT_THROW(parseLookStyle("blur"), InputError);
    EXPECT_EQ(parseLookStyle("shift"), LookStyle::Shift);
}

}  // namespace
}  // namespace appear
