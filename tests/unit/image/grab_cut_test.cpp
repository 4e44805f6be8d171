#include <appear/image/gaussian_mixture.h>
#include <appear/image/grab_cut.h>

#include <gtest/gtest.h>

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

// A textured orange disc on a textured backdrop of two colours in stripes (a room, foliage):
// no flood fill separates it, colour models do.
Image texturedScene(int w, int h, std::vector<uint8_t>& truth) {
    Image img(w, h, 3);
    Rng rng(9);
    truth.assign(size_t(w) * size_t(h), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double dx = x - w / 2.0, dy = y - h / 2.0;
            const bool inside = dx * dx + dy * dy < 0.09 * h * h;
            truth[size_t(y) * size_t(w) + size_t(x)] = inside;
            const bool stripe = (x / 4) % 2 == 0;
            const float n = float(6 * rng.normal());
            const float lab[3] = {inside ? 65.f : (stripe ? 40.f : 80.f),
                                  inside ? 35.f : (stripe ? -20.f : 5.f),
                                  inside ? 60.f : (stripe ? 20.f : -10.f)};
            for (int c = 0; c < 3; ++c) img.at(x, y, c) = lab[c] + n;
        }
    return img;
}

double iou(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    double inter = 0, uni = 0;
    for (size_t i = 0; i < a.size(); ++i) inter += a[i] && b[i], uni += a[i] || b[i];
    return inter / std::max(1.0, uni);
}

TEST(GrabCut, CutsATexturedObjectFromATexturedBackdropStartingFromTheFrame) {
    std::vector<uint8_t> truth;
    const Image img = texturedScene(96, 64, truth);
    std::vector<Trimap> trimap(truth.size(), Trimap::ProbablyForeground);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 96; ++x)
            if (x < 4 || y < 4 || x >= 92 || y >= 60)
                trimap[size_t(y) * 96 + size_t(x)] = Trimap::Background;
    const std::vector<uint8_t> cut = grabCut(img, trimap);
    EXPECT_GT(iou(cut, truth), 0.95);
    for (size_t i = 0; i < cut.size(); ++i)
        if (trimap[i] == Trimap::Background) {
            ASSERT_EQ(cut[i], 0) << "a certain background pixel at " << i;
        }
}

TEST(GrabCut, RefusesNonFiniteColoursAndAMismatchedTrimap) {
    std::vector<uint8_t> truth;
    Image img = texturedScene(16, 16, truth);
    std::vector<Trimap> trimap(truth.size(), Trimap::ProbablyForeground);
    trimap[0] = Trimap::Background;
    EXPECT_THROW(grabCut(img, std::vector<Trimap>(3, Trimap::Background)), InputError);
    img.at(5, 5, 1) = std::numeric_limits<float>::infinity();
    EXPECT_THROW(grabCut(img, trimap), InputError);
    GrabCutParams bad;
    bad.components = 0;
    EXPECT_THROW(grabCut(texturedScene(16, 16, truth), trimap, bad), InputError);
}

TEST(GrabCut, ATrimapWithoutBackgroundReturnsItsOwnLabels) {
    std::vector<uint8_t> truth;
    const Image img = texturedScene(16, 16, truth);
    const std::vector<uint8_t> cut =
        grabCut(img, std::vector<Trimap>(truth.size(), Trimap::ProbablyForeground));
    EXPECT_EQ(cut, std::vector<uint8_t>(truth.size(), 1));
}

}  // namespace
}  // namespace appear
