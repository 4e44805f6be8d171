#include <appear/color/srgb.h>

#include <cmath>
#include <ostream>

namespace appear {

namespace {
constexpr double kEncodedBreak = 0.04045;
constexpr double kLinearBreak = 0.0031308;
}  // namespace

double srgbDecode(double v) {
    const double a = std::fabs(v);
    const double out = a <= kEncodedBreak ? a / 12.92 : std::pow((a + 0.055) / 1.055, 2.4);
    return std::copysign(out, v);
}

double srgbEncode(double v) {
    const double a = std::fabs(v);
    const double out = a <= kLinearBreak ? a * 12.92 : 1.055 * std::pow(a, 1.0 / 2.4) - 0.055;
    return std::copysign(out, v);
}

Rgb srgbDecode(const Rgb& c) {
    return {srgbDecode(c.r), srgbDecode(c.g), srgbDecode(c.b)};
}
Rgb srgbEncode(const Rgb& c) {
    return {srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b)};
}

float srgbDecodeF(float v) {
    const float a = std::fabs(v);
    const float out =
        a <= 0.04045f ? a * (1.0f / 12.92f) : std::pow((a + 0.055f) * (1.0f / 1.055f), 2.4f);
    return std::copysign(out, v);
}

float srgbEncodeF(float v) {
    const float a = std::fabs(v);
    const float out = a <= 0.0031308f ? a * 12.92f : 1.055f * std::pow(a, 1.0f / 2.4f) - 0.055f;
    return std::copysign(out, v);
}

std::ostream& operator<<(std::ostream& os, const Rgb& c) {
    return os << "rgb(" << c.r << ", " << c.g << ", " << c.b << ")";
}
std::ostream& operator<<(std::ostream& os, const Xyz& c) {
    return os << "xyz(" << c.x << ", " << c.y << ", " << c.z << ")";
}
std::ostream& operator<<(std::ostream& os, const Lab& c) {
    return os << "lab(" << c.L << ", " << c.a << ", " << c.b << ")";
}
std::ostream& operator<<(std::ostream& os, const LCh& c) {
    return os << "lch(" << c.L << ", " << c.C << ", " << c.h << ")";
}

}  // namespace appear
