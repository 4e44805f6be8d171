#include <appear/balance/illuminant_prior.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <appear/color/xyz.h>
#include <appear/util/error.h>

namespace appear {
namespace {

// Kim, Kang et al. (2002): the Planckian locus's x as a cubic in 1/T, and y as a cubic in x.
void planckianXy(double T, double& x, double& y) {
    // i = 1000 / T, so the published coefficients of 10^9 / T^3, 10^6 / T^2, 10^3 / T apply as they
    // are.
    const double i = 1e3 / T, i2 = i * i, i3 = i2 * i;
    x = T <= 4000 ? -0.2661239 * i3 - 0.2343589 * i2 + 0.8776956 * i + 0.179910
                  : -3.0258469 * i3 + 2.1070379 * i2 + 0.2226347 * i + 0.240390;
    const double x2 = x * x, x3 = x2 * x;
    y = T <= 2222   ? -1.1063814 * x3 - 1.34811020 * x2 + 2.18555832 * x - 0.20219683
        : T <= 4000 ? -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867
                    : 3.0817580 * x3 - 5.87338670 * x2 + 3.75112997 * x - 0.37001483;
}

// The CIE daylight locus (CIE 15): x as a cubic in 1/T (two ranges, 4000-7000 and 7000-25000 K),
// y as a quadratic in x.
void daylightXy(double T, double& x, double& y) {
    const double i = 1e3 / T, i2 = i * i, i3 = i2 * i;  // as in planckianXy
    x = T <= 7000 ? -4.6070 * i3 + 2.9678 * i2 + 0.09911 * i + 0.244063
                  : -2.0064 * i3 + 1.9018 * i2 + 0.24748 * i + 0.237040;
    y = -3.000 * x * x + 2.870 * x - 0.275;
}

// Squared distance from p to the segment a-b.
double segmentDistance2(const std::array<double, 2>& p, const std::array<double, 2>& a,
                        const std::array<double, 2>& b) {
    const double ex = b[0] - a[0], ey = b[1] - a[1], len2 = ex * ex + ey * ey;
    const double f =
        len2 > 0 ? std::clamp(((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / len2, 0.0, 1.0) : 0.0;
    const double dx = p[0] - (a[0] + f * ex), dy = p[1] - (a[1] + f * ey);
    return dx * dx + dy * dy;
}

}  // namespace

double IlluminantPrior::penalty(double u, double v) const {
    if (!active()) return 0.0;
    const std::array<double, 2> p = {u, v};
    double best = segmentDistance2(p, locus.front(), locus.front());
    for (size_t k = 1; k < locus.size(); ++k)
        best = std::min(best, segmentDistance2(p, locus[k - 1], locus[k]));
    return weight * best;
}

void IlluminantPrior::validate() const {
    if (!std::isfinite(weight) || weight < 0)
        throw InputError("illuminant prior: the weight must be finite and >= 0");
    for (const auto& p : locus)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
            throw InputError("illuminant prior: a locus point is not finite");
}

std::vector<double> blackbodyTemperatures(double warmest, double coolest, int count) {
    if (!(warmest > 0 && coolest > warmest) || count < 2)
        throw InputError(
            "blackbody temperatures: need 0 < warmest < coolest and at least 2 of them");
    std::vector<double> t(static_cast<size_t>(count));
    const double m0 = 1e6 / coolest, m1 = 1e6 / warmest;
    for (int k = 0; k < count; ++k)
        t[size_t(k)] = 1e6 / (m0 + (m1 - m0) * double(k) / double(count - 1));
    return t;
}

IlluminantPrior priorThroughWhites(const std::vector<Rgb>& whites, double weight) {
    IlluminantPrior p;
    p.weight = weight;
    for (const Rgb& w : whites)
        if (std::isfinite(w.r) && std::isfinite(w.g) && std::isfinite(w.b) && w.r > 0 && w.g > 0 &&
            w.b > 0)
            p.locus.push_back({std::log(w.r / w.g), std::log(w.b / w.g)});
    p.validate();
    return p;
}

IlluminantPrior lightLocusRec709(double weight) {
    std::vector<Rgb> whites;
    const std::vector<double> temperatures = blackbodyTemperatures();  // coolest first
    for (double T : temperatures) {
        double x, y;
        if (T >= 4000)
            daylightXy(T, x, y);
        else
            planckianXy(T, x, y);
        whites.push_back(xyzToLinearRgb(xyzFromChromaticity(x, y)));
    }
    return priorThroughWhites(whites, weight);
}

IlluminantPrior blackbodyLocusForCamera(const SpectralSet& camera, double weight) {
    SpectralSet white;
    white.start = 380, white.step = 5, white.count = 81;
    white.spectra.push_back(std::vector<double>(81, 1.0));
    const SpectralSet bb = blackbodySpectra(blackbodyTemperatures());
    std::vector<Rgb> whites;
    for (size_t i = 0; i < bb.spectra.size(); ++i)
        whites.push_back(renderReflectance(white, 0, bb, i, camera));
    return priorThroughWhites(whites, weight);
}

SpectralSet blackbodySpectra(const std::vector<double>& kelvins, double start, double step,
                             int count) {
    if (!(step > 0) || count < 1 || !(start > 0))
        throw InputError("blackbody spectra: bad sampling");
    constexpr double c2 = 1.438776877e-2;  // second radiation constant, m K
    auto planck = [&](double nm, double T) {
        const double l = nm * 1e-9;
        return 1.0 / (std::pow(l, 5.0) * std::expm1(c2 / (l * T)));
    };
    SpectralSet s;
    s.start = start, s.step = step, s.count = count;
    for (double T : kelvins) {
        if (!(T > 0 && std::isfinite(T)))
            throw InputError("blackbody spectra: a temperature must be positive");
        const double at560 = planck(560, T);
        std::vector<double> v(static_cast<size_t>(count));
        for (int k = 0; k < count; ++k) v[size_t(k)] = planck(start + step * k, T) / at560;
        s.spectra.push_back(std::move(v));
        s.labels.push_back("blackbody " + std::to_string(int(std::lround(T))) + " K");
    }
    return s;
}

}  // namespace appear
