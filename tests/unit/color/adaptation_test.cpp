#include <appear/color/adaptation.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/color/angular_error.h>
#include <appear/color/xyz.h>
#include <appear/util/error.h>

namespace appear {
namespace {

const Xyz kIlluminantA = xyzFromChromaticity(0.44757, 0.40745);

TEST(Adaptation, MapsTheSourceWhiteOntoTheDestinationWhite) {
    for (auto m :
         {AdaptationMethod::XyzScaling, AdaptationMethod::VonKries, AdaptationMethod::Bradford}) {
        const Xyz w = adapt(kIlluminantA, m, kIlluminantA, whiteD65());
        EXPECT_NEAR(w.x, whiteD65().x, 1e-12);
        EXPECT_NEAR(w.y, whiteD65().y, 1e-12);
        EXPECT_NEAR(w.z, whiteD65().z, 1e-12);
    }
}

TEST(Adaptation, BradfordAToD65MatchesTheLindbloomMatrix) {
    // Bruce Lindbloom's published Bradford matrix from A (1.09850, 1, 0.35585) to D65
    // (0.95047, 1, 1.08883).
    const Mat3 m = adaptationMatrix(AdaptationMethod::Bradford, {1.09850, 1.0, 0.35585},
                                    {0.95047, 1.0, 1.08883});
    const double expected[3][3] = {{0.8446965, -0.1179225, 0.3948108},
                                   {-0.1366303, 1.1041226, 0.1291718},
                                   {0.0798489, -0.1348999, 3.1924009}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(m(i, j), expected[i][j], 2e-6) << i << "," << j;
}

TEST(Adaptation, IdentityWhenWhitesAgreeAndInverseWhenSwapped) {
    const Mat3 same = adaptationMatrix(AdaptationMethod::Bradford, whiteD65(), whiteD65());
    EXPECT_LT((same - Mat3::Identity()).norm(), 1e-12);
    const Mat3 there = adaptationMatrix(AdaptationMethod::VonKries, kIlluminantA, whiteD65());
    const Mat3 back = adaptationMatrix(AdaptationMethod::VonKries, whiteD65(), kIlluminantA);
    EXPECT_LT((there * back - Mat3::Identity()).norm(), 1e-12);
}

TEST(Adaptation, RejectsDegenerateWhites) {
    EXPECT_THROW(adaptationMatrix(AdaptationMethod::Bradford, {0, 0, 0}, whiteD65()), InputError);
    EXPECT_THROW(adaptationMatrix(AdaptationMethod::Bradford, whiteD65(), {NAN, 1, 1}), InputError);
}

TEST(VonKriesRgb, DividesOutTheIlluminant) {
    const Rgb c = vonKriesRgb({0.8, 0.4, 0.2}, {2.0, 1.0, 0.5});
    EXPECT_DOUBLE_EQ(c.r, 0.4);
    EXPECT_DOUBLE_EQ(c.g, 0.4);
    EXPECT_DOUBLE_EQ(c.b, 0.4);
    EXPECT_THROW(vonKriesRgb({1, 1, 1}, {1, 0, 1}), InputError);
}

TEST(AngularError, KnownAnglesAndIntensityInvariance) {
    EXPECT_NEAR(angularErrorDegrees({1, 0, 0}, {0, 1, 0}), 90.0, 1e-12);
    EXPECT_NEAR(angularErrorDegrees({1, 1, 1}, {2, 2, 2}), 0.0, 1e-12);
    EXPECT_NEAR(angularErrorDegrees({1, 0, 0}, {1, 1, 0}), 45.0, 1e-12);
    EXPECT_NEAR(angularErrorDegrees({1, 1, 1}, {1, 0, 0}),
                std::acos(1.0 / std::sqrt(3.0)) * 180.0 / M_PI, 1e-12);
}

TEST(AngularError, StaysAccurateForTinyAngles) {
    // acos(dot) would return 0 here: 1 - cos(1e-9 rad) is below double precision.
    const double eps = 1e-9;
    EXPECT_NEAR(angularErrorDegrees({1, 0, 0}, {1, eps, 0}), eps * 180.0 / M_PI, 1e-18);
}

TEST(AngularError, RejectsZeroAndNonFiniteVectors) {
    EXPECT_THROW(angularErrorDegrees({0, 0, 0}, {1, 1, 1}), InputError);
    EXPECT_THROW(angularErrorDegrees({1, 1, 1}, {INFINITY, 1, 1}), InputError);
}

}  // namespace
}  // namespace appear
