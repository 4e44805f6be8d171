#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include <appear/radiance/preconvolution.h>
#include <appear/util/error.h>

#include "measured_property.h"

using namespace appear;

namespace {

// One cache whose incident radiance is L(ω) in its local frame, through each texel's direction
// (outside texels by their source's, as filling leaves them).
RadianceCaches cacheOf(int w, const ParaboloidGrid& grid,
                       const std::function<double(const glm::dvec3&)>& L) {
    RadianceCaches c;
    c.width = w;
    c.points.resize(1);
    c.tangents = {{1, 0, 0}}, c.bitangents = {{0, 1, 0}};
    c.radiance.resize(size_t(w) * size_t(w) * 3);
    c.distance.assign(size_t(w) * size_t(w), 1.0f);
    for (size_t t = 0; t < size_t(w) * size_t(w); ++t)
        for (int k = 0; k < 3; ++k) c.radiance[3 * t + size_t(k)] = float(L(grid.directions[t]));
    return c;
}

// The lobe's mean radiance by brute force over a fine map: Σ L cos^g Ω / Σ cos^g Ω.
double lobeMean(const ParaboloidGrid& fine, const std::function<double(const glm::dvec3&)>& L,
                const glm::dvec3& axis, double g) {
    double sum = 0, weight = 0;
    for (size_t t = 0; t < fine.directions.size(); ++t) {
        const double c =
            std::pow(std::max(0.0, glm::dot(axis, fine.directions[t])), g) * fine.solidAngles[t];
        sum += c * L(fine.directions[t]), weight += c;
    }
    return sum / weight;
}

// A sky-like radiance: a smooth gradient and a bright sun of about 10 degrees.
double sky(const glm::dvec3& w) {
    const glm::dvec3 sun = glm::normalize(glm::dvec3(0.4, -0.2, 0.8));
    return 0.5 + 0.4 * w.x + 20 * std::pow(std::max(0.0, glm::dot(w, sun)), 60);
}

// Smooth light, as indirect light mostly is: a gradient and a broad bright region.
double smoothSky(const glm::dvec3& w) {
    const glm::dvec3 bright = glm::normalize(glm::dvec3(-0.3, 0.5, 0.7));
    return 0.5 + 0.4 * w.x + 2 * std::pow(std::max(0.0, glm::dot(w, bright)), 4);
}

}  // namespace

TEST(Preconvolution, AConstantSkyIsConstantAtEveryLevelAndItsIrradianceIsPi) {
    const int w = 32;
    const ParaboloidGrid grid = paraboloidGrid(w);
    const RadianceCaches c = cacheOf(w, grid, [](const glm::dvec3&) { return 2.0; });
    const PreconvolvedCaches p = preconvolve(c, grid);
    ASSERT_EQ(p.levels, 6);
    ASSERT_EQ(p.count(), 1u);
    for (float v : p.specular) ASSERT_NEAR(v, 2.0f, 1e-5);
    for (double level : {0.0, 2.5, 5.0})
        EXPECT_NEAR(lookupSpecular(p, 0, glm::normalize(glm::dvec3(0.3, 0.2, 0.9)), level).g, 2.0,
                    1e-5);
    // D at the pole is π L; tilted by θ it sees only part of the hemisphere: π L (1 + cos θ)/2.
    EXPECT_NEAR(lookupDiffuse(p, 0, {0, 0, 1}).r, 2 * std::numbers::pi,
                0.01 * 2 * std::numbers::pi);
    // The thesis's equal weights miss it by a fifth (the rim's texels counted 4 times too large).
    PreconvolutionParams thesis;
    thesis.solidAngleWeights = false;
    const PreconvolvedCaches q = preconvolve(c, grid, thesis);
    const double equalPole = lookupDiffuse(q, 0, {0, 0, 1}).r;
    recordMeasured("irradiance_at_the_pole_equal_weights_relative",
                   equalPole / (2 * std::numbers::pi));
    EXPECT_LT(equalPole, 0.85 * 2 * std::numbers::pi);
}

// The irradiance with the light below the horizon continuing the rim's (preconvolution.h).
TEST(Preconvolution, TheDiffuseLevelIsTheIrradianceByBruteForce) {
    const int w = 32;
    const ParaboloidGrid grid = paraboloidGrid(w), fine = paraboloidGrid(128, 4);
    const RadianceCaches c = cacheOf(w, grid, sky);
    PreconvolutionParams thesis;
    thesis.diffuseWidth = 4;
    const PreconvolvedCaches p = preconvolve(c, grid), q = preconvolve(c, grid, thesis);
    double worst = 0, worstThesis = 0;
    for (const glm::dvec3 n : {glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(0.5, 0.1, 0.8)),
                               glm::normalize(glm::dvec3(-0.4, 0.4, 0.6))}) {
        double E = 0;
        for (size_t t = 0; t < fine.directions.size(); ++t)
            E += sky(fine.directions[t]) * std::max(0.0, glm::dot(n, fine.directions[t])) *
                 fine.solidAngles[t];
        // Below the horizon, the light continues the rim's of the same azimuth.
        const int na = 512, nz = 128;
        for (int a = 0; a < na; ++a)
            for (int k = 0; k < nz; ++k) {
                const double phi = (a + 0.5) * 2 * std::numbers::pi / na, z = -(k + 0.5) / nz;
                const glm::dvec3 d(std::sqrt(1 - z * z) * std::cos(phi),
                                   std::sqrt(1 - z * z) * std::sin(phi), z);
                E += sky({std::cos(phi), std::sin(phi), 0}) * std::max(0.0, glm::dot(n, d)) * 2 *
                     std::numbers::pi / (na * nz);
            }
        worst = std::max(worst, std::abs(lookupDiffuse(p, 0, n).r - E) / E);
        worstThesis = std::max(worstThesis, std::abs(lookupDiffuse(q, 0, n).r - E) / E);
    }
    recordMeasured("diffuse_relative_error_worst", worst);
    recordMeasured("diffuse_relative_error_worst_4x4", worstThesis);
    EXPECT_LT(worst, 0.06);
    EXPECT_LT(worstThesis, 0.2);
}

