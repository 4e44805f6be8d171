#include <appear/balance/ground_truth.h>

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include <appear/balance/baselines.h>
#include <appear/color/angular_error.h>
#include <appear/util/error.h>

namespace appear {
namespace {

SpectralSet sampled(const std::vector<std::function<double(double)>>& fs) {
    SpectralSet s;
    s.start = 400, s.step = 5, s.count = 61;
    for (const auto& f : fs) {
        std::vector<double> v(61);
        for (int i = 0; i < 61; ++i) v[size_t(i)] = f(400 + 5.0 * i);
        s.spectra.push_back(v);
    }
    return s;
}

double planck(double nm, double kelvin) {
    const double l = nm * 1e-9, c2 = 1.4388e-2;
    return 1.0 / (std::pow(l, 5) * (std::exp(c2 / (l * kelvin)) - 1));
}

struct Fixture {
    SpectralSet refl =
        sampled({[](double) { return 1.0; }, [](double) { return 0.5; },
                 [](double nm) { return 0.1 + 0.8 / (1 + std::exp(-(nm - 560) / 20)); },
                 [](double nm) { return 0.9 - 0.8 / (1 + std::exp(-(nm - 500) / 25)); }});
    SpectralSet illum = sampled({[](double nm) { return planck(nm, 2856); },
                                 [](double nm) { return planck(nm, 6500); },
                                 [](double nm) { return planck(nm, 12000); }});
    SpectralSet camera =
        sampled({[](double nm) { return std::exp(-0.5 * std::pow((nm - 600) / 30, 2)); },
                 [](double nm) { return std::exp(-0.5 * std::pow((nm - 540) / 30, 2)); },
                 [](double nm) { return std::exp(-0.5 * std::pow((nm - 450) / 30, 2)); }});
};

TEST(GroundTruth, TheWhiteReflectorIsTheIlluminantAndBalancingMakesItGrey) {
    Fixture f;
    const CameraRenderer cam(f.refl, f.illum, f.camera);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(cam.illuminant(i).g, 1.0, 1e-9);
        EXPECT_LT(angularErrorDegrees(cam.reflectance(0, i), cam.illuminant(i)), 1e-9);
        const Rgb b = cam.balanced(1, i);  // 50% grey
        EXPECT_NEAR(b.r, 0.5, 1e-9);
        EXPECT_NEAR(b.b, 0.5, 1e-9);
    }
    // Tungsten is red, 12000 K is blue, to this camera.
    EXPECT_GT(cam.illuminant(0).r, cam.illuminant(0).b);
    EXPECT_LT(cam.illuminant(2).r, cam.illuminant(2).b);
}

TEST(GroundTruth, AComposedGreySceneGivesGreyWorldTheTrueIlluminant) {
    Fixture f;
    const CameraRenderer cam(f.refl, f.illum, f.camera);
    SceneParams p;
    p.seed = 5;
    const GroundTruthScene s = composeScene(cam, {0, 1}, cam, {0, 1}, 0, p);
    size_t in = 0;
    for (uint8_t m : s.mask) in += m;
    EXPECT_NEAR(double(in) / double(s.mask.size()), p.objectFraction, 0.05);
    for (float v : s.image.values()) ASSERT_TRUE(std::isfinite(v) && v >= 0);
    // Only greys: any baseline finds the illuminant up to the noise.
    const Rgb e = estimateBaseline(s.image, {}, BaselineMethod::GreyWorld).illuminant;
    EXPECT_LT(angularErrorDegrees(e, s.illuminant), 0.5);
    // Coloured reflectances bias grey world (what the on-manifold assumption is for).
    const GroundTruthScene c = composeScene(cam, {2}, cam, {2, 3}, 1, p);
    EXPECT_GT(
        angularErrorDegrees(estimateBaseline(c.image, c.mask, BaselineMethod::GreyWorld).illuminant,
                            c.illuminant),
        3.0);
    EXPECT_THROW(composeScene(cam, {}, cam, {0}, 0, p), InputError);
    EXPECT_THROW(composeScene(cam, {0}, cam, {0}, 7, p), InputError);
}

}  // namespace
}  // namespace appear
