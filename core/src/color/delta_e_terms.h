#pragma once

// Terms of CIEDE2000 shared by deltaE2000Fast and its batch form (private to core/color),
// written with selects instead of branches so that they vectorise inside the batch's loop.

#include <algorithm>
#include <cmath>

namespace appear::detail {

constexpr float kPi = 3.14159265358979f;
constexpr float kDeg = kPi / 180.0f;
constexpr float k25Pow7 = 6103515625.0f;

inline float pow7(float x) {
    const float x2 = x * x;
    return x2 * x2 * x2 * x;
}

// atan2 in degrees in [0, 360): octant reduction and a degree-11 odd minimax polynomial for
// atan on [0, 1] (max error about 1e-5 degrees). 0 for the achromatic case, as in eq. 7.
inline float hueDegrees(float y, float x) {
    const float ax = std::fabs(x), ay = std::fabs(y);
    const float hi = std::max(ax, ay), lo = std::min(ax, ay);
    const float t = lo / (hi > 0.0f ? hi : 1.0f), t2 = t * t;
    float r = ((((-0.0117212f * t2 + 0.05265332f) * t2 - 0.11643287f) * t2 + 0.19354346f) * t2 -
               0.33262347f) *
                  t2 +
              0.99997726f;
    r *= t;
    r = ay > ax ? 0.5f * kPi - r : r;
    r = x < 0 ? kPi - r : r;
    r = y < 0 ? -r : r;
    float h = r / kDeg;
    h = h < 0 ? h + 360.0f : h;
    return hi == 0.0f ? 0.0f : h;
}

// The hue weighting T (eq. 15) from the cosine and sine of the mean hue, by multiple-angle
// identities: cos(x - 30), cos 2x, cos(3x + 6), cos(4x - 63) without further trigonometry.
inline float hueWeightT(float c, float s) {
    const float c2 = 2 * c * c - 1, s2 = 2 * s * c;
    const float c3 = c * (4 * c * c - 3), s3 = s * (3 - 4 * s * s);
    const float c4 = 2 * c2 * c2 - 1, s4 = 2 * s2 * c2;
    return 1.0f - 0.17f * (c * 0.8660254f + s * 0.5f) + 0.24f * c2 +
           0.32f * (c3 * 0.9945219f - s3 * 0.1045285f) -
           0.20f * (c4 * 0.4539905f + s4 * 0.8910065f);
}

}  // namespace appear::detail
