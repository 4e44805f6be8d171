#pragma once

#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/flow.h>
#include <appear/subspace/subspace.h>

namespace appear {

// Pictures of points of a subspace (image vectors, e.g. reconstruct() results).

// The colour block as a resolution² linear RGB image (the reference's shape).
Image vectorColour(const Subspace& subspace, const std::vector<float>& vector);

// The deformation block on a size² grid of the reference, in pixels of that grid: where each
// reference pixel lies in the instance (bicubic upsampling, as the thesis's transfer does).
Flow vectorDeformation(const Subspace& subspace, const std::vector<float>& vector, int size,
                       int nthreads = 0);

// The instance the vector describes, on the canvas (RGBA, canvasSize²): its colour upsampled
// bicubically over the reference canvas's alpha, then moved into the instance's shape (the
// reference grid pulled through the inverse of the deformation).
Image renderVector(const Subspace& subspace, const std::vector<float>& vector, int nthreads = 0);

// The vector at `steps` standard deviations along basis vector j (steps may be negative).
std::vector<float> alongBasis(const Subspace& subspace, int j, double steps);

}  // namespace appear
