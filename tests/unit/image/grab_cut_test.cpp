#include <appear/image/gaussian_mixture.h>
#include <appear/image/grab_cut.h>

#include <gtest/gtest.h>

#include "disc_on_stripes.h"
#include "mask_overlap.h"

#include <cmath>
#include <limits>

#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

TEST(GaussianMixture, RecoversTwoSeparatedClustersAndStaysFiniteOnAFlatOne) {
    Rng rng(4);
    std::vector<Vec3d> points;
    for (int i = 0; i < 300; ++i) points.push_back({rng.normal(), rng.normal(), rng.normal()});
    for (int i = 0; i < 100; ++i)
        points.push_back({50 + rng.normal(), -20 + rng.normal(), 10 + rng.normal()});
    const GaussianMixture3 g = GaussianMixture3::fit(points, 2, 1, 1e-3);
    ASSERT_EQ(g.components(), 2);
    const int far = g.component(0).mean[0] > 25 ? 0 : 1;
    EXPECT_NEAR(g.component(far).mean[0], 50, 0.5);
    EXPECT_NEAR(g.component(far).weight, 0.25, 1e-12);
    EXPECT_NEAR(g.component(1 - far).mean[1], 0, 0.5);
    EXPECT_EQ(g.mostLikely({49, -21, 10}), far);
    // A point a thousand sigmas away: the density underflows, its logarithm does not.
    EXPECT_TRUE(std::isfinite(g.negLogDensity({1e3, 1e3, 1e3})));

    const GaussianMixture3 flat =
        GaussianMixture3::fit(std::vector<Vec3d>(50, Vec3d{1, 2, 3}), 5, 1);
    EXPECT_TRUE(std::isfinite(flat.negLogDensity({1, 2, 3})));
    EXPECT_TRUE(std::isfinite(flat.negLogDensity({-1e4, 0, 0})));
    EXPECT_THROW(GaussianMixture3::fit({}, 2, 1), InputError);
}

// An orange disc on blue-green and pale stripes, in CIELAB.
test::DiscOnStripes labScene(int w, int h) {
    return test::discOnStripes(w, h, {65, 35, 60}, {40, -20, 20}, {80, 5, -10}, 12, 9);
}

TEST(GrabCut, CutsATexturedObjectFromATexturedBackdropStartingFromTheFrame) {
    const auto [img, truth] = labScene(96, 64);
    std::vector<Trimap> trimap(truth.size(), Trimap::ProbablyForeground);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 96; ++x)
            if (x < 4 || y < 4 || x >= 92 || y >= 60)
                trimap[size_t(y) * 96 + size_t(x)] = Trimap::Background;
    const std::vector<uint8_t> cut = grabCut(img, trimap);
    EXPECT_GT(test::intersectionOverUnion(cut, truth), 0.95);
    for (size_t i = 0; i < cut.size(); ++i)
        if (trimap[i] == Trimap::Background) {
            ASSERT_EQ(cut[i], 0) << "a certain background pixel at " << i;
        }
}

TEST(GrabCut, RefusesNonFiniteColoursAndAMismatchedTrimap) {
    auto [img, truth] = labScene(16, 16);
    std::vector<Trimap> trimap(truth.size(), Trimap::ProbablyForeground);
    trimap[0] = Trimap::Background;
    EXPECT_THROW(grabCut(img, std::vector<Trimap>(3, Trimap::Background)), InputError);
    img.at(5, 5, 1) = std::numeric_limits<float>::infinity();
    EXPECT_THROW(grabCut(img, trimap), InputError);
    GrabCutParams bad;
    bad.components = 0;
    EXPECT_THROW(grabCut(labScene(16, 16).image, trimap, bad), InputError);
}

TEST(GrabCut, ATrimapWithoutBackgroundReturnsItsOwnLabels) {
    const auto [img, truth] = labScene(16, 16);
    const std::vector<uint8_t> cut =
        grabCut(img, std::vector<Trimap>(truth.size(), Trimap::ProbablyForeground));
    EXPECT_EQ(cut, std::vector<uint8_t>(truth.size(), 1));
}

}  // namespace
}  // namespace appear
