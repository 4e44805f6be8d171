#include <appear/color/xyz.h>

#include <Eigen/LU>

namespace appear {

Xyz xyzFromChromaticity(double x, double y, double Y) {
    return {x * Y / y, Y, (1.0 - x - y) * Y / y};
}

Xyz whiteD65() {
    return xyzFromChromaticity(0.3127, 0.3290);
}

namespace {

Mat3 deriveRec709ToXyz() {
    const Xyz r = xyzFromChromaticity(0.64, 0.33);
    const Xyz g = xyzFromChromaticity(0.30, 0.60);
    const Xyz b = xyzFromChromaticity(0.15, 0.06);
    Mat3 primaries;
    primaries << r.x, g.x, b.x, r.y, g.y, b.y, r.z, g.z, b.z;
    const Xyz w = whiteD65();
    // Scale each primary so that RGB (1, 1, 1) maps to the white point.
    const Eigen::Vector3d s = primaries.inverse() * Eigen::Vector3d(w.x, w.y, w.z);
    return primaries * s.asDiagonal();
}

Eigen::Vector3d vec(const Rgb& c) {
    return {c.r, c.g, c.b};
}
Eigen::Vector3d vec(const Xyz& c) {
    return {c.x, c.y, c.z};
}

}  // namespace

const Mat3& rec709ToXyzMatrix() {
    static const Mat3 m = deriveRec709ToXyz();
    return m;
}

const Mat3& xyzToRec709Matrix() {
    static const Mat3 m = rec709ToXyzMatrix().inverse();
    return m;
}

Xyz linearRgbToXyz(const Rgb& c) {
    const Eigen::Vector3d v = rec709ToXyzMatrix() * vec(c);
    return {v.x(), v.y(), v.z()};
}

Rgb xyzToLinearRgb(const Xyz& c) {
    const Eigen::Vector3d v = xyzToRec709Matrix() * vec(c);
    return {v.x(), v.y(), v.z()};
}

double luminance(const Rgb& c) {
    const Mat3& m = rec709ToXyzMatrix();
    return m(1, 0) * c.r + m(1, 1) * c.g + m(1, 2) * c.b;
}

}  // namespace appear
