#include <gtest/gtest.h>

#include <cmath>

#include <appear/color/convert_image.h>
#include <appear/subspace/colour_transfer.h>
#include <appear/util/error.h>
#include <Eigen/Geometry>

#include "textured_lab.h"

using namespace appear;

namespace {

double meanAbsDiff(const Image& a, const Image& b, int margin) {
    double s = 0;
    int64_t n = 0;
    for (int y = margin; y < a.height() - margin; ++y)
        for (int x = margin; x < a.width() - margin; ++x)
            for (int c = 0; c < 3; ++c) s += std::abs(double(a.at(x, y, c)) - b.at(x, y, c)), ++n;
    return s / double(std::max<int64_t>(n, 1));
}

}  // namespace

TEST(RigidColourTransfer, FlatPatchIsATranslationAndFinite) {
    // A flat source has A_pq = 0: δ keeps the fit rigid, and the colour moves to the guidance's.
    Image src(48, 48, 4), guide(48, 48, 3);
    for (int64_t i = 0; i < src.pixelCount(); ++i) {
        src.data()[4 * i] = 0.2f, src.data()[4 * i + 1] = 0.3f, src.data()[4 * i + 2] = 0.4f,
                       src.data()[4 * i + 3] = 1;
        guide.data()[3 * i] = 0.7f, guide.data()[3 * i + 1] = 0.1f, guide.data()[3 * i + 2] = 0.5f;
    }
    for (int step : {1, 4}) {
        RigidColourParams p;
        p.step = step;
        const Image out = rigidColourTransfer(src.view(), guide.view(), p, 2);
        for (int64_t i = 0; i < out.pixelCount(); ++i) {
            ASSERT_NEAR(out.data()[4 * i], 0.7f, 1e-5);
            ASSERT_NEAR(out.data()[4 * i + 2], 0.5f, 1e-5);
            ASSERT_EQ(out.data()[4 * i + 3], 1.0f);
        }
    }
}

TEST(RigidColourTransfer, IdentityGuidanceKeepsTheSource) {
    const Image src = test::texturedRgba(64, 1);
    RigidColourParams p;
    p.step = 1;
    EXPECT_LT(meanAbsDiff(rigidColourTransfer(src.view(), src.view(), p, 2), src, 0), 1e-5);
}

TEST(RigidColourTransfer, RecoversARotationOfColourAndKeepsDetail) {
    // The guidance is the source's colours rotated about the grey axis and shifted: the transfer
    // must reproduce it, detail included, where a blur of the guidance could not.
    const Image src = test::texturedRgba(64, 2);
    const double t = 0.5;
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 1).normalized();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(t, axis).toRotationMatrix();
    Image guide(64, 64, 3);
    for (int64_t i = 0; i < src.pixelCount(); ++i) {
        const Eigen::Vector3d p(src.data()[4 * i], src.data()[4 * i + 1], src.data()[4 * i + 2]);
        const Eigen::Vector3d q = R * p + Eigen::Vector3d(0.05, -0.02, 0.01);
        for (int k = 0; k < 3; ++k) guide.data()[3 * i + k] = float(q(k));
    }
    RigidColourParams exact;
    exact.step = 1;
    const Image out = rigidColourTransfer(src.view(), guide.view(), exact, 2);
    EXPECT_LT(meanAbsDiff(out, guide, 0), 2e-3);
    // Statistics on 4 x 4 blocks: close to the exact transfer.
    const Image fast = rigidColourTransfer(src.view(), guide.view(), RigidColourParams{}, 2);
    EXPECT_LT(meanAbsDiff(fast, out, 4), 5e-3);
}

TEST(RigidColourTransfer, AntiCorrelatedGuidanceDoesNotInvertContrast) {
    const Image src = test::texturedRgba(48, 3);
    Image guide(48, 48, 3);
    for (int64_t i = 0; i < src.pixelCount(); ++i)
        for (int k = 0; k < 3; ++k) guide.data()[3 * i + k] = 1.0f - src.data()[4 * i + k];
    RigidColourParams p;
    p.step = 1;
    const Image out = rigidColourTransfer(src.view(), guide.view(), p, 2);
    // A (smoothly varying) translation: the detail keeps its sign. The neighbouring differences
    // of the output correlate positively with the source's (a reflection would make it -1).
    double sxy = 0, sxx = 0, syy = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 47; ++x)
            for (int k = 0; k < 3; ++k) {
                const double ds = double(src.at(x + 1, y, k)) - src.at(x, y, k),
                             dout = double(out.at(x + 1, y, k)) - out.at(x, y, k);
                sxy += ds * dout, sxx += ds * ds, syy += dout * dout;
            }
    EXPECT_GT(sxy / std::sqrt(sxx * syy), 0.8);
}

TEST(RigidColourTransfer, TransparentAreasKeepTheirColourAndBadInputIsRefused) {
    Image src = test::texturedRgba(32, 4);
    for (int64_t i = 0; i < src.pixelCount(); ++i) src.data()[4 * i + 3] = 0.0f;
    const Image guide(32, 32, 3, 0.5f);
    const Image out = rigidColourTransfer(src.view(), guide.view(), RigidColourParams{}, 2);
    EXPECT_LT(meanAbsDiff(out, src, 0), 1e-6);
    EXPECT_THROW(rigidColourTransfer(guide.view(), guide.view()), InvariantError);
    EXPECT_THROW(rigidColourTransfer(src.view(), Image(16, 32, 3).view()), InvariantError);
    RigidColourParams bad;
    bad.delta = 0;
    EXPECT_THROW(rigidColourTransfer(src.view(), guide.view(), bad), InputError);
}
