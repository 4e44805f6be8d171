#pragma once

#include <vector>

#include <appear/image/image.h>
#include <appear/manifold/manifold.h>

namespace appear {

struct PaletteEntry {
    double t[2] = {0, 0};
    Rgb linear;  // linear Rec.709
    Lab lab;
};

// n colours equally spaced in perceptual arc length (CIEDE2000 summed along f) on a curve, from
// end to end (thesis Fig. 7.31). For a patch: an n x n grid, equally spaced along t1 on the
// middle row and along t2 on the middle column, row-major. n in [1, 256].
std::vector<PaletteEntry> equalArcLengthPalette(const Manifold& manifold, int n);

// The t at which a curve's arc length reaches each fraction in `fractions` (sorted, [0, 1]),
// along row t2 (or column t1 when alongT2).
std::vector<double> arcLengthParameters(const Manifold& manifold,
                                        const std::vector<double>& fractions, double fixed = 0.5,
                                        bool alongT2 = false);

// The manifold as a picture in linear RGB: a curve as a width x height strip (t along x), a
// patch as a width x height image (t1 along x, t2 upward).
Image renderManifold(const Manifold& manifold, int width, int height);

}  // namespace appear
