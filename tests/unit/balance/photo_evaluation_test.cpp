#include <appear/balance/evaluation.h>

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include <appear/util/error.h>
#include <appear/util/rng.h>

#include "warm_ramp.h"

namespace appear {
namespace {

// A class (a hue ramp under shading), its manifold, and "photographs" of it: class colours on a
// grey card background, so grey world over the whole image is fooled by the object and the
// masked grey world by the class's own colour; the on-manifold assumption is not.

TEST(PhotoEvaluation, OnClassPhotographsTheManifoldBeatsGreyWorldAndEveryMethodIsScored) {
    const Manifold m = test::warmRampManifold(2);
    std::vector<Image> photos;
    std::vector<std::vector<uint8_t>> masks;
    for (int k = 0; k < 3; ++k) {
        Image img(40, 30, 3, 0.3f);
        std::vector<uint8_t> mask(40 * 30, 0);
        for (int y = 5; y < 25; ++y)
            for (int x = 5; x < 35; ++x) {
                const Rgb c = test::warmRampColour(0.2 + 0.3 * k + 0.01 * x, 0.4 + 0.02 * y);
                float* p = img.data() + 3 * (size_t(y) * 40 + size_t(x));
                p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b);
                mask[size_t(y) * 40 + size_t(x)] = 1;
            }
        photos.push_back(img), masks.push_back(mask);
    }
    const std::vector<Rgb> casts = {
        {1.3, 1.0, 0.6}, {0.8, 1.0, 1.4}, {1.1, 1.0, 0.9}, {1.0, 1.0, 1.0}};
    PhotoEvaluationParams p;
    p.castsPerPhoto = 3;
    const Evaluation ev =
        evaluateOnPhotographs({photos[0], photos[1], photos[2]}, masks, m, casts, p, 2);
    ASSERT_EQ(ev.methods.size(), evaluatedMethods().size());
    EXPECT_EQ(ev.scenes, 9);
    double onManifold = 0, greyMask = 0;
    for (const MethodErrors& e : ev.methods) {
        ASSERT_EQ(e.errors.size(), 9u) << e.method;
        for (double x : e.errors) EXPECT_TRUE(std::isfinite(x) && x >= 0) << e.method;
        if (e.method == "on-manifold") onManifold = e.stats.median;
        if (e.method == "grey-world (mask)") greyMask = e.stats.median;
    }
    EXPECT_LT(onManifold, 0.5 * greyMask)
        << "on-manifold " << onManifold << " grey world (mask) " << greyMask;
    // The same seed, the same casts and errors.
    const Evaluation again =
        evaluateOnPhotographs({photos[0], photos[1], photos[2]}, masks, m, casts, p, 1);
    EXPECT_EQ(again.methods[0].errors, ev.methods[0].errors);
    EXPECT_THROW(evaluateOnPhotographs({photos[0]}, masks, m, casts, p), InvariantError);
    EXPECT_THROW(evaluateOnPhotographs({photos[0]}, {masks[0]}, m, {{0, 1, 1}}, p), InputError);
}

// Spectra on 380..780 nm in 10 nm steps: a camera of three overlapping bumps and illuminants
// from warm to cool, so the camera's whites are known to differ.
SpectralSet spectra(const std::vector<std::function<double(double)>>& curves) {
    SpectralSet s;
    s.start = 380, s.step = 10, s.count = 41;
    for (const auto& f : curves) {
        s.spectra.emplace_back();
        for (int i = 0; i < s.count; ++i) s.spectra.back().push_back(f(s.start + s.step * i));
    }
    return s;
}

TEST(ClassPhotoEvaluation, EvenPhotographsTrainOddOnesAreTestedUnderTheCamerasWhites) {
    auto bump = [](double centre) {
        return [centre](double nm) { return std::exp(-0.5 * std::pow((nm - centre) / 40, 2)); };
    };
    const SpectralSet camera = spectra({bump(600), bump(540), bump(450)});
    const SpectralSet lights =
        spectra({[](double nm) { return 0.3 + (nm - 380) / 400; }, [](double) { return 1.0; },
                 [](double nm) { return 1.3 - (nm - 380) / 400; }});
    std::vector<Image> photos;
    for (int k = 0; k < 4; ++k) {
        Image img(24, 20, 4, 0.0f);  // transparent around an opaque class object
        for (int y = 4; y < 16; ++y)
            for (int x = 4; x < 20; ++x) {
                const Rgb c = test::warmRampColour(0.2 + 0.15 * k + 0.02 * x, 0.4 + 0.03 * y);
                img.at(x, y, 0) = float(c.r), img.at(x, y, 1) = float(c.g),
                             img.at(x, y, 2) = float(c.b), img.at(x, y, 3) = 1;
            }
        photos.push_back(img);
    }
    ClassPhotoEvaluationParams p;
    p.photos.castsPerPhoto = 2;
    const std::vector<ConstImageView> views(photos.begin(), photos.end());
    const ClassPhotoEvaluation r = evaluateOnClassPhotographs(views, lights, camera, p, 2);
    EXPECT_EQ(r.train, (std::vector<size_t>{0, 2}));
    EXPECT_EQ(r.test, (std::vector<size_t>{1, 3}));
    ASSERT_EQ(r.casts.size(), 3u);
    EXPECT_GT(r.casts[0].r / r.casts[0].b, r.casts[2].r / r.casts[2].b) << "warm to cool";
    EXPECT_EQ(r.evaluation.scenes, 4);  // 2 tested photographs x 2 casts
    EXPECT_EQ(r.evaluation.methods.back().method, "on-manifold + prior");
    for (const MethodErrors& e : r.evaluation.methods)
        for (double x : e.errors) EXPECT_TRUE(std::isfinite(x) && x >= 0) << e.method;
    // Without a prior, no such row; with one photograph, or one without alpha, refused.
    p.priorWeight = 0;
    EXPECT_EQ(
        evaluateOnClassPhotographs(views, lights, camera, p, 1).evaluation.methods.back().method,
        "on-manifold");
    EXPECT_THROW(evaluateOnClassPhotographs({views[0]}, lights, camera, p), InputError);
    const Image rgb(24, 20, 3, 0.5f);
    EXPECT_THROW(evaluateOnClassPhotographs({views[0], rgb}, lights, camera, p), InputError);
}

}  // namespace
}  // namespace appear
