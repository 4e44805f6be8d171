#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <appear/color/types.h>
#include <appear/image/image.h>

namespace appear {

// The classic illuminant estimators of the colour-constancy literature, as baselines for the
// on-manifold assumption (thesis §7.4.2). Each returns the illuminant's RGB direction in the
// image's linear RGB, normalised to unit Rec.709 luminance (so dividing by it keeps grey's
// brightness), from the pixels a mask selects (all when the mask is empty).
enum class BaselineMethod {
    GreyWorld,         // mean of the pixels (Buchsbaum 1980)
    WhitePatch,        // per-channel maximum (max-RGB, Land's retinex)
    RobustWhitePatch,  // per-channel percentile (default 99%), robust to a few bright outliers
    ShadesOfGrey,      // Minkowski p-norm of the pixels, p = 6 (Finlayson & Trezzi 2004)
    GreyEdge1,         // p-norm of the first derivatives' magnitude (van de Weijer et al. 2007)
    GreyEdge2,         // ... of the second derivatives' (Hessian) magnitude
};
const char* toString(BaselineMethod m);
// "grey-world" | "white-patch" | "robust-white-patch" | "shades-of-grey" | "grey-edge-1" |
// "grey-edge-2"; throws InputError naming the valid ones.
BaselineMethod parseBaselineMethod(const std::string& text);

struct BaselineParams {
    double percentile = 0.99;  // RobustWhitePatch
    double minkowski = 6.0;    // ShadesOfGrey and the grey edges' p
    double edgeSigma = 2.0;    // Gaussian pre-smoothing of the grey edges, pixels
    // Pixels with any channel at or above `clip` (saturated) or all channels at or below `dark`
    // carry no information about the illuminant and are left out, as the literature does.
    double clip = 0.98;
    double dark = 1e-4;
    void validate() const;  // throws InputError naming the parameter
};

// Whether a pixel says anything about the illuminant: finite, no channel at or above `clip`
// (saturated), not all channels at or below `dark`.
bool usableForIlluminant(const float* rgb, double clip, double dark);

// Why an estimate could not use the image as given; the caller decides what to do.
struct IlluminantEstimate {
    Rgb illuminant{1, 1, 1};  // unit luminance; white when nothing was usable
    int64_t usedPixels = 0;
    bool fallback = false;  // true when no usable pixel (or edge) was found: white returned
};

// `mask`: empty, or one byte per pixel (non-zero = use), row-major, size width * height.
IlluminantEstimate estimateBaseline(ConstImageView linear, const std::vector<uint8_t>& mask,
                                    BaselineMethod method, const BaselineParams& params = {},
                                    int nthreads = 0);

// Normalises an illuminant to unit Rec.709 luminance; non-positive or non-finite channels are
// raised to a floor of 1e-6 of the largest (a zero channel would divide by zero when correcting).
Rgb normaliseIlluminant(const Rgb& l);

// The von Kries gains that undo an illuminant: 1 / normaliseIlluminant(l) per channel (finite for
// every input). What correctIlluminant multiplies by, and what a host's matrix or multiply holds.
Rgb correctionGains(const Rgb& illuminant);

// Von Kries correction: every pixel's RGB divided by the (normalised) illuminant, in place;
// alpha and further channels untouched.
void correctIlluminant(ImageView linear, const Rgb& illuminant, int nthreads = 0);

}  // namespace appear
