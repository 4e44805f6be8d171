#pragma once

// Lossless prediction of a plane of integer codes, the decorrelation step in front of an entropy
// coder (the .apc codec's, docs/apc.md). Each code is predicted from its left (a), upper (b) and
// upper-left (c) neighbours by LOCO-I's median edge detector (Weinberger et al. 2000, the
// predictor of lossless JPEG-LS): min(a, b) if c >= max(a, b), max(a, b) if c <= min(a, b), and
// a + b - c otherwise; it follows horizontal and vertical edges without blurring them. The first
// row predicts from the left, the first column from above, the first code is predicted as 0.
//
// The prediction error is taken modulo 2^bits (so a residual has as many bits as a code, and the
// inverse is exact whatever the prediction) and folded so that small errors of either sign become
// small numbers (0, -1, 1, -2, 2 ... -> 0, 1, 2, 3, 4): on a smooth plane most residuals are then
// a few small values, which a byte-oriented entropy coder packs tightly.

#include <cstdint>
#include <span>
#include <vector>

namespace appear {

// The folded prediction residuals of a width x height plane of `bits`-bit codes (1..16; row by
// row). Throws InputError if the sizes disagree or a code does not fit in `bits`.
std::vector<uint16_t> predictionResiduals(std::span<const uint16_t> codes, int width, int height,
                                          int bits);
// The inverse: the codes whose residuals these are. Throws InputError under the same conditions
// (a residual that does not fit in `bits` is damage, not a code).
std::vector<uint16_t> codesFromResiduals(std::span<const uint16_t> residuals, int width, int height,
                                         int bits);

}  // namespace appear
