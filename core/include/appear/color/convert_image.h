#pragma once

#include <cstdint>

#include <appear/image/image.h>

namespace appear {

// Batch colour conversions over image views, parallel over rows (nthreads: 0 = all cores).
// They act on the first three channels; further channels (alpha...) are copied from src to dst
// where both have them. src and dst may be the same view (in place). Results agree with the
// double-precision scalar functions to ~1e-6 relative (float arithmetic; the sRGB decode uses a
// 4096-interval table with linear interpolation inside [0, 1], whose error is below 1e-7, and the
// exact formula outside it).

void srgbDecodeImage(ConstImageView src, ImageView dst, int nthreads = 0);
// 8-bit sRGB-encoded pixels (interleaved, srcChannels per pixel: 1 grey, 2 grey + alpha, 3 RGB,
// 4 RGBA) straight to linear float RGB or RGBA (dst has 3 or 4 channels): colour through a
// 256-entry table of the exact decode, alpha (alphaChannel, or -1) as value / 255. What an 8-bit
// file decodes to, without a float copy in between.
void srgb8ToLinearImage(const uint8_t* src, int srcChannels, int alphaChannel, ImageView dst,
                        int nthreads = 0);
void srgbEncodeImage(ConstImageView src, ImageView dst, int nthreads = 0);
void linearRgbToXyzImage(ConstImageView src, ImageView dst, int nthreads = 0);
void xyzToLinearRgbImage(ConstImageView src, ImageView dst, int nthreads = 0);
void linearRgbToLabImage(ConstImageView src, ImageView dst, int nthreads = 0);
void labToLinearRgbImage(ConstImageView src, ImageView dst, int nthreads = 0);
// CIELAB (3 channels) decoded to a new linear RGB image, for decoders whose inputs may be
// anything: a non-finite result becomes 0, so NaN never reaches a file.
Image labToFiniteLinearRgb(ConstImageView lab, int nthreads = 0);
// Encoded sRGB -> CIELAB (decode, matrix, Lab) in one pass.
void srgbToLabImage(ConstImageView src, ImageView dst, int nthreads = 0);

}  // namespace appear
