#pragma once

#include <appear/image/image.h>

namespace appear {

// Image comparison metrics over the colour channels (the first three, or the first one of a
// single- or two-channel image); alpha is ignored. Images must have the same size.

// Mean squared error, accumulated in double.
double meanSquaredError(ConstImageView a, ConstImageView b);

// Peak signal-to-noise ratio in dB for values whose nominal range is [0, peak]:
// 10 log10(peak² / MSE). Identical images give +infinity (callers writing files must map it,
// e.g. to JSON null).
double psnr(ConstImageView a, ConstImageView b, double peak = 1.0);

// Structural similarity (Wang, Bovik, Sheikh & Simoncelli 2004): Gaussian window σ = 1.5 px,
// K1 = 0.01, K2 = 0.03, dynamic range L = peak; mean of the per-channel SSIM maps. 1 for
// identical images. Usually computed on display-encoded values (as the paper does).
double ssim(ConstImageView a, ConstImageView b, double peak = 1.0, int nthreads = 0);

}  // namespace appear
