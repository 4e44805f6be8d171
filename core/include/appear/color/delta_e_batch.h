#pragma once

#include <cstddef>

namespace appear {

// deltaE2000Fast from one colour (L1, a1, b1) to n colours given as separate L, a, b arrays,
// written to out[0, n). The same formula, branch-free so that it runs 8 or 16 colours at a time
// where the CPU has AVX2 or AVX-512 (4 with SSE2 otherwise). Two differences, both far below the
// 2e-3 by which deltaE2000Fast itself differs from deltaE2000: the rotation term's exp and sin
// are polynomials (relative error below 2e-7); and the mean hue of eq. 14, the bisector of the
// shorter arc between the two hues, comes from the unit hue vectors (their sum, or for hues more
// than about 150 degrees apart the perpendicular of their difference) instead of from their
// angles. Hues opposite to within 6e-4 degrees, where eq. 14 jumps, go through deltaE2000Fast.
// Every value is deltaE2000Fast's within 1e-4 (tests/unit/color/delta_e_test.cpp). chroma2[k] is
// sqrt(a2[k]^2 + b2[k]^2), precomputed by the caller (it is the same for every query). Returns the
// smallest value written (infinity for n = 0).
float deltaE2000FastBatch(float L1, float a1, float b1, const float* L2, const float* a2,
                          const float* b2, const float* chroma2, size_t n, float* out);

}  // namespace appear
