#pragma once

#include <cstddef>
#include <string>

#include <appear/color/delta_e_image.h>
#include <appear/color/types.h>
#include <appear/image/image.h>

namespace appear {

// How two images are compared as a user sees them (appear diff): CIEDE2000 per pixel and its
// statistics, PSNR and SSIM on display-encoded values, under a stated policy for alpha.

// What alpha does to a comparison. Two cut-outs that look the same composited can store any
// colour under a fully transparent pixel, so comparing stored colours there reports differences
// nobody sees.
enum class AlphaPolicy {
    Covered,    // only pixels where either image has alpha > 0, composited over the background
    Composite,  // every pixel, composited over the background
    Ignore,     // the colour channels as stored, alpha unread
};
const char* toString(AlphaPolicy policy);
// "covered", "composite" or "ignore"; throws InputError naming `what` for anything else.
AlphaPolicy parseAlphaPolicy(const std::string& name, const std::string& what);

struct ComparisonParams {
    AlphaPolicy alpha = AlphaPolicy::Covered;
    Rgb background{0, 0, 0};  // linear Rec.709, what the images are composited over
    int nthreads = 0;
};

struct ImageComparison {
    Image deltaE;  // one channel, CIEDE2000 per pixel; 0 where not compared
    DeltaEStats stats;
    double psnrDb = 0;  // +infinity when the compared pixels are identical
    double ssim = 1;
    AlphaPolicy alpha = AlphaPolicy::Ignore;  // as applied: Ignore when neither image has alpha
    size_t comparedPixels = 0, pixels = 0;
};

// a, b: linear RGB or RGBA (straight alpha, clamped to [0, 1] where it is read) of the same
// size; an image without alpha is opaque. Throws InputError for other channel counts or sizes.
// With no pixel compared (both fully transparent under Covered) the images are identical.
ImageComparison compareImages(ConstImageView a, ConstImageView b,
                              const ComparisonParams& params = {});

}  // namespace appear
