#pragma once

#include <cstddef>

namespace appear {

// deltaE2000Fast from one colour (L1, a1, b1) to n colours given as separate L, a, b arrays,
// written to out[0, n). The same formula, branch-free so that it runs 8 colours at a time where
// the CPU has AVX2 (4 with SSE2 otherwise); the rotation term's exp and sin are polynomials
// (relative error below 1e-6), and the rare pairs whose hues are more than about 150 degrees
// apart go through deltaE2000Fast itself. So every value is deltaE2000Fast's within 1e-4
// (tests/unit/color/delta_e_test.cpp), at a fraction of its cost in the projection's inner loop.
void deltaE2000FastBatch(float L1, float a1, float b1, const float* L2, const float* a2,
                         const float* b2, size_t n, float* out);

}  // namespace appear
