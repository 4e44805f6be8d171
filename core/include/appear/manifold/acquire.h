#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <appear/image/bilateral.h>
#include <appear/image/grab_cut.h>
#include <appear/image/image.h>
#include <appear/manifold/histogram.h>

namespace appear {

// Background removal for weakly supervised images. First the thesis's (§7.2.1): bilateral blur,
// neighbours connected when their CIEDE2000 difference is below a threshold, and every
// component touching the image border is background. On a plain studio backdrop that is the
// answer; on a textured one (a room, foliage) it keeps much of the backdrop and can lose a
// textured object, so a GrabCut (core/image/grab_cut.h) in CIELAB follows by default: a frame
// along the border is certainly background, the rest is revised by colour models and a
// contrast-sensitive cut. tests/bench/background_iou_bench.sh measures both against true masks
// (held-out composites: median IoU 0.27 for the flood fill alone, 0.91 with the cut; the
// defaults below were chosen on the other half, docs/manifolds.md).
enum class BackgroundStart {
    // A plain backdrop (one flood-fill component along 75% of the border, an object left
    // inside) is certain background; any other image starts as Frame.
    Auto,
    Frame,  // GrabCut's box: a frame along the border certain background, the inside probably
            // object
};

struct BackgroundParams {
    // The image is analysed at most this many pixels on its long side (the mask is scaled back
    // by nearest neighbour): the decision is about regions, not pixels, and this keeps a
    // 1 MPixel image to a few tens of milliseconds (tests/bench/acquire_bench.sh).
    int workingSize = 128;
    double sigmaSpatial = 2.0;  // bilateral, pixels at the working size
    double sigmaRange = 0.1;    // bilateral, linear RGB units
    double threshold = 2.0;     // CIEDE2000 between neighbours to connect them (the thesis gives
                                // none; docs/manifolds.md shows the fraction removed per sample)
    int refineRounds = 5;  // GrabCut rounds after the flood fill; 0 = the thesis's method alone
    double frame = 0.04;   // share of each side that is certainly background
    BackgroundStart start = BackgroundStart::Auto;
    // Its rounds are refineRounds. Gamma 100 rather than the paper's 50: at a 128 px working
    // size a region's boundary is short against its area, and 100 kept the cut from breaking a
    // textured backdrop into islands (the tuning half of the bench: mean IoU 0.65 against 0.58).
    GrabCutParams grabCut{.smoothness = 100};

    void validate() const;
    std::string toString() const;
};

// 1 = object (kept), 0 = background, per pixel of `linearRgb` (y * width + x).
std::vector<uint8_t> removeBackground(ConstImageView linearRgb, const BackgroundParams& params = {},
                                      int nthreads = 0);

// Straight alpha as the mask of a strongly supervised image: alpha >= 0.5 is kept.
std::vector<uint8_t> alphaMask(ConstImageView rgba);

struct ImageSamples {
    int64_t pixels = 0;     // in the image
    int64_t kept = 0;       // after the mask
    int64_t nonFinite = 0;  // NaN/Inf pixels, never sampled
    int64_t drawn = 0;      // samples added to the histogram
    double removedFraction() const {
        return pixels > 0 ? 1.0 - double(kept) / double(pixels) : 0.0;
    }
};

// Adds `samples` colour samples of one image to the histogram (thesis §7.2.1: k random samples
// over the collection, so each image is given k / images): drawn uniformly with replacement
// among the kept, finite pixels, with a generator seeded by (seed, imageIndex) so a shard of a
// collection draws exactly what the whole run would. An image with fewer kept pixels than its
// share contributes each pixel once, weighted share / kept, so every image weighs the same.
// `mask` may be empty (keep all). Pixels are linear Rec.709 RGB.
ImageSamples addImageSamples(Histogram3& histogram, ConstImageView linearRgb,
                             const std::vector<uint8_t>& mask, int64_t samples, uint64_t seed,
                             uint64_t imageIndex);

// Adds a list of colours (linear Rec.709) with weights >= 0 to the histogram as one input of
// the collection: the weights are scaled so that the list weighs `share`, like one image.
// Non-finite colours are skipped and counted.
ImageSamples addColourSamples(Histogram3& histogram, const std::vector<Rgb>& linear,
                              const std::vector<double>& weights, int64_t share);

}  // namespace appear
