#include <appear/manifold/recolour.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/manifold/reduce.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

#include "warm_ramp.h"

namespace appear {
namespace {

// A warm class (a hue ramp under shading) and an image: the left half one class colour, the right
// half another, both with shading texture.
using test::warmRampColour;

struct Fixture {
    Manifold manifold = test::warmRampManifold();
    Image image{48, 32, 3};
    Fixture() {
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 48; ++x) {
                const Rgb c =
                    warmRampColour(x < 24 ? 0.15 : 0.85, 0.4 + 0.5 * ((x * 7 + y * 3) % 11) / 10.0);
                float* px = image.data() + 3 * (size_t(y) * 48 + size_t(x));
                px[0] = float(c.r), px[1] = float(c.g), px[2] = float(c.b);
            }
    }
};

Lab labAt(const Image& img, int64_t i) {
    const float* p = img.data() + 3 * i;
    return linearRgbToLab({p[0], p[1], p[2]});
}

TEST(Recolour, NoShiftGivesTheImageBack) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    const ChromaLayers l = analyseChroma(f.image, coords, 2);
    const Image back = recolour(l, coords, {}, 2);
    double worst = 0;
    for (int64_t i = 0; i < back.pixelCount(); ++i)
        worst = std::max(worst, deltaE2000(labAt(back, i), labAt(f.image, i)));
    EXPECT_LT(worst, 0.01);
}

TEST(Recolour, ARegionMovesToItsTargetKeepingLightnessAndTheRestStaysExactly) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    const ChromaLayers l = analyseChroma(f.image, coords, 2);
    std::vector<float> weight(size_t(f.image.pixelCount()), 0.0f);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 24; ++x) weight[size_t(y) * 48 + size_t(x)] = 1.0f;  // the left half
    const double before = medianPosition(l, weight);
    const double target = before > 0.5 ? 0.1 : 0.9;
    const Image out = recolour(l, coords, regionMoves(l, weight, target), 2);
    // The region takes the manifold's colour at the target as it had the one at its reference
    // position: each pixel's hue offset and chroma ratio to it are kept (one similarity of the
    // chroma plane for the whole region).
    const ChromaLayers after = analyseChroma(out, coords, 2);
    const double ref[2] = {before, 0}, tt[2] = {target, 0};
    const RelativeChroma c0 = coords.at(ref), c1 = coords.at(tt);
    auto hue = [](double a, double b) { return std::atan2(b, a) * 180.0 / M_PI; };
    for (size_t i = 0; i < weight.size(); i += 37)
        if (weight[i] == 1.0f) {
            const double was = std::remainder(hue(l.qa[i], l.qb[i]) - hue(c0.a, c0.b), 360.0);
            const double is =
                std::remainder(hue(after.qa[i], after.qb[i]) - hue(c1.a, c1.b), 360.0);
            EXPECT_NEAR(is, was, 0.1) << i;
            EXPECT_NEAR(std::hypot(after.qa[i], after.qb[i]) / std::hypot(c1.a, c1.b),
                        std::hypot(l.qa[i], l.qb[i]) / std::hypot(c0.a, c0.b), 2e-3)
                << i;
        }
    for (int64_t i = 0; i < out.pixelCount(); ++i) {
        EXPECT_NEAR(labAt(out, i).L, labAt(f.image, i).L, 1e-3)
            << i;  // shading and texture survive
        if (weight[size_t(i)] == 0.0f) {
            EXPECT_LT(deltaE2000(labAt(out, i), labAt(f.image, i)), 0.01) << i;
        }
    }
    const std::vector<double> g = galleryPositions(4);
    ASSERT_EQ(g.size(), 4u);
    EXPECT_DOUBLE_EQ(g[0], 0.125);
    EXPECT_DOUBLE_EQ(g[3], 0.875);
    EXPECT_THROW(galleryPositions(0), InputError);
}

