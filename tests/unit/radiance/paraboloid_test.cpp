#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include <appear/radiance/paraboloid.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

#include "measured_property.h"

using namespace appear;

TEST(Paraboloid, PointsAndDirectionsAreInverse) {
    Rng rng(7, 0);
    for (int k = 0; k < 10000; ++k) {
        // Uniform on the upper hemisphere.
        const double z = rng.uniformDouble(), phi = 2 * std::numbers::pi * rng.uniformDouble();
        const double r = std::sqrt(1 - z * z);
        const glm::dvec3 d(r * std::cos(phi), r * std::sin(phi), z);
        const glm::dvec2 p = paraboloidPoint(d);
        ASSERT_LE(glm::length(p), 1.0 + 1e-12);
        const glm::dvec3 back = paraboloidDirection(p);
        ASSERT_NEAR(glm::length(back - d), 0.0, 1e-12);
    }
    EXPECT_EQ(paraboloidPoint({0, 0, 1}), glm::dvec2(0, 0));
    EXPECT_NEAR(glm::length(paraboloidPoint({1, 0, 0}) - glm::dvec2(1, 0)), 0, 1e-15);
    // Below the horizon: the rim of its azimuth; beyond the rim: the horizon.
    EXPECT_NEAR(
        glm::length(paraboloidPoint(glm::normalize(glm::dvec3(0, 1, -1))) - glm::dvec2(0, 1)), 0,
        1e-15);
    EXPECT_NEAR(glm::length(paraboloidDirection({0, 3}) - glm::dvec3(0, 1, 0)), 0, 1e-15);
}

TEST(Paraboloid, TheJacobianIsTheAreaOfTheMappedPatch) {
    // |∂ω/∂x × ∂ω/∂y| by central differences, at the centre, mid-radius and near the rim.
    for (const glm::dvec2 p : {glm::dvec2(0, 0), glm::dvec2(0.3, -0.4), glm::dvec2(0.7, 0.69)}) {
        const double h = 1e-5;
        const glm::dvec3 dx = (paraboloidDirection(p + glm::dvec2(h, 0)) -
                               paraboloidDirection(p - glm::dvec2(h, 0))) /
                              (2 * h);
        const glm::dvec3 dy = (paraboloidDirection(p + glm::dvec2(0, h)) -
                               paraboloidDirection(p - glm::dvec2(0, h))) /
                              (2 * h);
        EXPECT_NEAR(glm::length(glm::cross(dx, dy)), paraboloidJacobian(p), 1e-6);
    }
    EXPECT_DOUBLE_EQ(paraboloidJacobian({0, 0}), 4.0);
    EXPECT_DOUBLE_EQ(paraboloidJacobian({1, 0}), 1.0);
}

TEST(Paraboloid, TheGridsSolidAnglesIntegrateTheHemisphere) {
    for (int w : {8, 32, 64}) {
        const ParaboloidGrid g = paraboloidGrid(w);
        double total = 0, equal = 0, cosine = 0, cosineEqual = 0;
        for (size_t t = 0; t < g.solidAngles.size(); ++t) {
            total += g.solidAngles[t], equal += g.equalSolidAngles[t];
            cosine += g.directions[t].z * g.solidAngles[t];
            cosineEqual += g.directions[t].z * g.equalSolidAngles[t];
        }
        const double hemisphere = 2 * std::numbers::pi;
        EXPECT_NEAR(total, hemisphere, 1e-12) << w;
        // Every texel against a 4 times finer rule, to 1e-3 of a centre texel's solid angle
        // (4 (2/w)²; slivers at the rim hold only a little of it).
        const ParaboloidGrid fine = paraboloidGrid(w, 64);
        const double centreTexel = 16.0 / (w * w);
        for (size_t t = 0; t < g.solidAngles.size(); ++t)
            ASSERT_NEAR(g.solidAngles[t], fine.solidAngles[t], 1e-3 * centreTexel)
                << w << " texel " << t;
        EXPECT_NEAR(equal, hemisphere, 1e-12) << w;
        // ∫ cos θ dω = π: the exact weights are far closer than the thesis's equal ones, which
        // give the rim's (grazing) texels 4 times their share.
        const double exactError = std::abs(cosine - std::numbers::pi);
        const double equalError = std::abs(cosineEqual - std::numbers::pi);
        EXPECT_LT(exactError, 0.02 * std::numbers::pi) << w;
        EXPECT_GT(equalError, 5 * exactError) << w;
        if (w == 32) {
            recordMeasured("cosine_integral_relative_error_exact_w32",
                           exactError / std::numbers::pi);
            recordMeasured("cosine_integral_relative_error_equal_w32",
                           equalError / std::numbers::pi);
        }
    }
}

TEST(Paraboloid, TexelsOutsideTheDiskTakeTheNearestInside) {
    const int w = 16;
    const ParaboloidGrid g = paraboloidGrid(w);
    const auto centre = [&](int t) {
        return glm::dvec2((t % w + 0.5) * 2.0 / w - 1, (t / w + 0.5) * 2.0 / w - 1);
    };
    int outside = 0;
    for (int t = 0; t < w * w; ++t) {
        const glm::dvec2 c = centre(t);
        const bool in = glm::dot(c, c) <= 1;
        ASSERT_EQ(g.inside(t), in) << t;
        if (in) continue;
        ++outside;
        const int s = g.source[size_t(t)];
        ASSERT_TRUE(g.inside(s));
        double best = 1e9;  // brute force over every inside texel
        for (int u = 0; u < w * w; ++u)
            if (g.inside(u)) best = std::min(best, glm::length(centre(u) - c));
        ASSERT_NEAR(glm::length(centre(s) - c), best, 1e-12) << t;
        ASSERT_EQ(g.directions[size_t(t)], g.directions[size_t(s)]);
        ASSERT_EQ(g.equalSolidAngles[size_t(t)], 0.0);
    }
    EXPECT_GT(outside, 40);  // the corners: about 21% of the square
}

TEST(Paraboloid, BadSizesAreRefused) {
    EXPECT_THROW(paraboloidGrid(1), InputError);
    EXPECT_THROW(paraboloidGrid(2048), InputError);
    EXPECT_THROW(paraboloidGrid(32, 0), InputError);
}
