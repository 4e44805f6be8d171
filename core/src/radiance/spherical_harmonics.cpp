#include <appear/radiance/spherical_harmonics.h>

#include <cmath>
#include <numbers>
#include <string>

#include <appear/util/error.h>

namespace appear {
namespace {

void checkOrder(int order) {
    if (order < 1 || order > kMaxShOrder)
        throw InputError("spherical harmonics: order " + std::to_string(order) + " outside [1, " +
                         std::to_string(kMaxShOrder) + "]");
}

// K_lm = sqrt((2l + 1) / (4π) (l − m)! / (l + m)!) for m ≥ 0, at l² + l + m, computed once.
const std::vector<double>& normalisations() {
    static const std::vector<double> k = [] {
        std::vector<double> t(size_t(kMaxShOrder * kMaxShOrder));
        for (int l = 0; l < kMaxShOrder; ++l)
            for (int m = 0; m <= l; ++m) {
                double ratio = 1;  // (l − m)! / (l + m)!
                for (int f = l - m + 1; f <= l + m; ++f) ratio /= f;
                t[size_t(l * l + l + m)] = std::sqrt((2 * l + 1) / (4 * std::numbers::pi) * ratio);
            }
        return t;
    }();
    return k;
}

}  // namespace

void evaluateSh(int order, const glm::dvec3& d, double* out) {
    checkOrder(order);
    // P_l^m(z) / (1 − z²)^{m/2} by the standard recurrences, times Re / Im (x + iy)^m, which is
    // (1 − z²)^{m/2} cos(mφ) / sin(mφ): no trigonometry and exact at the poles.
    const std::vector<double>& K = normalisations();
    const double z = d.z;
    double cm = 1, sm = 0;  // Re, Im of (x + iy)^m
    double pmm = 1;  // P_m^m / (1 − z²)^{m/2} = (−1)^m (2m − 1)!!, the phase dropped: (2m − 1)!!
    for (int m = 0; m < order; ++m) {
        double pPrev = 0, p = pmm;
        for (int l = m; l < order; ++l) {
            if (l == m + 1) {
                pPrev = p, p = z * (2 * m + 1) * pmm;
            } else if (l > m + 1) {
                const double next = ((2 * l - 1) * z * p - (l + m - 1) * pPrev) / (l - m);
                pPrev = p, p = next;
            }
            const double k = K[size_t(l * l + l + m)];
            if (m == 0) {
                out[l * l + l] = k * p;
            } else {
                out[l * l + l + m] = std::numbers::sqrt2 * k * p * cm;
                out[l * l + l - m] = std::numbers::sqrt2 * k * p * sm;
            }
        }
        pmm *= 2 * m + 1;
        const double c = cm * d.x - sm * d.y, s = cm * d.y + sm * d.x;
        cm = c, sm = s;
    }
}

std::vector<double> phongZonalWeights(int order, double g) {
    checkOrder(order);
    if (!(g >= 0) || !std::isfinite(g))
        throw InputError("spherical harmonics: Phong exponent must be finite and >= 0");
    // I_l(a) = ∫_0^1 t^a P_l(t) dt by Bonnet's recurrence (l + 1) P_{l+1} = (2l + 1) t P_l −
    // l P_{l−1}: I_{l+1}(a) = ((2l + 1) I_l(a + 1) − l I_{l−1}(a)) / (l + 1), from I_0(a) =
    // 1 / (a + 1) and I_1(a) = 1 / (a + 2). Band l needs I_l at exponents a .. a + (order − 1 − l),
    // so the table is triangular. Checked against quadrature (tests/unit/radiance).
    const size_t bands = size_t(order);
    std::vector<std::vector<double>> I(bands);
    for (int l = 0; l < order; ++l) {
        const int span = order - l;
        I[size_t(l)].resize(size_t(span));
        for (int j = 0; j < span; ++j) {
            const double a = g + j;
            if (l == 0)
                I[0][size_t(j)] = 1 / (a + 1);
            else if (l == 1)
                I[1][size_t(j)] = 1 / (a + 2);
            else
                I[size_t(l)][size_t(j)] = ((2 * l - 1) * I[size_t(l) - 1][size_t(j) + 1] -
                                           (l - 1) * I[size_t(l) - 2][size_t(j)]) /
                                          l;
        }
    }
    std::vector<double> weights(bands);
    for (int l = 0; l < order; ++l) weights[size_t(l)] = 2 * std::numbers::pi * I[size_t(l)][0];
    return weights;
}

}  // namespace appear
