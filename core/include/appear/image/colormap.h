#pragma once

#include <appear/image/image.h>

namespace appear {

// Maps channel 0 of a scalar image to a perceptually ordered false-colour RGB image (an
// approximation of matplotlib's "inferno": black -> purple -> orange -> pale yellow), with lo
// mapped to the first colour and hi to the last; values outside clamp, NaN maps to lo. The RGB
// is linear, ready for writing with sRGB encoding. Used for difference maps people look at.
Image falseColor(ConstImageView scalar, double lo, double hi, int nthreads = 0);

}  // namespace appear
