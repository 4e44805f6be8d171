#pragma once

#include <iosfwd>

#include <Eigen/Core>

namespace appear {

// Small colour value types in double precision (the scalar reference path). Batch conversions
// over images use float and the same formulas (see convert_image.h).

// Linear RGB with Rec.709 / sRGB primaries and D65 white unless a function says otherwise.
struct Rgb {
    double r = 0, g = 0, b = 0;
};
// CIE 1931 XYZ, Y = 1 for the reference white.
struct Xyz {
    double x = 0, y = 0, z = 0;
};
// CIELAB (L in [0, 100] for in-gamut colours), relative to the D65 white unless given another.
struct Lab {
    double L = 0, a = 0, b = 0;
};
// CIELCh(ab): chroma C = |(a, b)|, hue h in degrees in [0, 360).
struct LCh {
    double L = 0, C = 0, h = 0;
};

// Channel-wise arithmetic on linear RGB, for radiance: products of a colour with a colour
// (a reflectance times a radiance) or a number, and sums.
inline Rgb operator*(const Rgb& a, const Rgb& b) {
    return {a.r * b.r, a.g * b.g, a.b * b.b};
}
inline Rgb operator*(const Rgb& a, double k) {
    return {a.r * k, a.g * k, a.b * k};
}
inline Rgb& operator+=(Rgb& a, const Rgb& b) {
    a.r += b.r, a.g += b.g, a.b += b.b;
    return a;
}
inline Rgb operator+(Rgb a, const Rgb& b) {
    return a += b;
}
inline bool isBlack(const Rgb& c) {
    return !(c.r > 0 || c.g > 0 || c.b > 0);
}

using Mat3 = Eigen::Matrix3d;

std::ostream& operator<<(std::ostream& os, const Rgb& c);
std::ostream& operator<<(std::ostream& os, const Xyz& c);
std::ostream& operator<<(std::ostream& os, const Lab& c);
std::ostream& operator<<(std::ostream& os, const LCh& c);

}  // namespace appear
