#include <appear/color/delta_e.h>

#include <cmath>

namespace appear {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double k25Pow7 = 6103515625.0;  // 25^7

double pow7(double x) {
    const double x2 = x * x;
    return x2 * x2 * x2 * x;
}

// Hue angle in degrees in [0, 360); 0 for the achromatic case (eq. 7).
double hueDegrees(double b, double aPrime) {
    if (b == 0.0 && aPrime == 0.0) return 0.0;
    double h = std::atan2(b, aPrime) / kDeg;
    if (h < 0.0) h += 360.0;
    return h;
}

}  // namespace

double deltaE2000(const Lab& c1, const Lab& c2, const DeltaE2000Weights& w) {
    // Eqs. (2)-(5): a' rescaled by G so that near-neutral colours are not over-weighted.
    const double cAb1 = std::hypot(c1.a, c1.b);
    const double cAb2 = std::hypot(c2.a, c2.b);
    const double cAbMean7 = pow7(0.5 * (cAb1 + cAb2));
    const double g = 0.5 * (1.0 - std::sqrt(cAbMean7 / (cAbMean7 + k25Pow7)));
    const double a1 = (1.0 + g) * c1.a;
    const double a2 = (1.0 + g) * c2.a;
    const double cp1 = std::hypot(a1, c1.b);
    const double cp2 = std::hypot(a2, c2.b);
    const double hp1 = hueDegrees(c1.b, a1);
    const double hp2 = hueDegrees(c2.b, a2);

    // Eqs. (8)-(11).
    const double dL = c2.L - c1.L;
    const double dC = cp2 - cp1;
    const double cProduct = cp1 * cp2;
    double dh = 0.0;
    if (cProduct != 0.0) {
        dh = hp2 - hp1;
        if (dh > 180.0)
            dh -= 360.0;
        else if (dh < -180.0)
            dh += 360.0;
    }
    const double dH = 2.0 * std::sqrt(cProduct) * std::sin(0.5 * dh * kDeg);

    // Eqs. (12)-(22).
    const double lMean = 0.5 * (c1.L + c2.L);
    const double cMean = 0.5 * (cp1 + cp2);
    double hMean = hp1 + hp2;
    if (cProduct != 0.0) {
        if (std::fabs(hp1 - hp2) <= 180.0)
            hMean *= 0.5;
        else if (hMean < 360.0)
            hMean = 0.5 * (hMean + 360.0);
        else
            hMean = 0.5 * (hMean - 360.0);
    }
    const double t =
        1.0 - 0.17 * std::cos((hMean - 30.0) * kDeg) + 0.24 * std::cos(2.0 * hMean * kDeg) +
        0.32 * std::cos((3.0 * hMean + 6.0) * kDeg) - 0.20 * std::cos((4.0 * hMean - 63.0) * kDeg);
    const double dTheta = 30.0 * std::exp(-std::pow((hMean - 275.0) / 25.0, 2.0));
    const double cMean7 = pow7(cMean);
    const double rC = 2.0 * std::sqrt(cMean7 / (cMean7 + k25Pow7));
    const double l50 = (lMean - 50.0) * (lMean - 50.0);
    const double sL = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
    const double sC = 1.0 + 0.045 * cMean;
    const double sH = 1.0 + 0.015 * cMean * t;
    const double rT = -std::sin(2.0 * dTheta * kDeg) * rC;

    const double tl = dL / (w.kL * sL);
    const double tc = dC / (w.kC * sC);
    const double th = dH / (w.kH * sH);
    // The sum is >= 0 mathematically (|rT| < 2); max() guards rounding for identical colours.
    return std::sqrt(std::max(0.0, tl * tl + tc * tc + th * th + rT * tc * th));
}

double deltaE76(const Lab& a, const Lab& b) {
    const double dL = a.L - b.L, da = a.a - b.a, db = a.b - b.b;
    return std::sqrt(dL * dL + da * da + db * db);
}

}  // namespace appear
