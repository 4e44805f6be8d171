#pragma once

#include <cstdint>
#include <span>

#include <appear/image/image.h>

namespace appear {

// Image comparison metrics over the colour channels (the first three, or the first one of a
// single- or two-channel image); alpha is ignored. Images must have the same size. `mask`
// (one byte per pixel, non-zero = compared; empty = every pixel) restricts each metric to the
// pixels it selects; with none selected the images count as identical (MSE 0).

// Mean squared error, accumulated in double.
double meanSquaredError(ConstImageView a, ConstImageView b, std::span<const uint8_t> mask = {});

// Peak signal-to-noise ratio in dB for values whose nominal range is [0, peak]:
// 10 log10(peak² / MSE). Identical images give +infinity (callers writing files must map it,
// e.g. to JSON null).
double psnr(ConstImageView a, ConstImageView b, double peak = 1.0,
            std::span<const uint8_t> mask = {});

// Structural similarity (Wang, Bovik, Sheikh & Simoncelli 2004): Gaussian window σ = 1.5 px,
// K1 = 0.01, K2 = 0.03, dynamic range L = peak; mean of the per-channel SSIM maps (over the
// masked pixels: the windows still see their neighbours). 1 for identical images. Usually
// computed on display-encoded values (as the paper does).
double ssim(ConstImageView a, ConstImageView b, double peak = 1.0, int nthreads = 0,
            std::span<const uint8_t> mask = {});

}  // namespace appear
