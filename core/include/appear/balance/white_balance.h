#pragma once

// White balance as a host runs it (thesis §7.4.2): the on-manifold estimate from the classes in
// the image, falling back to a classic method when no class pixel is usable (or the classic
// method alone), then the von Kries correction. The one call the command line, the OIIO filters
// and the report share, so they agree on which method answered and why.

#include <string>
#include <vector>

#include <appear/balance/baselines.h>
#include <appear/balance/illuminant_prior.h>
#include <appear/balance/on_manifold.h>
#include <appear/image/image.h>

namespace appear {

struct WhiteBalanceParams {
    // true: on-manifold from the classes, `baseline` where none has a usable pixel, where they
    // are achromatic, or where the estimate's confidence is below `minConfidence`; false: the
    // `baseline` method alone (the classes are ignored).
    bool onManifold = true;
    // White patch: the best baseline of every evaluation in docs/balance.md (spectral skin and
    // leaves, class photographs), where grey world fails on images one class fills.
    BaselineMethod baseline = BaselineMethod::WhitePatch;
    IlluminantPrior prior;  // on-manifold only; none by default (the thesis's search)
    // The confidence (OnManifoldEstimate) below which the baseline answers instead: calibrated on
    // the spectral ground truth's training reflectances (`appear wb evaluate`, skin, 200 scenes,
    // seed 1: the threshold that best separates estimates within 3 degrees from the others,
    // 0.330; calibrateConfidence). On the class photographs it takes the mean error from 25.7 to
    // 7.7 degrees (docs/balance.md). 0: always trust the class.
    static constexpr double kCalibratedMinConfidence = 0.33;
    double minConfidence = kCalibratedMinConfidence;
};

struct WhiteBalanceResult {
    Rgb illuminant{1, 1, 1};  // normalised to unit luminance (normaliseIlluminant)
    std::string method;       // "on-manifold" or the baseline's name, whichever answered
    // Set when the first choice could not answer: why the baseline took over, or why the image
    // was left as it is (the baseline had no usable pixel either).
    std::string fallbackReason;
    int64_t classPixels = 0;  // on-manifold: the class pixels used
    // on-manifold: see OnManifoldEstimate; also when a low confidence handed over to the baseline.
    double confidence = 0, cost = 0;
};

// The illuminant of a linear RGB(A) image. `classes` may be empty only when !onManifold.
// Throws InputError for on-manifold without classes.
WhiteBalanceResult estimateWhiteBalance(ConstImageView linear,
                                        const std::vector<ClassPixels>& classes,
                                        const WhiteBalanceParams& params, int nthreads = 0);

// estimateWhiteBalance, then the image divided by the illuminant, in place.
WhiteBalanceResult whiteBalance(ImageView linear, const std::vector<ClassPixels>& classes,
                                const WhiteBalanceParams& params, int nthreads = 0);

}  // namespace appear