// The lookup at phongLevel(g) against the lobe's mean by brute force, on a sky with a sharp sun
// (the hard case for a filter: its shape, not only its spread, meets the sun): at the pole, on
// the sun and towards the rim. The binomial chain against the plain box MIP map.
TEST(Preconvolution, TheLevelOfAnExponentMatchesTheLobeByBruteForce) {
    const int w = 32;
    const ParaboloidGrid grid = paraboloidGrid(w), fine = paraboloidGrid(128, 4);
    const RadianceCaches c = cacheOf(w, grid, sky);
    PreconvolutionParams box;
    box.boxFilter = true;
    const PreconvolvedCaches binomial = preconvolve(c, grid), mip = preconvolve(c, grid, box);
    const glm::dvec3 axes[] = {glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(0.4, -0.2, 0.8)),
                               glm::normalize(glm::dvec3(-0.6, 0.3, 0.5)),
                               glm::normalize(glm::dvec3(0.7, 0.5, 0.3))};
    for (double g : {4.0, 16.0, 64.0, 256.0}) {
        double worst = 0, mean = 0, worstBox = 0;
        for (const glm::dvec3& axis : axes) {
            const double truth = lobeMean(fine, sky, axis, g);
            const double got = lookupSpecular(binomial, 0, axis, phongLevel(binomial, g, axis)).r;
            const double boxed = lookupSpecular(mip, 0, axis, phongLevel(mip, g, axis)).r;
            worst = std::max(worst, std::abs(got - truth) / truth);
            mean += std::abs(got - truth) / truth / 4;
            worstBox = std::max(worstBox, std::abs(boxed - truth) / truth);
        }
        const std::string name = std::to_string(int(g));
        recordMeasured(("specular_relative_error_worst_g" + name).c_str(), worst);
        recordMeasured(("specular_relative_error_mean_g" + name).c_str(), mean);
        recordMeasured(("specular_relative_error_worst_box_g" + name).c_str(), worstBox);
        // Regression bounds at what this first version measures (docs/radiance.md): the lobe's
        // shape against a Gaussian-like filter still costs up to half on the sun at g = 4.
        EXPECT_LT(worst, 0.55) << "g " << g;
        EXPECT_LT(mean, 0.25) << "g " << g;
    }
}

// The same on smooth light: the chain's filter and the lobe differ in shape, which a smooth
// signal hardly sees.
TEST(Preconvolution, OnSmoothLightTheLookupIsCloseToTheLobe) {
    const int w = 32;
    const ParaboloidGrid grid = paraboloidGrid(w), fine = paraboloidGrid(128, 4);
    const RadianceCaches c = cacheOf(w, grid, smoothSky);  // level 0 of the chain: must outlive it
    const PreconvolvedCaches p = preconvolve(c, grid);
    for (double g : {4.0, 16.0, 64.0, 256.0}) {
        double worst = 0;
        for (const glm::dvec3 axis :
             {glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(-0.3, 0.5, 0.7)),
              glm::normalize(glm::dvec3(0.6, 0.3, 0.5)),
              glm::normalize(glm::dvec3(0.7, -0.5, 0.3))}) {
            const double truth = lobeMean(fine, smoothSky, axis, g);
            const double got = lookupSpecular(p, 0, axis, phongLevel(p, g, axis)).r;
            worst = std::max(worst, std::abs(got - truth) / truth);
        }
        recordMeasured(("smooth_specular_relative_error_worst_g" + std::to_string(int(g))).c_str(),
                       worst);
        // g = 4's lobe reaches past the horizon from the rim axis (11% measured).
        EXPECT_LT(worst, g > 4 ? 0.05 : 0.15) << "g " << g;
    }
}

TEST(Preconvolution, TheLevelFollowsTheJacobianAndBadWidthsAreRefused) {
    const int w = 32;
    const ParaboloidGrid grid = paraboloidGrid(w);
    const RadianceCaches c = cacheOf(w, grid, sky);
    const PreconvolvedCaches p = preconvolve(c, grid);
    // At the rim a texel spans half the centre's angle: the box chain's level is one higher, the
    // binomial one's a little less (its filter's own spread at level 0 weighs in).
    const glm::dvec3 rimward = glm::normalize(glm::dvec3(1, 0, 0.01));
    PreconvolutionParams box;
    box.boxFilter = true;
    const PreconvolvedCaches m = preconvolve(c, grid, box);
    EXPECT_NEAR(phongLevel(m, 64, rimward) - phongLevel(m, 64, {0, 0, 1}), 1.0, 0.02);
    EXPECT_GT(phongLevel(p, 64, rimward), phongLevel(p, 64, {0, 0, 1}) + 0.5);
    for (double g : {1.0, 4.0, 16.0, 64.0, 256.0})  // sharper lobes, finer levels
        EXPECT_GT(phongLevel(p, g, {0, 0, 1}), phongLevel(p, 4 * g, {0, 0, 1}));
    EXPECT_EQ(phongLevel(p, 1e4, {0, 0, 1}), 0.0);  // sharper than a texel: level 0
    EXPECT_LE(phongLevel(p, 0, {0, 0, 1}), p.levels - 1.0);
    RadianceCaches odd = cacheOf(24, paraboloidGrid(24), sky);
    EXPECT_THROW(preconvolve(odd, paraboloidGrid(24)), InputError);
}
