#include <cmath>

#include <gtest/gtest.h>

#include <appear/image/resize.h>
#include <appear/image/sample.h>
#include <appear/util/error.h>

namespace appear {
namespace {

Image ramp(int w, int h) {
    Image img(w, h, 2);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            img.at(x, y, 0) = float(x + 0.5);  // value = x coordinate of the pixel centre
            img.at(x, y, 1) = float(2 * (y + 0.5));
        }
    return img;
}

TEST(Sample, BilinearAndBicubicReproduceLinearRampsInside) {
    const Image img = ramp(16, 12);
    float out[2];
    for (double x = 2.0; x < 14.0; x += 0.37)
        for (double y = 2.0; y < 10.0; y += 0.41) {
            sampleBilinear(img, x, y, out);
            EXPECT_NEAR(out[0], x, 1e-5);
            EXPECT_NEAR(out[1], 2 * y, 1e-5);
            sampleBicubic(img, x, y, out);
            EXPECT_NEAR(out[0], x, 1e-5);
            EXPECT_NEAR(out[1], 2 * y, 1e-5);
        }
}

TEST(Sample, PixelCentresReturnThePixelAndEdgesClamp) {
    const Image img = ramp(5, 5);
    float out[2];
    sampleBicubic(img, 2.5, 3.5, out);
    EXPECT_NEAR(out[0], 2.5, 1e-6);
    sampleBilinear(img, -100.0, 1e9, out);
    EXPECT_NEAR(out[0], 0.5, 1e-6);
    EXPECT_NEAR(out[1], 9.0, 1e-6);
    sampleBicubic(img, NAN, INFINITY, out);
    EXPECT_TRUE(std::isfinite(out[0]) && std::isfinite(out[1]));
}

TEST(Resize, AreaDownsamplingAveragesBlocksExactly) {
    Image img(4, 4, 1);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) img.at(x, y, 0) = float(y * 4 + x);
    const Image small = resize(img, 2, 2);
    EXPECT_NEAR(small.at(0, 0, 0), (0 + 1 + 4 + 5) / 4.0, 1e-6);
    EXPECT_NEAR(small.at(1, 1, 0), (10 + 11 + 14 + 15) / 4.0, 1e-6);
}

TEST(Resize, AreaDownsamplingPreservesTheMeanForFractionalFactors) {
    Image img(37, 23, 3);
    double sum = 0;
    for (int y = 0; y < 23; ++y)
        for (int x = 0; x < 37; ++x)
            for (int c = 0; c < 3; ++c) {
                img.at(x, y, c) = float(std::sin(x * 0.7 + c) * std::cos(y * 0.3) + 1.0);
                sum += img.at(x, y, c);
            }
    const Image small = resize(img, 10, 7, 2);
    double sumSmall = 0;
    for (float v : small.values()) sumSmall += v;
    EXPECT_NEAR(sumSmall / (10 * 7 * 3), sum / (37 * 23 * 3), 1e-5);
}

TEST(Resize, BicubicUpsamplingKeepsConstantsAndRamps) {
    Image flat(5, 5, 3, 0.25f);
    const Image big = resize(flat, 13, 11);
    for (float v : big.values()) EXPECT_NEAR(v, 0.25f, 1e-6);
    const Image img = ramp(8, 8);
    const Image up = resize(img, 16, 16);
    // Inside the image the upsampled ramp is the ramp at the new pixel centres.
    for (int x = 4; x < 12; ++x) EXPECT_NEAR(up.at(x, 8, 0), (x + 0.5) / 2.0, 1e-5);
}

TEST(Resize, RejectsEmptyAndZeroTargets) {
    EXPECT_THROW(resize(Image(), 4, 4), InputError);
    EXPECT_THROW(resize(Image(4, 4, 3), 0, 4), InputError);
}

TEST(Sample, WrappedSamplingRepeatsTheImage) {
    Image img(4, 3, 1);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) img.at(x, y, 0) = float(10 * y + x);
    float a = 0, b = 0;
    // Any whole number of periods away: the same value, inside and across the seam.
    for (double x : {1.5, 0.2, 3.9})
        for (double y : {1.5, 0.1, 2.8}) {
            sampleBilinearWrapped(img, x, y, &a);
            sampleBilinearWrapped(img, x + 4 * 7, y - 3 * 5, &b);
            EXPECT_NEAR(a, b, 1e-4) << x << "," << y;
        }
    // Between the last column's centre (3.5) and the first's (4.5 = 0.5 + 4): halfway.
    sampleBilinearWrapped(img, 4.0, 0.5, &a);
    EXPECT_NEAR(a, 0.5f * (3 + 0), 1e-5);
    sampleBilinearWrapped(img, 1e30, -1e30, &a);  // huge and finite: some pixel's value, finite
    EXPECT_TRUE(std::isfinite(a));
    sampleBilinearWrapped(img, NAN, 1.5, &a);
    EXPECT_TRUE(std::isfinite(a));
}

}  // namespace
}  // namespace appear
