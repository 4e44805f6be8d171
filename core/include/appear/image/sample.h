#pragma once

#include <appear/image/image.h>

namespace appear {

// Continuous sampling at (x, y) in pixel coordinates, where pixel (i, j) has its centre at
// (i + 0.5, j + 0.5). Coordinates outside the image clamp to the edge pixels. Writes
// image.channels values to out.

// Bilinear interpolation of the four nearest pixel centres.
void sampleBilinear(ConstImageView image, double x, double y, float* out);

// The same with the image repeated in both directions (texture addressing "wrap"): x and y
// taken modulo the width and height.
void sampleBilinearWrapped(ConstImageView image, double x, double y, float* out);

// Bicubic convolution (Keys 1981, a = -0.5: the Catmull-Rom cubic, which interpolates and
// reproduces quadratics) over the 4x4 nearest pixel centres. May overshoot near edges, as any
// interpolating cubic does.
void sampleBicubic(ConstImageView image, double x, double y, float* out);

// The Keys cubic kernel weight for distance t (a = -0.5).
double keysCubic(double t);

}  // namespace appear
