#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <appear/balance/illuminant_prior.h>
#include <appear/color/shaper.h>
#include <appear/color/types.h>
#include <appear/image/image.h>
#include <appear/manifold/manifold.h>

namespace appear {

// White balance by the on-manifold assumption (thesis §7.4.2): the illuminant L is the one for
// which the class's pixels a_i, divided by L, lie closest to the class's colour manifold f:
//   L* = argmin_L  sum_i min(d(a_i / L)^2, cap^2),   d(c) = CIEDE2000 from c to f x 50 / max(L*(c),
//   10).
// d is relative to the colour's lightness (equal to the CIEDE2000 at L* = 50): with plain
// distances, dividing by a brighter illuminant darkens every pixel toward black, where a class's
// shading lines meet, and the intensity search ran off there (skin on spectral ground truth,
// 40 scenes: median 3.84 degrees with plain distances, 2.35 with relative ones, 2.44 without an
// intensity search). d is tabulated once per manifold over the HDR-shaper-encoded cube (trilinear),
// the search is exhaustive over a grid of illuminant chromaticities (log r/g, log b/g) and
// intensities, then refined by a compass search from the best few. The cap keeps a few wrong pixels
// (speculars, a loose mask) from dominating; the thesis's plain sum of squares is cap = infinity.
struct OnManifoldParams {
    int tableSize = 33;           // distance table nodes per axis (the distance is smooth)
    int samples = 4000;           // class pixels used (seeded subsample; all if fewer)
    int coarseSamples = 1000;     // of them, for the exhaustive grid
    double chromaRange = 1.5;     // |log(r/g)|, |log(b/g)| searched (e^1.5 = 4.5x casts)
    double chromaStep = 0.1;      // coarse grid step
    double intensityStops = 1.0;  // intensities 2^[-stops, stops] (0: chromaticity only)
    int intensitySteps = 5;
    double cap = 20.0;   // CIEDE2000 cap of a pixel's distance
    double clip = 0.98;  // saturated pixels (any channel >= clip) are left out
    double dark = 1e-3;  // and black ones (all channels <= dark)
    // Class pixels within this of grey (|log r/g| and |log b/g|, 0.02 = 2%) carry no colour
    // evidence: when 95% of them are, the estimate falls back instead of pulling grey onto the
    // class's colours (a greyscale photograph of a fruit came out orange).
    double achromatic = 0.02;
    uint64_t seed = 1;
    void validate() const;  // throws InputError naming the parameter
};

struct OnManifoldEstimate {
    Rgb illuminant{1, 1, 1};  // unit Rec.709 luminance direction times the found intensity
    double cost = 0;  // mean capped squared distance at the optimum, plus the prior's penalty
    // How much better the optimum is than the best illuminant more than 5 degrees away from it:
    // 1 - cost / cost_far, in [0, 1]; 0 = the data cannot tell them apart.
    double confidence = 0;
    int64_t usedPixels = 0;
    bool fallback = false;  // no usable class pixel: nothing estimated (illuminant white)
    std::string reason;     // why, when fallback
};

// One class: its manifold's distance table, built once and reused for many images.
class OnManifoldClass {
  public:
    OnManifoldClass(const Manifold& manifold, const OnManifoldParams& params = {},
                    int nthreads = 0);
    ~OnManifoldClass();
    OnManifoldClass(OnManifoldClass&&) noexcept;
    const OnManifoldParams& params() const;
    // The tabulated distance (CIEDE2000) of a scene-linear colour to the manifold.
    float distance(const float rgb[3]) const;

  private:
    struct Table;
    std::unique_ptr<Table> m_table;
};

// Pixels of one class in one image (mask: one byte per pixel, non-zero = the class; empty =
// the whole image).
struct ClassPixels {
    const OnManifoldClass* manifold = nullptr;
    std::vector<uint8_t> mask;
};

// The illuminant explaining all given classes at once (their costs add, weighted by their
// pixel counts), with the prior's penalty added to every candidate's cost (none by default: the
// thesis's search). Falls back (fallback = true, white) when no class has a usable pixel.
OnManifoldEstimate estimateOnManifold(ConstImageView linear,
                                      const std::vector<ClassPixels>& classes, int nthreads = 0,
                                      const IlluminantPrior& prior = {});

}  // namespace appear
