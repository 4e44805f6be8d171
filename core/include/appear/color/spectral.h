#pragma once

#include <string>
#include <vector>

#include <appear/color/types.h>

namespace appear {

// Spectra sampled at start, start + step, ... nm (the psychtoolbox "S" convention: start, step,
// count). A set holds `count` values per spectrum, one spectrum per column.
struct SpectralSet {
    double start = 380, step = 5;
    int count = 0;
    std::vector<std::vector<double>> spectra;  // each of size count
    std::vector<std::string> labels;           // per spectrum, may be empty
};

// The spectra whose label contains `needle`, case-insensitively (e.g. "skin" of Vrhel's set).
SpectralSet spectraLabelled(const SpectralSet& all, const std::string& needle);

// Value of spectrum i at wavelength nm by linear interpolation; 0 outside the sampled range.
double spectralValue(const SpectralSet& set, size_t i, double nm);

// Colour of a reflectance under an illuminant seen by three sensitivity curves (an observer's
// colour matching functions, or a camera's), summed over 1 nm steps where all three overlap,
// normalised so that the perfect white reflector has a second channel of 1:
//   c_k = sum R(l) E(l) s_k(l) / sum E(l) s_2(l).
// Throws InputError if the spectra do not overlap or the illuminant gives no signal.
Rgb renderReflectance(const SpectralSet& reflectances, size_t index, const SpectralSet& illuminant,
                      size_t illuminantIndex, const SpectralSet& sensitivities);

// For a CIE observer: the reflectance as linear Rec.709 RGB, the illuminant's white adapted to
// D65 by Bradford (so the perfect reflector is D65 white, as a white-balanced camera sees it).
Rgb reflectanceToLinearRgb(const SpectralSet& reflectances, size_t index,
                           const SpectralSet& illuminant, size_t illuminantIndex,
                           const SpectralSet& cmfs);

// The spectra whose label matches `pattern` (an ECMAScript regular expression, any case, found
// anywhere in the label); all of them when the pattern is empty. Throws InputError naming a
// malformed pattern.
SpectralSet spectraMatching(const SpectralSet& all, const std::string& pattern);

// Every reflectance of the set under illuminant `illuminantIndex`: through CIE matching
// functions as linear Rec.709 (reflectanceToLinearRgb) when `cieObserver`, else as the camera
// with these sensitivities sees it (renderReflectance). Throws InputError when the illuminant
// set has no such spectrum.
std::vector<Rgb> renderReflectances(const SpectralSet& reflectances, const SpectralSet& illuminant,
                                    size_t illuminantIndex, const SpectralSet& sensitivities,
                                    bool cieObserver);

}  // namespace appear
