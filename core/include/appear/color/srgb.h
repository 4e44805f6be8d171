#pragma once

#include <appear/color/types.h>

namespace appear {

// The sRGB transfer function, IEC 61966-2-1, exactly as specified (piecewise: a linear toe below
// 0.04045 encoded / 0.0031308 linear, a 2.4 power above). Values above 1 follow the power curve
// (HDR); negative values are mirrored, f(-v) = -f(v), as extended-range sRGB does, so the round
// trip is exact for every finite input.

// Encoded sRGB value -> linear.
double srgbDecode(double encoded);
// Linear value -> encoded sRGB.
double srgbEncode(double linear);
// Per channel.
Rgb srgbDecode(const Rgb& encoded);
Rgb srgbEncode(const Rgb& linear);

// Float forms for batch work: exact formula, evaluated in float.
float srgbDecodeF(float encoded);
float srgbEncodeF(float linear);

}  // namespace appear
