#include <appear/color/spectral.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include <appear/color/adaptation.h>
#include <appear/color/xyz.h>
#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

double spectralValue(const SpectralSet& s, size_t i, double nm) {
    if (s.count < 1 || i >= s.spectra.size()) return 0;
    const double x = (nm - s.start) / s.step;
    if (x < 0 || x > double(s.count - 1)) return 0;
    const int k = std::min(s.count - 2, int(x));
    if (s.count == 1) return s.spectra[i][0];
    const double f = x - k;
    return (1 - f) * s.spectra[i][size_t(k)] + f * s.spectra[i][size_t(k + 1)];
}

namespace {

double lastNm(const SpectralSet& s) {
    return s.start + s.step * (s.count - 1);
}

}  // namespace

Rgb renderReflectance(const SpectralSet& r, size_t index, const SpectralSet& e, size_t ei,
                      const SpectralSet& sens) {
    APPEAR_CHECK_LT(index, r.spectra.size());
    APPEAR_CHECK_LT(ei, e.spectra.size());
    if (sens.spectra.size() != 3) throw InputError("spectral: need three sensitivity curves");
    const double lo = std::ceil(std::max({r.start, e.start, sens.start}));
    const double hi = std::floor(std::min({lastNm(r), lastNm(e), lastNm(sens)}));
    if (!(hi > lo))
        throw InputError(
            "spectral: reflectance, illuminant and sensitivities do not overlap in wavelength");
    double c[3] = {0, 0, 0}, white = 0;
    for (double nm = lo; nm <= hi; nm += 1.0) {
        const double en = spectralValue(e, ei, nm);
        const double rn = spectralValue(r, index, nm);
        for (size_t k = 0; k < 3; ++k) c[k] += rn * en * spectralValue(sens, k, nm);
        white += en * spectralValue(sens, 1, nm);
    }
    if (!(white > 0) || !std::isfinite(white))
        throw InputError("spectral: the illuminant gives no signal in the second channel");
    return {c[0] / white, c[1] / white, c[2] / white};
}

Rgb reflectanceToLinearRgb(const SpectralSet& r, size_t index, const SpectralSet& e, size_t ei,
                           const SpectralSet& cmfs) {
    const Rgb xyz = renderReflectance(r, index, e, ei, cmfs);
    // The illuminant's own white, for the adaptation.
    SpectralSet perfect;
    perfect.start = std::min({r.start, e.start, cmfs.start});
    perfect.step = 1;
    perfect.count = int(std::max({lastNm(r), lastNm(e), lastNm(cmfs)}) - perfect.start) + 1;
    perfect.spectra = {std::vector<double>(size_t(perfect.count), 1.0)};
    const Rgb w = renderReflectance(perfect, 0, e, ei, cmfs);
    const Xyz adapted =
        adapt({xyz.r, xyz.g, xyz.b}, AdaptationMethod::Bradford, {w.r, w.g, w.b}, whiteD65());
    return xyzToLinearRgb(adapted);
}

SpectralSet spectraLabelled(const SpectralSet& all, const std::string& needle) {
    auto lower = [](std::string t) {
        std::transform(t.begin(), t.end(), t.begin(),
                       [](unsigned char c) { return char(std::tolower(c)); });
        return t;
    };
    const std::string n = lower(needle);
    SpectralSet out;
    out.start = all.start, out.step = all.step, out.count = all.count;
    for (size_t i = 0; i < all.spectra.size(); ++i)
        if (i < all.labels.size() && lower(all.labels[i]).find(n) != std::string::npos)
            out.spectra.push_back(all.spectra[i]), out.labels.push_back(all.labels[i]);
    return out;
}

std::vector<Rgb> renderReflectances(const SpectralSet& reflectances, const SpectralSet& illuminant,
                                    size_t illuminantIndex, const SpectralSet& sensitivities,
                                    bool cieObserver) {
    if (illuminantIndex >= illuminant.spectra.size())
        throw InputError("the illuminant file has " + std::to_string(illuminant.spectra.size()) +
                         " spectra, column " + std::to_string(illuminantIndex) + " asked");
    std::vector<Rgb> out;
    out.reserve(reflectances.spectra.size());
    for (size_t i = 0; i < reflectances.spectra.size(); ++i)
        out.push_back(cieObserver ? reflectanceToLinearRgb(reflectances, i, illuminant,
                                                           illuminantIndex, sensitivities)
                                  : renderReflectance(reflectances, i, illuminant, illuminantIndex,
                                                      sensitivities));
    return out;
}

}  // namespace appear
