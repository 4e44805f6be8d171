#include <appear/color/delta_e_batch.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <appear/color/delta_e_fast.h>
#include <appear/util/vector_math.h>

// Compiled with -fno-math-errno (core/CMakeLists.txt) so that sqrt becomes one instruction and
// the loops below vectorise; target_clones builds an AVX2 copy picked at load time.

namespace appear {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDeg = kPi / 180.0f;
constexpr float k25Pow7 = 6103515625.0f;
constexpr int kBlock = 64;

inline float pow7(float x) {
    const float x2 = x * x;
    return x2 * x2 * x2 * x;
}

// deltaE2000Fast's atan2 in degrees, with selects instead of branches.
inline float hueDegrees(float y, float x) {
    const float ax = std::fabs(x), ay = std::fabs(y);
    const float hi = std::max(ax, ay), lo = std::min(ax, ay);
    const float t = lo / std::max(hi, 1e-30f), t2 = t * t;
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

// sin z for z in [0, pi / 3] by its odd Taylor series to degree 11 (remainder below 2e-10).
inline float sinSmall(float z) {
    const float z2 = z * z;
    return z * (1.0f +
                z2 * (-1.0f / 6 +
                      z2 * (1.0f / 120 +
                            z2 * (-1.0f / 5040 + z2 * (1.0f / 362880 + z2 * (-1.0f / 39916800))))));
}

// One block of at most kBlock colours; fallback[k] marks the pairs deltaE2000Fast must redo.
__attribute__((target_clones("avx2", "default"))) void block(float L1, float a1, float b1,
                                                             const float* L2, const float* a2,
                                                             const float* b2, int n, float* out,
                                                             uint8_t* fallback) {
    const float c1 = std::sqrt(a1 * a1 + b1 * b1);
    for (int k = 0; k < n; ++k) {
        const float cAbMean = 0.5f * (c1 + std::sqrt(a2[k] * a2[k] + b2[k] * b2[k]));
        const float m7 = pow7(cAbMean);
        const float g = 0.5f * (1.0f - std::sqrt(m7 / (m7 + k25Pow7)));
        const float ap1 = (1.0f + g) * a1, ap2 = (1.0f + g) * a2[k];
        const float cp1 = std::sqrt(ap1 * ap1 + b1 * b1);
        const float cp2 = std::sqrt(ap2 * ap2 + b2[k] * b2[k]);
        const float dL = L2[k] - L1, dC = cp2 - cp1, cProduct = cp1 * cp2;
        const bool chromatic = cProduct != 0.0f;
        const float i1 = 1.0f / std::max(cp1, 1e-30f), i2 = 1.0f / std::max(cp2, 1e-30f);
        const float x1 = ap1 * i1, y1 = b1 * i1, x2 = ap2 * i2, y2 = b2[k] * i2;
        const float chord = std::sqrt((x1 - x2) * (x1 - x2) + (y1 - y2) * (y1 - y2));
        const float dHmag = std::sqrt(cProduct) * chord;
        const float cross = x1 * y2 - x2 * y1;
        const float dH = chromatic ? (cross < 0 ? -dHmag : dHmag) : 0.0f;
        const float ux = chromatic ? x1 + x2 : ap1 + ap2;
        const float uy = chromatic ? y1 + y2 : b1 + b2[k];
        const float lMean = 0.5f * (L1 + L2[k]), cMean = 0.5f * (cp1 + cp2);
        const float un = std::sqrt(ux * ux + uy * uy);
        fallback[k] = uint8_t(chromatic & (un < 0.5f));
        const bool hasHue = un > 1e-12f;
        const float iun = 1.0f / std::max(un, 1e-12f);
        const float c = hasHue ? ux * iun : 1.0f, s = hasHue ? uy * iun : 0.0f;
        const float hMean = hasHue ? hueDegrees(uy, ux) : 0.0f;
        const float c2 = 2 * c * c - 1, s2 = 2 * s * c;
        const float c3 = c * (4 * c * c - 3), s3 = s * (3 - 4 * s * s);
        const float c4 = 2 * c2 * c2 - 1, s4 = 2 * s2 * c2;
        const float t = 1.0f - 0.17f * (c * 0.8660254f + s * 0.5f) + 0.24f * c2 +
                        0.32f * (c3 * 0.9945219f - s3 * 0.1045285f) -
                        0.20f * (c4 * 0.4539905f + s4 * 0.8910065f);
        const float q = (hMean - 275.0f) * 0.04f, q2 = q * q;
        const float dTheta = 30.0f * expNegative(q2);
        const float cm7 = pow7(cMean);
        const float rC = 2.0f * std::sqrt(cm7 / (cm7 + k25Pow7));
        const float rT = q2 < 20.0f ? -sinSmall(2.0f * dTheta * kDeg) * rC : 0.0f;
        const float l50 = (lMean - 50.0f) * (lMean - 50.0f);
        const float sL = 1.0f + 0.015f * l50 / std::sqrt(20.0f + l50);
        const float sC = 1.0f + 0.045f * cMean, sH = 1.0f + 0.015f * cMean * t;
        const float tl = dL / sL, tc = dC / sC, th = dH / sH;
        out[k] = std::sqrt(std::max(0.0f, tl * tl + tc * tc + th * th + rT * tc * th));
    }
}

}  // namespace

void deltaE2000FastBatch(float L1, float a1, float b1, const float* L2, const float* a2,
                         const float* b2, size_t n, float* out) {
    uint8_t fallback[kBlock];
    for (size_t start = 0; start < n; start += kBlock) {
        const int m = int(std::min<size_t>(kBlock, n - start));
        block(L1, a1, b1, L2 + start, a2 + start, b2 + start, m, out + start, fallback);
        for (int k = 0; k < m; ++k)
            if (fallback[k])
                out[start + size_t(k)] =
                    deltaE2000Fast(L1, a1, b1, L2[start + size_t(k)], a2[start + size_t(k)],
                                   b2[start + size_t(k)]);
    }
}

}  // namespace appear
