#include <appear/color/delta_e_fast.h>

#include <algorithm>
#include <cmath>

#include "delta_e_terms.h"

namespace appear {

using namespace detail;  // the shared terms of delta_e_terms.h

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
        const float hp1 = hueDegrees(b1, ap1), hp2 = hueDegrees(b2, ap2);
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
        hMean = hueDegrees(uy, ux);
    }
    const float t = hueWeightT(c, s);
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
