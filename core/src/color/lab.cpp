#include <appear/color/lab.h>

#include <cmath>

#include <appear/color/srgb.h>
#include <appear/color/xyz.h>

namespace appear {

namespace {

constexpr double kEpsilon = 216.0 / 24389.0;
constexpr double kKappa = 24389.0 / 27.0;

double labF(double t) {
    return t > kEpsilon ? std::cbrt(t) : (kKappa * t + 16.0) / 116.0;
}

double labFInverse(double f) {
    const double f3 = f * f * f;
    return f3 > kEpsilon ? f3 : (116.0 * f - 16.0) / kKappa;
}

}  // namespace

Lab xyzToLab(const Xyz& c, const Xyz& w) {
    const double fx = labF(c.x / w.x);
    const double fy = labF(c.y / w.y);
    const double fz = labF(c.z / w.z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Xyz labToXyz(const Lab& c, const Xyz& w) {
    const double fy = (c.L + 16.0) / 116.0;
    const double fx = fy + c.a / 500.0;
    const double fz = fy - c.b / 200.0;
    return {w.x * labFInverse(fx), w.y * labFInverse(fy), w.z * labFInverse(fz)};
}

Lab xyzToLab(const Xyz& c) {
    return xyzToLab(c, whiteD65());
}
Xyz labToXyz(const Lab& c) {
    return labToXyz(c, whiteD65());
}

LCh labToLch(const Lab& c) {
    const double C = std::hypot(c.a, c.b);
    double h = C > 0 ? std::atan2(c.b, c.a) * (180.0 / M_PI) : 0.0;
    if (h < 0) h += 360.0;
    if (h >= 360.0) h -= 360.0;
    return {c.L, C, h};
}

Lab lchToLab(const LCh& c) {
    const double h = c.h * (M_PI / 180.0);
    return {c.L, c.C * std::cos(h), c.C * std::sin(h)};
}

Lab linearRgbToLab(const Rgb& c) {
    return xyzToLab(linearRgbToXyz(c));
}
Rgb labToLinearRgb(const Lab& c) {
    return xyzToLinearRgb(labToXyz(c));
}
Lab srgbToLab(const Rgb& e) {
    return linearRgbToLab(srgbDecode(e));
}
Rgb labToSrgb(const Lab& c) {
    return srgbEncode(labToLinearRgb(c));
}

}  // namespace appear
