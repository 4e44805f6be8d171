#pragma once

// Filling a hole from its surroundings: what is left behind when an object is cut out of a
// photograph and pasted back in a new shape (thesis §6.3.3's in-place edit).

#include <span>

#include <appear/image/image.h>

namespace appear {

// The image with the pixels of low `known` weight (one value in [0, 1] per pixel; 1 = keep,
// 0 = fill; NaN counts as 0) filled by push–pull (Gortler et al. 1996): a pyramid of
// weight-averaged halvings (a coarse pixel's weight is min(1, Σ weights)), then each level
// blended as w·own + (1 − w)·(bilinear upsample of the coarser level). Fully known pixels are
// unchanged and the fill is smooth. With nothing known there is nothing to fill from: the image is
// returned as it is. Every channel is filled.
Image fillHoles(ConstImageView image, std::span<const float> known, int nthreads = 0);

}  // namespace appear
