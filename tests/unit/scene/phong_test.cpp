#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include <appear/scene/phong.h>
#include <appear/util/rng.h>

using namespace appear;

namespace {

constexpr double kPi = std::numbers::pi;

glm::dvec3 fromAngles(double theta, double phi) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// ∫ F(ω) dω over the directions between `minAngle` and `maxAngle` of `axis`, in the axis's polar
// frame: composite Simpson in the polar angle (so a lobe of σ ≈ 1 / sqrt(g) gets 400 intervals
// whatever g), the trapezoid rule in the azimuth (periodic).
template <class F>
double integrateAbout(const glm::dvec3& axis, double maxAngle, F&& f, int nAlpha = 400,
                      int nPhi = 256, double minAngle = 0) {
    glm::dvec3 t, b;
    orthonormalBasis(axis, t, b);
    const double h = (maxAngle - minAngle) / nAlpha;
    double sum = 0;
    for (int i = 0; i <= nAlpha; ++i) {
        const double a = minAngle + i * h, w = (i == 0 || i == nAlpha) ? 1 : (i % 2 ? 4 : 2);
        double ring = 0;
        for (int j = 0; j < nPhi; ++j) {
            const double phi = 2 * kPi * j / nPhi;
            ring += f(std::sin(a) * std::cos(phi) * t + std::sin(a) * std::sin(phi) * b +
                      std::cos(a) * axis);
        }
        sum += w * ring * (2 * kPi / nPhi) * std::sin(a);
    }
    return sum * h / 3;
}

// Beyond this angle cos^g α < 1e-16: the lobe's support for the quadrature.
double lobeSupport(double g) {
    return std::min(kPi / 2, std::acos(std::exp(std::log(1e-16) / g)));
}

double specularAlbedo(double g, double viewAngle) {
    const glm::dvec3 n(0, 0, 1), wo = fromAngles(viewAngle, 0.3);
    const glm::dvec3 wr = 2.0 * glm::dot(n, wo) * n - wo;
    PhongLobe lobe;
    lobe.ks = {1, 1, 1};
    lobe.g = g;
    return integrateAbout(wr, lobeSupport(g), [&](const glm::dvec3& wi) {
        return phongBrdf(lobe, n, wo, wi).g * std::max(0.0, glm::dot(n, wi));
    });
}

std::vector<double> exponents() {  // 1 to 10^4, 4 per decade
    std::vector<double> g;
    for (int k = 0; k <= 16; ++k) g.push_back(std::pow(10.0, k / 4.0));
    return g;
}

}  // namespace

TEST(Phong, TheSpecularLobeReflectsExactlyKsAtNormalIncidenceForEveryExponent) {
    for (double g : exponents()) EXPECT_NEAR(specularAlbedo(g, 0.0), 1.0, 1e-3) << "g = " << g;
    EXPECT_NEAR(phongNormalisation(0), 1 / kPi, 1e-15);
}

TEST(Phong, NoViewReflectsMoreThanKdPlusKs) {
    // Towards grazing the lobe dips below the horizon: the albedo falls, never rises above 1.
    for (double g : exponents()) {
        double previous = 1.0 + 1e-3;
        for (double view : {0.0, 0.5, 1.0, 1.3, 1.5}) {
            const double a = specularAlbedo(g, view);
            EXPECT_LE(a, previous + 1e-4) << "g = " << g << ", view " << view;
            EXPECT_GT(a, 0.0) << "g = " << g << ", view " << view;
            previous = a;
        }
    }
    PhongLobe diffuse;
    diffuse.kd = {0.25, 0.5, 0.75};
    const glm::dvec3 n(0, 0, 1), wo = fromAngles(1.2, 2.0);
    const double a = integrateAbout(n, kPi / 2, [&](const glm::dvec3& wi) {
        return phongBrdf(diffuse, n, wo, wi).b * glm::dot(n, wi);
    });
    EXPECT_NEAR(a, 0.75, 1e-4);
}

