#pragma once

#include <appear/color/types.h>

namespace appear {

// The angle in degrees between two illuminant RGB vectors: the colour-constancy literature's
// error measure (independent of intensity). Computed as atan2(|a x b|, a . b), which stays
// accurate for tiny angles where acos loses half its digits. Throws InputError if either vector
// is zero or non-finite (its direction is undefined).
double angularErrorDegrees(const Rgb& a, const Rgb& b);

}  // namespace appear
