#pragma once

#include <appear/color/types.h>

namespace appear {

// Linear Rec.709 / sRGB <-> CIE XYZ with the D65 white. The matrices are derived in double from
// the primaries' chromaticities (R 0.64 0.33, G 0.30 0.60, B 0.15 0.06) and D65 (0.3127 0.3290),
// and the inverse is the exact numerical inverse, so the round trip is limited only by rounding.

// The D65 white point, Y = 1.
Xyz whiteD65();
// XYZ of a chromaticity (x, y) with luminance Y.
Xyz xyzFromChromaticity(double x, double y, double Y = 1.0);
// The RGB -> XYZ matrix for linear Rec.709 / sRGB.
const Mat3& rec709ToXyzMatrix();
// Its inverse.
const Mat3& xyzToRec709Matrix();

Xyz linearRgbToXyz(const Rgb& c);
Rgb xyzToLinearRgb(const Xyz& c);

// Relative luminance Y of linear Rec.709 RGB.
double luminance(const Rgb& c);

}  // namespace appear
