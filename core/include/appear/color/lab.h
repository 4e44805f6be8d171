#pragma once

#include <appear/color/types.h>

namespace appear {

// CIE XYZ <-> CIELAB (CIE 15:2004) with the exact rational constants epsilon = 216/24389 and
// kappa = 24389/27, so the two branches of f meet continuously. The linear branch extends to
// negative XYZ (out-of-gamut colours) and the cube root to any HDR value: the round trip is exact
// for every finite input.

Lab xyzToLab(const Xyz& c, const Xyz& white);
Xyz labToXyz(const Lab& c, const Xyz& white);
// With the D65 white.
Lab xyzToLab(const Xyz& c);
Xyz labToXyz(const Lab& c);

// Lab <-> LCh(ab); h in degrees in [0, 360); h = 0 when a = b = 0.
LCh labToLch(const Lab& c);
Lab lchToLab(const LCh& c);

// Conveniences over linear Rec.709 RGB and encoded sRGB (D65).
Lab linearRgbToLab(const Rgb& c);
Rgb labToLinearRgb(const Lab& c);
Lab srgbToLab(const Rgb& encoded);
Rgb labToSrgb(const Lab& c);

}  // namespace appear
