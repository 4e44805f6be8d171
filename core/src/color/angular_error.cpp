#include <appear/color/angular_error.h>

#include <cmath>
#include <sstream>

#include <appear/util/error.h>

namespace appear {

namespace {
void requireDirection(const Rgb& c, const char* which) {
    const double n2 = c.r * c.r + c.g * c.g + c.b * c.b;
    if (!std::isfinite(n2) || n2 <= 0.0) {
        std::ostringstream os;
        os << "angular error: the " << which << " illuminant " << c
           << " has no direction (zero or non-finite)";
        throw InputError(os.str());
    }
}
}  // namespace

double angularErrorDegrees(const Rgb& a, const Rgb& b) {
    requireDirection(a, "first");
    requireDirection(b, "second");
    const double cx = a.g * b.b - a.b * b.g;
    const double cy = a.b * b.r - a.r * b.b;
    const double cz = a.r * b.g - a.g * b.r;
    const double cross = std::sqrt(cx * cx + cy * cy + cz * cz);
    const double dot = a.r * b.r + a.g * b.g + a.b * b.b;
    return std::atan2(cross, dot) * (180.0 / M_PI);
}

}  // namespace appear
