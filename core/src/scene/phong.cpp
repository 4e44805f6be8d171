#include <appear/scene/phong.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace appear {
namespace {

constexpr double kPi = std::numbers::pi;

double mean(const Rgb& c) {
    return (c.r + c.g + c.b) / 3.0;
}

// The mirror direction of wo about n, 2⟨n, wo⟩n − wo (glm::reflect reflects an incoming one).
glm::dvec3 reflect(const glm::dvec3& n, const glm::dvec3& wo) {
    return -glm::reflect(wo, n);
}

// The probability of sampling the specular part: in proportion to the albedos' means, with a
// 1% floor for a part that is present, so that its paths are never left to chance alone.
double specularChoice(const PhongLobe& lobe) {
    const double d = std::max(0.0, mean(lobe.kd)), s = std::max(0.0, mean(lobe.ks));
    if (s <= 0) return 0.0;
    if (d <= 0) return 1.0;
    return std::clamp(s / (d + s), 0.01, 0.99);
}

// cos^g, with 0^0 = 1 (g = 0 is a uniform lobe) and no underflow to denormals.
double lobePower(double c, double g) {
    if (c <= 0) return g == 0 ? 1.0 : 0.0;
    const double v = std::pow(c, g);
    return v < 1e-300 ? 0.0 : v;
}

}  // namespace

double phongNormalisation(double g) {
    return (g + 2.0) / (2.0 * kPi);
}

void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z), c = n.x * n.y * a;
    t = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = glm::dvec3(c, sign + n.y * n.y * a, -n.y);
}

Rgb phongBrdf(const PhongLobe& lobe, const glm::dvec3& n, const glm::dvec3& wo,
              const glm::dvec3& wi) {
    if (glm::dot(n, wo) <= 0 || glm::dot(n, wi) <= 0) return {};
    // A diffuse material skips the lobe (its power is the costliest part of the BRDF).
    const double lobeValue = !isBlack(lobe.ks) ? phongNormalisation(lobe.g) *
                                                     lobePower(glm::dot(reflect(n, wo), wi), lobe.g)
                                               : 0.0;
    return {lobe.kd.r / kPi + lobe.ks.r * lobeValue, lobe.kd.g / kPi + lobe.ks.g * lobeValue,
            lobe.kd.b / kPi + lobe.ks.b * lobeValue};
}

double phongPdf(const PhongLobe& lobe, const glm::dvec3& n, const glm::dvec3& wo,
                const glm::dvec3& wi) {
    const double ps = specularChoice(lobe);
    const double cosTheta = glm::dot(n, wi);
    const double diffuse = cosTheta > 0 ? cosTheta / kPi : 0.0;
    const double specular =
        ps > 0 ? (lobe.g + 1.0) / (2.0 * kPi) * lobePower(glm::dot(reflect(n, wo), wi), lobe.g)
               : 0.0;
    return (1.0 - ps) * diffuse + ps * specular;
}

PhongSample samplePhong(const PhongLobe& lobe, const glm::dvec3& n, const glm::dvec3& wo, double u1,
                        double u2, double u3) {
    PhongSample s;
    if (glm::dot(n, wo) <= 0) return s;
    const bool specular = u1 < specularChoice(lobe);
    s.specular = specular;
    const glm::dvec3 axis = specular ? reflect(n, wo) : n;
    // About the axis: cos α = u2^(1 / (g + 1)) for the lobe, cos θ = sqrt(u2) for the cosine.
    const double cosA = specular ? std::pow(u2, 1.0 / (lobe.g + 1.0)) : std::sqrt(u2);
    const double sinA = std::sqrt(std::max(0.0, 1.0 - cosA * cosA)), phi = 2.0 * kPi * u3;
    glm::dvec3 t, b;
    orthonormalBasis(axis, t, b);
    s.wi = glm::normalize(sinA * std::cos(phi) * t + sinA * std::sin(phi) * b + cosA * axis);
    s.pdf = phongPdf(lobe, n, wo, s.wi);
    const double cosTheta = glm::dot(n, s.wi);
    if (cosTheta <= 0 || !(s.pdf > 0)) return s;  // below the surface: no contribution
    const Rgb f = phongBrdf(lobe, n, wo, s.wi);
    const double k = cosTheta / s.pdf;
    s.weight = {f.r * k, f.g * k, f.b * k};
    return s;
}

}  // namespace appear
