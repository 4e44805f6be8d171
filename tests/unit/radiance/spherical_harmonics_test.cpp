#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include <appear/radiance/spherical_harmonics.h>
#include <appear/util/error.h>

using namespace appear;

namespace {

constexpr double kPi = std::numbers::pi;

// Legendre P_l(t) by Bonnet's recurrence, independently of the code under test's table.
double legendre(int l, double t) {
    double a = 1, b = t;
    if (l == 0) return a;
    for (int k = 1; k < l; ++k) {
        const double c = ((2 * k + 1) * t * b - k * a) / (k + 1);
        a = b, b = c;
    }
    return b;
}

// Directions on a (z, φ) grid with equal solid angles (uniform in z), for sphere integrals.
template <class F>
void forEachSphereCell(int nz, int nphi, F&& f) {
    const double omega = 4 * kPi / (double(nz) * nphi);
    for (int i = 0; i < nz; ++i)
        for (int j = 0; j < nphi; ++j) {
            const double z = -1 + (i + 0.5) * 2.0 / nz, phi = (j + 0.5) * 2 * kPi / nphi;
            const double s = std::sqrt(std::max(0.0, 1 - z * z));
            f(glm::dvec3(s * std::cos(phi), s * std::sin(phi), z), omega);
        }
}

}  // namespace

TEST(SphericalHarmonics, TheBasisIsOrthonormalOverTheSphere) {
    const int order = 10, n = order * order;
    const size_t nn = size_t(n);
    std::vector<double> gram(nn * nn, 0.0), y(nn);
    forEachSphereCell(400, 800, [&](const glm::dvec3& d, double omega) {
        evaluateSh(order, d, y.data());
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                gram[size_t(i * n + j)] += y[size_t(i)] * y[size_t(j)] * omega;
    });
    double worst = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            worst = std::max(worst, std::abs(gram[size_t(i * n + j)] - (i == j ? 1.0 : 0.0)));
    EXPECT_LT(worst, 2e-3);
}

TEST(SphericalHarmonics, IsFiniteAtThePolesAndMatchesTheFirstBandsClosedForms) {
    std::vector<double> y(16);
    for (const glm::dvec3& d :
         {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::normalize(glm::dvec3(0.3, -0.5, 0.8))}) {
        evaluateSh(4, d, y.data());
        for (double v : y) EXPECT_TRUE(std::isfinite(v));
        EXPECT_NEAR(y[0], 0.5 / std::sqrt(kPi), 1e-12);
        // Band 1 is ±sqrt(3 / 4π) times (y, z, x) at indices 1, 2, 3.
        const double k1 = std::sqrt(3 / (4 * kPi));
        EXPECT_NEAR(std::abs(y[1]), k1 * std::abs(d.y), 1e-12);
        EXPECT_NEAR(y[2], k1 * d.z, 1e-12);
        EXPECT_NEAR(std::abs(y[3]), k1 * std::abs(d.x), 1e-12);
    }
    EXPECT_THROW(evaluateSh(0, {0, 0, 1}, y.data()), InputError);
    EXPECT_THROW(evaluateSh(kMaxShOrder + 1, {0, 0, 1}, y.data()), InputError);
}

TEST(SphericalHarmonics, PhongZonalWeightsMatchQuadratureFromDiffuseToNearMirror) {
    // Λ_l = 2π ∫_0^1 t^g P_l(t) dt; with t = u^(1 / (g + 1)) it is 2π / (g + 1) ∫_0^1 P_l(t(u)) du,
    // smooth for every g, by the midpoint rule.
    for (double g : {0.0, 1.0, 4.0, 37.5, 225.0, 1e4}) {
        const std::vector<double> w = phongZonalWeights(kMaxShOrder, g);
        for (int l = 0; l < kMaxShOrder; ++l) {
            const int steps = 200000;
            double sum = 0;
            for (int k = 0; k < steps; ++k)
                sum += legendre(l, std::pow((k + 0.5) / steps, 1 / (g + 1)));
            const double expected = 2 * kPi / (g + 1) * sum / steps;
            EXPECT_NEAR(w[size_t(l)], expected, 1e-6 * 2 * kPi / (g + 1) + 1e-9)
                << "g " << g << " band " << l;
        }
    }
    EXPECT_THROW(phongZonalWeights(8, -1), InputError);
}

TEST(SphericalHarmonics, TheZonalConvolutionIsTheLobeIntegralOfABandLimitedLight) {
    // Funk–Hecke on a light of bands ≤ 3: the order-4 convolution is exact.
    const glm::dvec3 axis = glm::normalize(glm::dvec3(0.2, 0.7, -0.4));
    const auto light = [](const glm::dvec3& d) {
        return 1 + 0.5 * d.x * d.y + 0.3 * d.z * d.z * d.x;
    };
    const int order = 4, n = order * order;
    const size_t nn = size_t(n);
    std::vector<double> coeff(nn, 0.0), y(nn);
    double brute = 0;
    const double g = 6;
    forEachSphereCell(800, 1600, [&](const glm::dvec3& d, double omega) {
        evaluateSh(order, d, y.data());
        for (int k = 0; k < n; ++k) coeff[size_t(k)] += light(d) * y[size_t(k)] * omega;
        brute += light(d) * std::pow(std::max(0.0, glm::dot(axis, d)), g) * omega;
    });
    const std::vector<double> lambda = phongZonalWeights(order, g);
    evaluateSh(order, axis, y.data());
    double sh = 0;
    for (int l = 0; l < order; ++l)
        for (int k = l * l; k < (l + 1) * (l + 1); ++k)
            sh += lambda[size_t(l)] * coeff[size_t(k)] * y[size_t(k)];
    EXPECT_NEAR(sh, brute, 2e-4 * brute);
}
