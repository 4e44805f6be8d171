#include <appear/balance/evaluation.h>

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
    EXPECT_THROW(evaluateOnPhotographs({photos[0]}, masks, m, casts, p), InputError);
    EXPECT_THROW(evaluateOnPhotographs({photos[0]}, {masks[0]}, m, {{0, 1, 1}}, p), InputError);
}

}  // namespace
}  // namespace appear
