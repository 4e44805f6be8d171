#pragma once

#include <appear/image/image.h>

namespace appear {

// Batch colour conversions over image views, parallel over rows (nthreads: 0 = all cores).
// They act on the first three channels; further channels (alpha...) are copied from src to dst
// where both have them. src and dst may be the same view (in place). Results agree with the
// double-precision scalar functions to ~1e-6 relative (float arithmetic; the sRGB decode uses a
// 4096-interval table with linear interpolation inside [0, 1], whose error is below 1e-7, and the
// exact formula outside it).

void srgbDecodeImage(ConstImageView src, ImageView dst, int nthreads = 0);
void srgbEncodeImage(ConstImageView src, ImageView dst, int nthreads = 0);
void linearRgbToXyzImage(ConstImageView src, ImageView dst, int nthreads = 0);
void xyzToLinearRgbImage(ConstImageView src, ImageView dst, int nthreads = 0);
void linearRgbToLabImage(ConstImageView src, ImageView dst, int nthreads = 0);
void labToLinearRgbImage(ConstImageView src, ImageView dst, int nthreads = 0);
// Encoded sRGB -> CIELAB (decode, matrix, Lab) in one pass.
void srgbToLabImage(ConstImageView src, ImageView dst, int nthreads = 0);

}  // namespace appear
