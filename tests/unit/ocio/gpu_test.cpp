#include <appear/ocio/GpuApply.h>

#include <cmath>

#include <gtest/gtest.h>

#include "synthetic_manifold.h"

#include <appear/manifold/reduce.h>
#include <appear/ocio/Bake.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

namespace appear::ocio {
namespace {

TEST(GpuPath, OsmesaRunsOcioGlslOfABakedLookAndMatchesTheCpuProcessor) {
    auto t = ManifoldTransform::Create();
    t->setManifold(test::syntheticManifold(SyntheticShape::Helix, 1, ReductionMethod::Mds, 2));
    t->setStrength(0.7);
    t->setRadius(10);
    BakeOptions o;
    o.size = 33;
    o.nthreads = 2;
    auto group = TableToTransforms(TabulateTransform(*t, o), o, "gpu test");
    auto processor = OCIO::Config::CreateRaw()->getProcessor(group);
    const std::string glsl = ExtractGlsl(processor);
    EXPECT_NE(glsl.find("appearOcio"), std::string::npos);
    EXPECT_NE(glsl.find("sampler3D"), std::string::npos);

    // A test image: the cube, HDR values up to 16, black, and alpha that must pass through.
    const int w = 64, hgt = 48;
    std::vector<float> img(size_t(w * hgt * 4));
    Rng rng(3);
    for (size_t i = 0; i < img.size(); i += 4) {
        const double scale = (i / 4) % 7 == 0 ? 16.0 : 1.0;
        for (int k = 0; k < 3; ++k) img[i + size_t(k)] = float(scale * rng.uniformDouble());
        img[i + 3] = float(rng.uniformDouble());
    }
    img[0] = img[1] = img[2] = 0;
    std::vector<float> cpu = img, gpu = img;
    OCIO::PackedImageDesc desc(cpu.data(), w, hgt, 4);
    processor->getDefaultCPUProcessor()->apply(desc);
    ApplyOnGpu(processor, gpu.data(), w, hgt);
    double worst = 0;
    for (size_t i = 0; i < img.size(); ++i) {
        ASSERT_TRUE(std::isfinite(gpu[i])) << i;
        worst = std::max(worst, std::abs(double(gpu[i]) - double(cpu[i])) /
                                    std::max(1.0, std::abs(double(cpu[i]))));
    }
    EXPECT_LT(worst, 1e-3);
    EXPECT_FLOAT_EQ(gpu[3], img[3]);  // alpha untouched
}

}  // namespace
}  // namespace appear::ocio