TEST(Recolour, StylizationSegmentsByPositionAndIsSeeded) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    const ChromaLayers l = analyseChroma(f.image, coords, 2);
    const Segments s = segmentByPosition(l, {}, 2, 0.01);
    ASSERT_GE(s.count, 2);
    EXPECT_NE(s.labels[0], s.labels[47]);  // the two halves are different segments
    const Moves a = stylizeMoves(l, s.labels, s.count, 7),
                b = stylizeMoves(l, s.labels, s.count, 7),
                c = stylizeMoves(l, s.labels, s.count, 8);
    EXPECT_EQ(a.to, b.to);
    EXPECT_NE(a.to, c.to);
    // Every pixel of a segment moves alike; unlabelled pixels do not move.
    std::vector<int32_t> labels = s.labels;
    labels[5] = -1;
    const Moves d = stylizeMoves(l, labels, s.count, 7);
    EXPECT_EQ(d.from[5], d.to[5]);
    EXPECT_EQ(d.to[0], d.to[1]);
    EXPECT_EQ(d.from[0], d.from[1]);
    labels[6] = s.count;  // out of range
    EXPECT_THROW(stylizeMoves(l, labels, s.count, 7), InvariantError);
}

// The one-call pipelines the hosts use give what the steps give, and a suggestion at the
// region's own position gives the region back.
TEST(Recolour, ThePipelinesAreTheirStepsComposed) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    const ChromaLayers l = analyseChroma(f.image, coords, 2);
    std::vector<float> left(48 * 32, 0.0f);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 24; ++x) left[size_t(y) * 48 + size_t(x)] = 1;
    const Suggestions sg = suggestRecolourings(f.image, coords, left, {0.2, 0.7}, 2);
    ASSERT_EQ(sg.images.size(), 2u);
    EXPECT_EQ(sg.regionPosition, medianPosition(l, left));
    EXPECT_EQ(sg.images[1].values(), recolour(l, coords, regionMoves(l, left, 0.7), 2).values());
    StylizeParams p;
    p.bins = 2;
    p.seeds = {7, 8};
    const Stylized st = stylizeImage(f.image, coords, p, 1);
    const Segments seg = segmentByPosition(l, {}, 2);
    EXPECT_EQ(st.segments, seg.count);
    ASSERT_EQ(st.images.size(), 2u);
    EXPECT_EQ(st.images[1].values(),
              recolour(l, coords, stylizeMoves(l, seg.labels, seg.count, 8), 2).values());
    // Labels instead: the left half one segment, the right half kept.
    p.labelValues = left;
    const Stylized byLabels = stylizeImage(f.image, coords, p, 2);
    EXPECT_EQ(byLabels.segments, 1);
    EXPECT_EQ(byLabels.images[0].at(40, 10, 0), f.image.at(40, 10, 0)) << "label 0 is kept";
}

TEST(Recolour, HardInputsStayFinite) {
    Fixture f;
    const ChromaCoordinates coords(f.manifold);
    Image img(3, 2, 3);
    const float nan = std::numeric_limits<float>::quiet_NaN(),
                inf = std::numeric_limits<float>::infinity();
    const float v[18] = {nan,   0,     0,     inf, 1,  1,  0,    0,     0,
                         0.18f, 0.18f, 0.18f, 16,  16, 16, 0.5f, 0.01f, 0.3f};
    std::copy(v, v + 18, img.data());
    const ChromaLayers l = analyseChroma(img, coords, 1);
    std::vector<float> weight = {nan, 1, 1, 1, 1, 0.5f};
    for (double target : {0.0, 1.0, 0.5}) {
        const Image out = recolour(l, coords, regionMoves(l, weight, target), 1);
        for (float x : out.values()) EXPECT_TRUE(std::isfinite(x));
        // The finite pixels keep their lightness (black, grey, HDR white, a saturated purple);
        // the NaN and infinite ones come out black, as analyseChroma documents.
        for (int64_t i : {2, 3, 4, 5})
            EXPECT_NEAR(labAt(out, i).L, labAt(img, i).L, 1e-3)
                << "pixel " << i << " to " << target;
        for (int64_t i : {0, 1}) EXPECT_NEAR(labAt(out, i).L, 0.0, 1e-3) << "pixel " << i;
    }
    EXPECT_THROW(regionMoves(l, weight, std::numeric_limits<double>::quiet_NaN()), InputError);
    EXPECT_THROW(
        recolour(l, coords, Moves{std::vector<float>(5, 0.0f), std::vector<float>(5, 0.0f)}),
        InputError);
    const Segments s = segmentByPosition(l, std::vector<uint8_t>(6, 0), 3, 0.01);  // an empty mask
    EXPECT_EQ(s.count, 0);
    EXPECT_THROW(segmentByPosition(l, {}, 0, 0.01), InputError);
}

}  // namespace
}  // namespace appear
