#pragma once

// Float kernels shared by the batch conversions: private to core/color.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace appear::detail {

// sRGB decode: table with linear interpolation on [0, 1], exact formula elsewhere.
float srgbDecodeTable(float v);

// Cube root of x > 0 to ~1 ulp: exponent-halving first guess, then two Halley steps
// (cubic convergence: 5e-2 -> 1e-4 -> 1e-12 relative, so float rounding dominates).
inline float cbrtPositive(float x) {
    uint32_t bits;
    std::memcpy(&bits, &x, 4);
    bits = bits / 3u + 709921077u;
    float y;
    std::memcpy(&y, &bits, 4);
    for (int i = 0; i < 2; ++i) {
        const float y3 = y * y * y;
        y = y * (y3 + 2.0f * x) / (2.0f * y3 + x);
    }
    return y;
}

constexpr float kLabEpsilon = 216.0f / 24389.0f;
constexpr float kLabKappa = 24389.0f / 27.0f;

inline float labF(float t) {
    return t > kLabEpsilon ? cbrtPositive(t) : (kLabKappa * t + 16.0f) * (1.0f / 116.0f);
}

inline float labFInverse(float f) {
    const float f3 = f * f * f;
    return f3 > kLabEpsilon ? f3 : (116.0f * f - 16.0f) * (1.0f / kLabKappa);
}

}  // namespace appear::detail
