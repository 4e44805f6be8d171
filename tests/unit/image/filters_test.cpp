#include <cmath>

#include <gtest/gtest.h>

#include <appear/image/bilateral.h>
#include <appear/image/gaussian_blur.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

// A step edge between two flat regions, plus mild noise.
Image noisyStep(int w, int h, float noise, uint64_t seed) {
    Image img(w, h, 3);
    Rng rng(seed);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                img.at(x, y, c) = (x < w / 2 ? 0.2f : 0.8f) + noise * float(rng.normal());
    return img;
}

TEST(GaussianBlur, KernelIsNormalisedAndPreservesConstants) {
    const auto k = gaussianKernel(2.0);
    double s = 0;
    for (float v : k) s += v;
    EXPECT_NEAR(s, 1.0, 1e-6);
    EXPECT_EQ(k.size(), 13u);
    Image flat(20, 10, 2, 0.7f);
    const Image out = gaussianBlur(flat, 3.0);
    for (float v : out.values()) EXPECT_NEAR(v, 0.7f, 1e-6);
}

TEST(GaussianBlur, ImpulseResponseHasTheRequestedVariance) {
    Image img(61, 61, 1, 0.0f);
    img.at(30, 30, 0) = 1.0f;
    const double sigma = 4.0;
    const Image out = gaussianBlur(img, sigma, 2);
    double sum = 0, var = 0;
    for (int y = 0; y < 61; ++y)
        for (int x = 0; x < 61; ++x) {
            sum += out.at(x, y, 0);
            var += double(out.at(x, y, 0)) * (x - 30) * (x - 30);
        }
    EXPECT_NEAR(sum, 1.0, 1e-5);
    // The kernel is truncated at 3 sigma, which loses ~2% of the variance: compare with the
    // discrete kernel's own second moment, and with sigma^2 loosely.
    const auto k = gaussianKernel(sigma);
    double kernelVar = 0;
    for (size_t i = 0; i < k.size(); ++i)
        kernelVar += double(k[i]) * std::pow(double(i) - double(k.size() / 2), 2);
    EXPECT_NEAR(var, kernelVar, 1e-4);
    EXPECT_NEAR(var, sigma * sigma, 0.05 * sigma * sigma);
}

TEST(GaussianBlur, RejectsNegativeSigmaAndCopiesForZero) {
    Image img(3, 3, 1, 1.0f);
    img.at(1, 1, 0) = 5.0f;
    EXPECT_THROW(gaussianBlur(img, -1.0), InputError);
    EXPECT_EQ(gaussianBlur(img, 0.0).at(1, 1, 0), 5.0f);
}

TEST(Bilateral, ExactPreservesTheEdgeAndRemovesNoise) {
    const Image img = noisyStep(48, 24, 0.02f, 1);
    BilateralParams p;
    p.sigmaSpatial = 3.0;
    p.sigmaRange = 0.1;
    p.method = BilateralMethod::Exact;
    const Image out = bilateralFilter(img, p, 2);
    // Next to the edge the two sides stay apart (a Gaussian blur would mix them to ~0.5).
    EXPECT_NEAR(out.at(23, 12, 0), 0.2f, 0.02f);
    EXPECT_NEAR(out.at(24, 12, 0), 0.8f, 0.02f);
    // Noise is reduced inside the flat regions.
    double varIn = 0, varOut = 0;
    for (int y = 4; y < 20; ++y)
        for (int x = 4; x < 18; ++x) {
            varIn += std::pow(img.at(x, y, 1) - 0.2, 2);
            varOut += std::pow(out.at(x, y, 1) - 0.2, 2);
        }
    EXPECT_LT(varOut, varIn / 5);
}

TEST(Bilateral, LatticeApproximatesTheExactFilter) {
    const Image img = noisyStep(64, 48, 0.03f, 2);
    BilateralParams p;
    p.sigmaSpatial = 4.0;
    p.sigmaRange = 0.15;
    p.method = BilateralMethod::Exact;
    p.truncate = 4.0;
    const Image exact = bilateralFilter(img, p, 2);
    p.method = BilateralMethod::Lattice;
    const Image lattice = bilateralFilter(img, p, 2);
    double err = 0, noise = 0;
    for (size_t i = 0; i < exact.values().size(); ++i) {
        err += std::fabs(exact.values()[i] - lattice.values()[i]);
        noise += std::fabs(exact.values()[i] - img.values()[i]);
    }
    err /= double(exact.values().size());
    noise /= double(exact.values().size());
    EXPECT_LT(err, 0.01) << "mean absolute difference to the exact filter";
    EXPECT_LT(err, noise / 2) << "closer to the exact result than the unfiltered input is";
    EXPECT_NEAR(lattice.at(20, 20, 0), 0.2f, 0.03f);
    EXPECT_NEAR(lattice.at(44, 20, 0), 0.8f, 0.03f);
}

TEST(Bilateral, ConstantImagesStayConstantWithBothMethods) {
    Image flat(40, 30, 4, 0.3f);
    for (auto m : {BilateralMethod::Exact, BilateralMethod::Lattice}) {
        BilateralParams p;
        p.method = m;
        p.sigmaSpatial = 2.0;
        const Image out = bilateralFilter(flat, p);
        for (float v : out.values()) ASSERT_NEAR(v, 0.3f, 1e-5);
    }
}

TEST(Bilateral, JointVariantTakesEdgesFromTheGuide) {
    // Source is flat noise-free ramp; guide has an edge: the output must not mix across it.
    Image src(32, 8, 1), guide(32, 8, 3);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 32; ++x) {
            src.at(x, y, 0) = x < 16 ? 0.0f : 1.0f;
            for (int c = 0; c < 3; ++c) guide.at(x, y, c) = x < 16 ? 0.0f : 1.0f;
        }
    Image out(32, 8, 1);
    BilateralParams p;
    p.sigmaSpatial = 4.0;
    p.sigmaRange = 0.05;
    p.method = BilateralMethod::Exact;
    bilateralFilter(src, guide, out, p);
    EXPECT_NEAR(out.at(15, 4, 0), 0.0f, 1e-4);
    EXPECT_NEAR(out.at(16, 4, 0), 1.0f, 1e-4);
    // With a flat guide the same source is blurred across the edge.
    Image flatGuide(32, 8, 3, 0.5f);
    bilateralFilter(src, flatGuide, out, p);
    EXPECT_GT(out.at(15, 4, 0), 0.2f);
}

TEST(Bilateral, ValidatesParameters) {
    Image img(4, 4, 3);
    BilateralParams p;
    p.sigmaSpatial = 0;
    EXPECT_THROW(bilateralFilter(img, p), InputError);
    p = {};
    p.sigmaRange = NAN;
    EXPECT_THROW(bilateralFilter(img, p), InputError);
    p = {};
    p.truncate = 10;
    EXPECT_THROW(p.validate(), InputError);
    EXPECT_NE(BilateralParams{}.toString().find("lattice"), std::string::npos);
}

}  // namespace
}  // namespace appear
