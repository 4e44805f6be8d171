#pragma once

#include <vector>

#include <appear/image/image.h>

namespace appear {

// Normalised 1D Gaussian weights for standard deviation sigma (pixels), truncated at
// radius = ceil(truncate * sigma); sigma <= 0 gives the single weight 1.
std::vector<float> gaussianKernel(double sigma, double truncate = 3.0);

// Separable Gaussian blur of every channel, sigma in pixels (x then y), edges clamped.
// dst may alias src. sigma = 0 copies.
void gaussianBlur(ConstImageView src, ImageView dst, double sigma, int nthreads = 0);
Image gaussianBlur(ConstImageView src, double sigma, int nthreads = 0);

}  // namespace appear
