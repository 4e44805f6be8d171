#pragma once

#include <appear/image/image.h>

namespace appear {

// Resizes to width x height, separably per axis: an axis that shrinks is area-averaged (each
// output pixel is the exact coverage-weighted mean of the input pixels under its footprint: no
// aliasing, no ringing), an axis that grows is bicubic (Keys a = -0.5, edges clamped). Alpha
// and every other channel are treated alike (premultiply first if colours must not bleed into
// transparent areas). Throws InputError for an empty source or a target size < 1.
Image resize(ConstImageView src, int width, int height, int nthreads = 0);

}  // namespace appear
