#include <appear/color/delta_e_batch.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <appear/color/delta_e_fast.h>
#include <appear/util/vector_math.h>

#include "delta_e_terms.h"

// Compiled with -fno-math-errno -fno-trapping-math (core/CMakeLists.txt) so that sqrt becomes one
// instruction and the selects are if-converted, and the loops below vectorise; target_clones
// builds AVX-512 and AVX2 copies, one of them picked at load time.

namespace appear {

using namespace detail;  // the shared terms of delta_e_terms.h

namespace {

constexpr int kBlock = 64;

// sin z for z in [0, pi / 3] by its odd Taylor series to degree 11 (remainder below 2e-10).
inline float sinSmall(float z) {
    const float z2 = z * z;
    return z * (1.0f +
                z2 * (-1.0f / 6 +
                      z2 * (1.0f / 120 +
                            z2 * (-1.0f / 5040 + z2 * (1.0f / 362880 + z2 * (-1.0f / 39916800))))));
}

// One block of exactly kBlock colours (a fixed count, so no scalar remainder loop); fallback[k]
// marks the pairs deltaE2000Fast must redo (hues opposite to within 6e-4 degrees). The formula is
// rearranged to 8 square roots and 6 divisions a pair (deltaE2000Fast: 10 and 10): the query's
// chroma once, each colour's chroma precomputed, 1/C'1 and 1/C'2 from 1/(C'1 C'2), and the three
// weightings S_L, S_C, S_H through one reciprocal of their product.
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void block(
    float L1, float a1, float b1, const float* __restrict L2, const float* __restrict a2,
    const float* __restrict b2, const float* __restrict chroma2, float* __restrict out,
    uint8_t* __restrict fallback) {
    const float c1 = std::sqrt(a1 * a1 + b1 * b1);
    for (int k = 0; k < kBlock; ++k) {
        const float cAbMean = 0.5f * (c1 + chroma2[k]);
        const float m7 = pow7(cAbMean);
        const float g = 0.5f * (1.0f - std::sqrt(m7 / (m7 + k25Pow7)));
        const float ap1 = (1.0f + g) * a1, ap2 = (1.0f + g) * a2[k];
        const float cp1 = std::sqrt(ap1 * ap1 + b1 * b1);
        const float cp2 = std::sqrt(ap2 * ap2 + b2[k] * b2[k]);
        const float dL = L2[k] - L1, dC = cp2 - cp1, cProduct = cp1 * cp2;
        const bool chromatic = cProduct != 0.0f;
        const float iProduct = 1.0f / std::max(cProduct, 1e-30f);
        const float i1 = cp2 * iProduct, i2 = cp1 * iProduct;
        const float x1 = ap1 * i1, y1 = b1 * i1, x2 = ap2 * i2, y2 = b2[k] * i2;
        const float chord2 = (x1 - x2) * (x1 - x2) + (y1 - y2) * (y1 - y2);
        const float dHmag = std::sqrt(cProduct * chord2);
        const float cross = x1 * y2 - x2 * y1;
        const float dH = chromatic ? (cross < 0 ? -dHmag : dHmag) : 0.0f;
        const float ux = chromatic ? x1 + x2 : ap1 + ap2;
        const float uy = chromatic ? y1 + y2 : b1 + b2[k];
        const float lMean = 0.5f * (L1 + L2[k]), cMean = 0.5f * (cp1 + cp2);
        // The mean hue is the bisector of the shorter arc between the two hues: the direction of
        // the sum of their unit vectors, or where that sum is short (hues more than about 150
        // degrees apart, where it would lose precision) the perpendicular of their difference,
        // which is long there, turned toward the sum (the sign of their cross product).
        const bool shortSum = chromatic & (ux * ux + uy * uy < 0.25f);
        // Within 6e-4 degrees of opposite the cross product's sign is rounding, and eq. 14 jumps
        // there (CIEDE2000 is discontinuous at opposite hues): deltaE2000Fast decides.
        fallback[k] = uint8_t(shortSum & (std::fabs(cross) < 1e-5f));
        const float sign = cross < 0 ? -1.0f : 1.0f;
        const float vx = shortSum ? -sign * (y1 - y2) : ux, vy = shortSum ? sign * (x1 - x2) : uy;
        const float len = std::sqrt(vx * vx + vy * vy);
        const bool hasHue = len > 1e-12f;
        const float iLen = 1.0f / std::max(len, 1e-12f);
        const float c = hasHue ? vx * iLen : 1.0f, s = hasHue ? vy * iLen : 0.0f;
        const float hMean = hasHue ? hueDegrees(vy, vx) : 0.0f;
        const float t = hueWeightT(c, s);
        const float q = (hMean - 275.0f) * 0.04f, q2 = q * q;
        const float dTheta = 30.0f * expNegative(q2);
        const float cm7 = pow7(cMean);
        const float rC = 2.0f * std::sqrt(cm7 / (cm7 + k25Pow7));
        const float rT = q2 < 20.0f ? -sinSmall(2.0f * dTheta * kDeg) * rC : 0.0f;
        // S_L = 1 + 0.015 l50 / r = dl / r with r = sqrt(20 + l50) and dl = r + 0.015 l50.
        const float l50 = (lMean - 50.0f) * (lMean - 50.0f);
        const float r = std::sqrt(20.0f + l50), dl = r + 0.015f * l50;
        const float sC = 1.0f + 0.045f * cMean, sH = 1.0f + 0.015f * cMean * t;
        const float inv = 1.0f / (dl * sC * sH);
        const float tl = dL * r * sC * sH * inv, tc = dC * dl * sH * inv, th = dH * dl * sC * inv;
        out[k] = std::sqrt(std::max(0.0f, tl * tl + tc * tc + th * th + rT * tc * th));
    }
}

// The smallest of kBlock values, in 8 lanes so that the loop vectorises.
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) float minimum(
    const float* __restrict v) {
    float lanes[8];
    for (float& l : lanes) l = INFINITY;
    for (int k = 0; k < kBlock; k += 8)
        for (int j = 0; j < 8; ++j) lanes[j] = std::min(lanes[j], v[k + j]);
    float m = lanes[0];
    for (int j = 1; j < 8; ++j) m = std::min(m, lanes[j]);
    return m;
}

// A last, partial block copied into a full one, its free places filled with its last colour.
struct PaddedBlock {
    float L[kBlock], a[kBlock], b[kBlock], chroma[kBlock], out[kBlock];
    PaddedBlock(const float* L2, const float* a2, const float* b2, const float* chroma2, int m) {
        for (int k = 0; k < kBlock; ++k) {
            const int i = std::min(k, m - 1);
            L[k] = L2[i], a[k] = a2[i], b[k] = b2[i], chroma[k] = chroma2[i];
        }
    }
};

}  // namespace

float deltaE2000FastBatch(float L1, float a1, float b1, const float* L2, const float* a2,
                          const float* b2, const float* chroma2, size_t n, float* out) {
    uint8_t fallback[kBlock];
    float smallest = INFINITY;
    for (size_t start = 0; start < n; start += kBlock) {
        const int m = int(std::min<size_t>(kBlock, n - start));
        float* o = out + start;
        if (m == kBlock) {
            block(L1, a1, b1, L2 + start, a2 + start, b2 + start, chroma2 + start, o, fallback);
        } else {
            PaddedBlock p(L2 + start, a2 + start, b2 + start, chroma2 + start, m);
            block(L1, a1, b1, p.L, p.a, p.b, p.chroma, p.out, fallback);
            std::copy(p.out, p.out + m, o);
        }
        for (int k = 0; k < m; ++k)
            if (fallback[k]) {
                const size_t i = start + size_t(k);
                out[i] = deltaE2000Fast(L1, a1, b1, L2[i], a2[i], b2[i]);
            }
        smallest = std::min(smallest, m == kBlock ? minimum(o) : *std::min_element(o, o + m));
    }
    return smallest;
}

}  // namespace appear