TEST(Phong, ReciprocalAndZeroBelowTheSurface) {
    PhongLobe lobe{{0.3, 0.2, 0.1}, {0.4, 0.4, 0.4}, 37};
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.2, -0.3, 0.9));
    Rng rng(5);
    for (int k = 0; k < 200; ++k) {
        glm::dvec3 a = fromAngles(std::acos(rng.uniformDouble()), 2 * kPi * rng.uniformDouble());
        glm::dvec3 b = fromAngles(std::acos(rng.uniformDouble()), 2 * kPi * rng.uniformDouble());
        glm::dvec3 t, s;
        orthonormalBasis(n, t, s);
        a = a.x * t + a.y * s + a.z * n, b = b.x * t + b.y * s + b.z * n;
        const Rgb ab = phongBrdf(lobe, n, a, b), ba = phongBrdf(lobe, n, b, a);
        ASSERT_NEAR(ab.r, ba.r, 1e-12 * (1 + ab.r));
        const Rgb below =
            phongBrdf(lobe, n, a, glm::reflect(b, n));  // b mirrored through the plane
        ASSERT_EQ(below.r, 0.0);
    }
}

TEST(Phong, ThePdfIntegratesToOneAndSamplingEstimatesTheAlbedo) {
    const glm::dvec3 n(0, 0, 1);
    for (const PhongLobe& lobe : {PhongLobe{{0.5, 0.5, 0.5}, {0.3, 0.3, 0.3}, 20},
                                  PhongLobe{{0.1, 0.1, 0.1}, {0.8, 0.8, 0.8}, 1e4},
                                  PhongLobe{{0.0, 0.0, 0.0}, {0.9, 0.9, 0.9}, 1},
                                  PhongLobe{{0.7, 0.6, 0.5}, {0.0, 0.0, 0.0}, 50}}) {
        for (double view : {0.0, 0.7, 1.4}) {
            const glm::dvec3 wo = fromAngles(view, 1.0);
            const glm::dvec3 wr = 2.0 * glm::dot(n, wo) * n - wo;
            // The lobe near ωr finely, the rest of the sphere (the diffuse part) on its own grid.
            const double support = lobeSupport(lobe.g);
            auto pdf = [&](const glm::dvec3& wi) { return phongPdf(lobe, n, wo, wi); };
            const double total =
                integrateAbout(wr, support, pdf) + integrateAbout(wr, kPi, pdf, 2000, 512, support);
            EXPECT_NEAR(total, 1.0, 2e-3) << "g " << lobe.g << " view " << view;
            // The estimator's mean is the albedo: kd, plus the specular part by quadrature.
            const PhongLobe specular{{}, lobe.ks, lobe.g};
            const double truth =
                lobe.kd.r + integrateAbout(wr, support, [&](const glm::dvec3& wi) {
                    return phongBrdf(specular, n, wo, wi).r * std::max(0.0, glm::dot(n, wi));
                });
            Rng rng(11);
            const int N = 200000;
            double sum = 0, sum2 = 0;
            for (int i = 0; i < N; ++i) {
                const PhongSample s = samplePhong(lobe, n, wo, rng.uniformDouble(),
                                                  rng.uniformDouble(), rng.uniformDouble());
                ASSERT_TRUE(std::isfinite(s.weight.r) && s.weight.r >= 0);
                sum += s.weight.r, sum2 += s.weight.r * s.weight.r;
            }
            const double m = sum / N, se = std::sqrt(std::max(0.0, sum2 / N - m * m) / N);
            EXPECT_NEAR(m, truth, 4 * se + 2e-3) << "g " << lobe.g << " view " << view;
        }
    }
}

TEST(Phong, HardCasesStayFinite) {
    // A near mirror seen at grazing, samples at the ends of [0, 1), a normal pointing down.
    const PhongLobe mirror{{0, 0, 0}, {1, 1, 1}, 1e4};
    for (const glm::dvec3& n : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0)}) {
        glm::dvec3 t, b;
        orthonormalBasis(n, t, b);
        EXPECT_NEAR(glm::dot(t, b), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(glm::cross(t, b) - n), 0.0, 1e-12);
        const glm::dvec3 wo = glm::normalize(t + 1e-6 * n);
        for (double u : {0.0, 0.5, 1.0 - 1e-16})
            for (double v : {0.0, 0.999999}) {
                const PhongSample s = samplePhong(mirror, n, wo, u, u, v);
                EXPECT_TRUE(std::isfinite(s.pdf) && std::isfinite(s.weight.r));
                EXPECT_TRUE(std::isfinite(phongBrdf(mirror, n, wo, s.wi).r));
            }
        // Seen from below: nothing reflected, nothing sampled.
        const PhongSample below = samplePhong(mirror, n, -n, 0.5, 0.5, 0.5);
        EXPECT_EQ(below.weight.r, 0.0);
        EXPECT_EQ(below.pdf, 0.0);
    }
}
