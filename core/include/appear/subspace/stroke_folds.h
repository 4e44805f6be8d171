#pragma once

// Leave-one-stroke-out folds of a stroke layer: how an edit checks, from the user's own strokes,
// how much of a prediction to trust (each stroke in turn is predicted from the others).

#include <vector>

#include <appear/image/image.h>

namespace appear {

struct StrokeFold {
    Image others;                 // the stroke layer (RGBA) without this stroke: alpha 0 on it
    std::vector<int64_t> pixels;  // the held-out stroke's pixels (y * width + x)
};

// One fold per stroke (4-connected component of alpha > 0.5), in scan order of each stroke's
// first pixel; none for a layer of fewer than two strokes (nothing to predict one from).
std::vector<StrokeFold> strokeFolds(ConstImageView strokes);

// Mean CIEDE2000 over `pixels` between `image` (linear RGB(A)) and the strokes' colours there.
double strokeError(ConstImageView image, ConstImageView strokes,
                   const std::vector<int64_t>& pixels);

}  // namespace appear
