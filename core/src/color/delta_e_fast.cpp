#include <appear/color/delta_e_fast.h>

#include <algorithm>
#include <cmath>

namespace appear {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDeg = kPi / 180.0f;
constexpr float k25Pow7 = 6103515625.0f;

float pow7(float x) {
    const float x2 = x * x;
    return x2 * x2 * x2 * x;
}

// atan2 in degrees in [0, 360): octant reduction and a degree-11 odd minimax polynomial for
// atan on [0, 1] (max error about 1e-5 degrees). 0 for the achromatic case, as in eq. 7.
float hueDegreesFast(float y, float x) {
    const float ax = std::fabs(x), ay = std::fabs(y);
    const float hi = std::max(ax, ay), lo = std::min(ax, ay);
    if (hi == 0.0f) return 0.0f;
    const float t = lo / hi, t2 = t * t;
    float r = ((((-0.0117212f * t2 + 0.05265332f) * t2 - 0.11643287f) * t2 + 0.19354346f) * t2 -
               0.33262347f) *
                  t2 +
              0.99997726f;
    r *= t;
    if (ay > ax) r = 0.5f * kPi - r;
    if (x < 0) r = kPi - r;
    if (y < 0) r = -r;
    float h = r / kDeg;
    if (h < 0) h += 360.0f;
    return h;
}

}  // namespace

float deltaE2000Fast(float L1, float a1, float b1, float L2, float a2, float b2) {
    const float cAbMean = 0.5f * (std::sqrt(a1 * a1 + b1 * b1) + std::sqrt(a2 * a2 + b2 * b2));
    const float m7 = pow7(cAbMean);
    const float g = 0.5f * (1.0f - std::sqrt(m7 / (m7 + k25Pow7)));
    const float ap1 = (1.0f + g) * a1, ap2 = (1.0f + g) * a2;
    const float cp1 = std::sqrt(ap1 * ap1 + b1 * b1), cp2 = std::sqrt(ap2 * ap2 + b2 * b2);
    const float dL = L2 - L1, dC = cp2 - cp1, cProduct = cp1 * cp2;
    // Hue difference without angles (eqs. 10-11): 2 sqrt(C1 C2) sin(dh / 2) is sqrt(C1 C2) times
    // the distance between the two unit hue vectors (no cancellation for close hues), signed
    // like sin(dh), the cross product.
    float ux, uy, dH = 0.0f;
    if (cProduct != 0.0f) {
        const float i1 = 1.0f / cp1, i2 = 1.0f / cp2;
        const float x1 = ap1 * i1, y1 = b1 * i1, x2 = ap2 * i2, y2 = b2 * i2;
        const float chord = std::sqrt((x1 - x2) * (x1 - x2) + (y1 - y2) * (y1 - y2));
        dH = std::copysign(std::sqrt(cProduct) * chord, x1 * y2 - x2 * y1);
        // Mean hue (eq. 14) is the bisector of the shorter arc between the two hues: the
        // direction of the sum of their unit vectors.
        ux = x1 + x2, uy = y1 + y2;
    } else {
        // With one achromatic colour it is the other's hue.
        ux = ap1 + ap2, uy = b1 + b2;
    }
    const float lMean = 0.5f * (L1 + L2), cMean = 0.5f * (cp1 + cp2);
    const float un = std::sqrt(ux * ux + uy * uy);
    float c = 1.0f, s = 0.0f, hMean = 0.0f;
    if (cProduct != 0.0f && un < 0.5f) {
        // Hues more than about 150 degrees apart: the short sum vector would lose precision, so
        // the mean comes from the two angles as eq. 14 writes it.
        const float hp1 = hueDegreesFast(b1, ap1), hp2 = hueDegreesFast(b2, ap2);
        hMean = hp1 + hp2;
        if (std::fabs(hp1 - hp2) <= 180.0f)
            hMean *= 0.5f;
        else if (hMean < 360.0f)
            hMean = 0.5f * (hMean + 360.0f);
        else
            hMean = 0.5f * (hMean - 360.0f);
        c = std::cos(hMean * kDeg), s = std::sin(hMean * kDeg);
    } else if (un > 1e-12f) {
        c = ux / un, s = uy / un;
        hMean = hueDegreesFast(uy, ux);
    }
    // T from cos/sin of the mean hue: cos(x - 30), cos 2x, cos(3x + 6), cos(4x - 63).
    const float c2 = 2 * c * c - 1, s2 = 2 * s * c;
    const float c3 = c * (4 * c * c - 3), s3 = s * (3 - 4 * s * s);
    const float c4 = 2 * c2 * c2 - 1, s4 = 2 * s2 * c2;
    const float t = 1.0f - 0.17f * (c * 0.8660254f + s * 0.5f) + 0.24f * c2 +
                    0.32f * (c3 * 0.9945219f - s3 * 0.1045285f) -
                    0.20f * (c4 * 0.4539905f + s4 * 0.8910065f);
    // The rotation term lives near a hue of 275 degrees; beyond 4.5 widths (exp(-20) ~ 2e-9) it
    // is below single precision and skipped.
    const float q = (hMean - 275.0f) * 0.04f;
    float rT = 0.0f;
    if (q * q < 20.0f) {
        const float dTheta = 30.0f * std::exp(-q * q);
        const float cm7 = pow7(cMean);
        rT = -std::sin(2.0f * dTheta * kDeg) * 2.0f * std::sqrt(cm7 / (cm7 + k25Pow7));
    }
    const float l50 = (lMean - 50.0f) * (lMean - 50.0f);
    const float sL = 1.0f + 0.015f * l50 / std::sqrt(20.0f + l50);
    const float sC = 1.0f + 0.045f * cMean, sH = 1.0f + 0.015f * cMean * t;
    const float tl = dL / sL, tc = dC / sC, th = dH / sH;
    return std::sqrt(std::max(0.0f, tl * tl + tc * tc + th * th + rT * tc * th));
}

}  // namespace appear
