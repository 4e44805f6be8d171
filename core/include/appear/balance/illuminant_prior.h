#pragma once

#include <array>
#include <vector>

#include <appear/color/spectral.h>
#include <appear/color/types.h>

namespace appear {

// A prior on the illuminant for the on-manifold search: the chromaticities real lights take in
// the image's RGB, as a polyline in (log r/g, log b/g), the coordinates the search runs in. The
// blackbody (Planckian) locus is the usual choice: daylight and incandescent light lie on or near
// it, and most lamps within a few hundredths of it. The search adds
//   weight x (distance from the polyline)^2
// to each candidate's cost (a mean capped squared CIEDE2000), so an illuminant far from every
// plausible light has to fit the class clearly better to win. It cannot tell warm from cool
// light along the locus; only casts across it (green, magenta) are held back. The thesis's
// search has no prior (weight 0, the default of OnManifoldParams).
struct IlluminantPrior {
    // The weight the evaluations and `appear wb` (--prior locus) use. Chosen on Vrhel's leaves
    // (40 scenes; median 5.72 degrees without a prior, 5.56 / 5.45 / 5.37 at 3000 / 1000 / 300,
    // then rising again below), not on the skin the issue is judged on (docs/balance.md).
    static constexpr double kDefaultWeight = 300;
    std::vector<std::array<double, 2>> locus;  // (log r/g, log b/g), in order along the locus
    double weight = 0;                         // cost per squared log-chromaticity unit
    bool active() const { return weight > 0 && locus.size() >= 1; }
    // weight x squared distance from (u, v) to the polyline; 0 when inactive.
    double penalty(double u, double v) const;
    void validate() const;  // throws InputError: a non-finite or negative weight, non-finite points
};

// Blackbody temperatures spaced evenly in reciprocal temperature (mired) from `coolest` down to
// `warmest` kelvin: even steps in mired are roughly even steps in chromaticity.
std::vector<double> blackbodyTemperatures(double warmest = 1667, double coolest = 25000,
                                          int count = 64);

// The locus of common light sources in linear Rec.709 relative to D65 (white (1, 1, 1)), for
// sRGB and scene-linear Rec.709 images: the Planckian locus from 1667 to 4000 K (Kim et al.'s
// 2002 cubic approximation in CIE 1931 x, y), then the CIE daylight locus from 4000 to 25000 K,
// on which D65 itself lies (so a neutral image pays no penalty).
IlluminantPrior lightLocusRec709(double weight);

// A polyline through given illuminant whites, e.g. a camera's RGB of blackbodySpectra() as
// CameraRenderer sees them. Whites with a non-positive or non-finite channel are skipped.
IlluminantPrior priorThroughWhites(const std::vector<Rgb>& whites, double weight);

// The blackbody locus as a camera sees it: the RGB of a perfect white reflector under
// blackbodySpectra(blackbodyTemperatures()) through the camera's sensitivities (renderReflectance,
// G = 1), the same normalisation as CameraRenderer's illuminant whites.
IlluminantPrior blackbodyLocusForCamera(const SpectralSet& camera, double weight);

// Planck's law at each temperature, sampled at start, start + step, ... nm (count values),
// scaled to 1 at 560 nm. One spectrum per temperature, labelled "blackbody <T> K".
SpectralSet blackbodySpectra(const std::vector<double>& kelvins, double start = 380,
                             double step = 5, int count = 81);

}  // namespace appear
