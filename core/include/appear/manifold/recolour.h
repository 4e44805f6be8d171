#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <appear/image/image.h>
#include <appear/manifold/chroma_coords.h>

namespace appear {

// Recolouring in a manifold's coordinates (thesis §7.4.2: suggestions, Fig. 7.32; stylization,
// Fig. 7.33). Each pixel is split into CIELAB lightness, the position t of its relative chroma's
// nearest manifold point, and the residual in the local frame there (ChromaCoordinates). Moving
// t and keeping lightness and residual recolours a region with a class colour while its shading
// and texture survive exactly: a shift of 0 gives the image back. Lightness stays the image's
// own (the manifold gives hue and chroma); shifted positions are clamped to the manifold [0, 1],
// so recoloured pixels stay on (or as near as the residual says) plausible class colours.

struct ChromaLayers {
    int width = 0, height = 0;
    std::vector<float> L, t1, t2, r0, r1;  // per pixel; t2 all 0 for a curve
};

// Parallel over rows; non-finite pixels become black.
ChromaLayers analyseChroma(ConstImageView linear, const ChromaCoordinates& coords, int nthreads = 0);

// Linear RGB with each pixel's t1 moved by shift[i] (one value per pixel; empty = no shift).
Image recolour(const ChromaLayers& layers, const ChromaCoordinates& coords, std::span<const float> shift, int nthreads = 0);

// The weighted median of t1 over pixels with weight >= 0.5 (all when `weight` is empty or
// selects none): where a region sits on the manifold.
double medianPosition(const ChromaLayers& layers, std::span<const float> weight = {});

// N equally spaced manifold positions, (k + 0.5) / N: a gallery's targets.
std::vector<double> galleryPositions(int n);

// Per-pixel shifts that move a region (weight per pixel in [0, 1], soft edges blend) from its
// median position to `target`.
std::vector<float> regionShift(const ChromaLayers& layers, std::span<const float> weight, double target);

// Segments for stylization: connected components of pixels whose positions fall into the same
// of `bins` quantile bins of t1 (within `mask`, one byte per pixel, empty = all). Components
// smaller than minFraction of the masked pixels are grouped by bin, so that speckle follows its
// colour family. Labels -1 outside the mask.
struct Segments {
    std::vector<int32_t> labels;
    int32_t count = 0;
};
Segments segmentByPosition(const ChromaLayers& layers, std::span<const uint8_t> mask, int bins = 4, double minFraction = 0.01);

// Stylization (hue permutation that stays on the manifold): each segment gets a new position drawn
// uniformly in [0, 1] from `seed`, and its pixels the shift from the segment's median position to
// it. Labels < 0 are not moved. Same seed, same result.
std::vector<float> stylizeShifts(const ChromaLayers& layers, std::span<const int32_t> labels, int32_t count, uint64_t seed);

}  // namespace appear
