#pragma once

// Elementary functions written so that loops over them vectorise (no branches, no calls), for
// the inner loops that rank or weight many candidates. Compile callers with -fno-math-errno
// -fno-trapping-math (core/CMakeLists.txt) or GCC keeps the loops scalar.

#include <algorithm>
#include <bit>
#include <cstdint>

namespace appear {

// e^-x for x >= 0, with x clamped to 87 (e^-87 ~ 1.6e-38, near the smallest normal float);
// relative error below 2e-7. e^-x = 2^-i e^-(f ln 2) with i = round(x log2 e) and f in
// [-1/2, 1/2]: adding 2^23 rounds to the integer i and leaves it in the low mantissa bits, from
// which the power of two is built in the exponent bits (no float-to-int conversion, which keeps
// GCC's AVX2 code from vectorising); the rest is a degree-8 Taylor polynomial on [-0.35, 0.35]
// (remainder below 2e-10).
inline float expNegative(float x) {
    const float y = std::clamp(x, 0.0f, 87.0f) * 1.44269504f;
    const float shifted = y + 8388608.0f;  // 2^23
    const float f = (y - (shifted - 8388608.0f)) * 0.693147181f;
    const float p =
        1.0f +
        f * (-1.0f +
             f * (0.5f +
                  f * (-1.0f / 6 +
                       f * (1.0f / 24 +
                            f * (-1.0f / 120 +
                                 f * (1.0f / 720 + f * (-1.0f / 5040 + f * (1.0f / 40320))))))));
    const uint32_t i = std::bit_cast<uint32_t>(shifted) - 0x4B000000u;
    return p * std::bit_cast<float>((127u - i) << 23);
}

}  // namespace appear
