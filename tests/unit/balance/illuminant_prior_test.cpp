#include <appear/balance/illuminant_prior.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <appear/color/xyz.h>
#include <appear/util/error.h>

namespace appear {
namespace {

// (log r/g, log b/g) of a linear Rec.709 white of chromaticity (x, y).
std::array<double, 2> logChroma(double x, double y) {
    const Rgb c = xyzToLinearRgb(xyzFromChromaticity(x, y));
    return {std::log(c.r / c.g), std::log(c.b / c.g)};
}

double distance(const IlluminantPrior& p, const std::array<double, 2>& q) {
    return std::sqrt(p.penalty(q[0], q[1]) / p.weight);
}

TEST(IlluminantPrior, TheRec709LightLocusPassesThroughIlluminantAD65AndTheDaylights) {
    const IlluminantPrior p = lightLocusRec709(1.0);
    ASSERT_TRUE(p.active());
    // CIE illuminant A is a 2856 K blackbody: x 0.44757, y 0.40745. 2000 K on the Planckian
    // locus: 0.5267, 0.4133 (CIE 15 tables).
    EXPECT_LT(distance(p, logChroma(0.44757, 0.40745)), 0.005);
    EXPECT_LT(distance(p, logChroma(0.5267, 0.4133)), 0.02);
    // Above 4000 K it is the daylight locus: D65 (0, 0 by the definition of linear Rec.709), D50
    // (0.3457, 0.3585) and D75 (0.2990, 0.3149) lie on it, while the Planckian point of 6504 K
    // (0.3135, 0.3237) is 0.077 away in these coordinates.
    EXPECT_LT(std::sqrt(p.penalty(0.0, 0.0)), 0.005);
    EXPECT_LT(distance(p, logChroma(0.3457, 0.3585)), 0.005);
    EXPECT_LT(distance(p, logChroma(0.2990, 0.3149)), 0.005);
    EXPECT_GT(distance(p, logChroma(0.3135, 0.3237)), 0.05);
    // A green cast and a magenta cast are far from every common light.
    EXPECT_GT(std::sqrt(p.penalty(-0.3, -0.3)), 0.15);  // green: r and b both low against g
    EXPECT_GT(std::sqrt(p.penalty(0.3, 0.3)), 0.15);    // magenta
}

TEST(IlluminantPrior, PenaltyIsWeightTimesSquaredDistanceToThePolyline) {
    IlluminantPrior p;
    p.weight = 4;
    p.locus = {{0, 0}, {1, 0}, {1, 1}};
    EXPECT_DOUBLE_EQ(p.penalty(0.5, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(p.penalty(0.5, 0.5), 4 * 0.25);  // above the first segment
    EXPECT_DOUBLE_EQ(p.penalty(-1.0, 0.0), 4 * 1.0);  // beyond the first point
    EXPECT_DOUBLE_EQ(p.penalty(1.5, 0.5), 4 * 0.25);  // beside the second segment
    IlluminantPrior off = p;
    off.weight = 0;
    EXPECT_FALSE(off.active());
    EXPECT_DOUBLE_EQ(off.penalty(9, 9), 0.0);
    IlluminantPrior bad = p;
    bad.weight = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(bad.validate(), InputError);
    bad.weight = -1;
    EXPECT_THROW(bad.validate(), InputError);
    // Whites with a non-positive or non-finite channel are skipped, not turned into NaN points.
    const IlluminantPrior through = priorThroughWhites(
        {{1, 1, 1}, {0, 1, 1}, {2, 1, std::numeric_limits<double>::infinity()}, {2, 1, 0.5}}, 1);
    ASSERT_EQ(through.locus.size(), 2u);
    EXPECT_NEAR(through.locus[1][0], std::log(2.0), 1e-12);
}

TEST(IlluminantPrior, BlackbodySpectraFollowPlancksLaw) {
    // Wien's displacement law: the peak is at 2.8978e6 nm K / T; the spectra are 1 at 560 nm.
    const std::vector<double> T = {4000, 5000, 6500};
    const SpectralSet s = blackbodySpectra(T, 380, 1, 401);
    ASSERT_EQ(s.spectra.size(), 3u);
    for (size_t k = 0; k < T.size(); ++k) {
        const std::vector<double>& v = s.spectra[k];
        const size_t peak = size_t(std::max_element(v.begin(), v.end()) - v.begin());
        const double wien = 2.8978e6 / T[k];
        if (wien < 780) {
            EXPECT_NEAR(380.0 + double(peak), wien, 1.0) << T[k];
        }
        EXPECT_NEAR(v[180], 1.0, 1e-12) << T[k];
    }
    // Hotter is bluer: more at 450 nm relative to 650 nm.
    EXPECT_GT(s.spectra[2][70] / s.spectra[2][270], s.spectra[0][70] / s.spectra[0][270]);
    EXPECT_EQ(s.labels[1], "blackbody 5000 K");
    const std::vector<double> mired = blackbodyTemperatures(2000, 20000, 3);
    EXPECT_DOUBLE_EQ(mired.front(), 20000);
    EXPECT_NEAR(mired[1], 1e6 / 275.0, 1e-9);  // halfway in mired between 50 and 500
    EXPECT_DOUBLE_EQ(mired.back(), 2000);
    EXPECT_THROW(blackbodyTemperatures(3000, 2000), InputError);
    EXPECT_THROW(blackbodySpectra({-5}), InputError);
}

}  // namespace
}  // namespace appear
