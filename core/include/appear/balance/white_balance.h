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
    // true: on-manifold from the classes, `baseline` where none has a usable pixel; false: the
    // `baseline` method alone (the classes are ignored).
    bool onManifold = true;
    BaselineMethod baseline = BaselineMethod::GreyWorld;
    IlluminantPrior prior;  // on-manifold only; none by default (the thesis's search)
};

struct WhiteBalanceResult {
    Rgb illuminant{1, 1, 1};  // normalised to unit luminance (normaliseIlluminant)
    std::string method;       // "on-manifold" or the baseline's name, whichever answered
    // Set when the first choice could not answer: why the baseline took over, or why the image
    // was left as it is (the baseline had no usable pixel either).
    std::string fallbackReason;
    int64_t classPixels = 0;          // on-manifold: the class pixels used
    double confidence = 0, cost = 0;  // on-manifold: see OnManifoldEstimate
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
