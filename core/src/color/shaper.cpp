#include <appear/color/shaper.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <appear/util/error.h>

namespace appear {
namespace {
// CIE 1976 lightness L*(Y) / 100 with the exact rational constants (continuous at the joint).
constexpr double kEpsilon = 216.0 / 24389.0, kKappa = 24389.0 / 27.0;
double lightness(double y) {
    return y > kEpsilon ? 1.16 * std::cbrt(y) - 0.16 : kKappa * y / 100.0;
}
double lightnessInverse(double l) {
    const double L = 100.0 * l;
    if (L > 8.0) {
        const double f = (L + 16.0) / 116.0;
        return f * f * f;
    }
    return L / kKappa;
}
}  // namespace

void HdrShaper::validate() const {
    if (stops < 0 || stops > 16)
        throw InputError("shaper: stops must be in [0, 16], got " + std::to_string(stops));
    if (!(sdrFraction > 0 && sdrFraction <= 1))
        throw InputError("shaper: the display-range fraction must be in (0, 1]");
    if (stops == 0 && sdrFraction != 1)
        throw InputError(
            "shaper: with 0 stops of highlights the display range must take the whole table "
            "(fraction 1)");
    if (stops > 0 && sdrFraction == 1)
        throw InputError("shaper: highlights need a share of the table (fraction < 1)");
}

double HdrShaper::maxLinear() const {
    return std::ldexp(1.0, stops);
}

double HdrShaper::encode(double x) const {
    if (!(x > 0)) return 0.0;  // negatives, zero and NaN
    if (x <= 1) return sdrFraction * lightness(x);
    if (stops == 0) return 1.0;
    const double e = sdrFraction + (1 - sdrFraction) * std::log2(x) / double(stops);
    return std::min(e, 1.0);
}

double HdrShaper::decode(double e) const {
    if (!(e > 0)) return 0.0;
    e = std::min(e, 1.0);
    if (e <= sdrFraction) return lightnessInverse(e / sdrFraction);
    return std::exp2((e - sdrFraction) / (1 - sdrFraction) * double(stops));
}

std::string HdrShaper::toString() const {
    std::ostringstream os;
    os << "CIE L* on [0, 1] over " << sdrFraction << " of the range, log2 up to 2^" << stops
       << " = " << maxLinear();
    return os.str();
}

ShaperTable::ShaperTable(const HdrShaper& shaper, bool inverse, int entries) {
    if (entries < 16 || entries > 65536)
        throw InputError("shaper table: entries must be in [16, 65536]");
    const size_t n = size_t(entries);
    m_values.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const double u = double(i) / double(n - 1);
        m_values[i] = float(inverse ? shaper.decode(u) : shaper.encode(u * shaper.maxLinear()));
    }
    m_scale = float(double(n - 1) / (inverse ? 1.0 : shaper.maxLinear()));
}

}  // namespace appear
