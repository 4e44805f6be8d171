#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <appear/image/image.h>
#include <appear/manifold/chroma_coords.h>

namespace appear {

// Recolouring in a manifold's coordinates (thesis §7.4.2: suggestions, Fig. 7.32; stylization,
// Fig. 7.33). Each pixel is split into CIELAB lightness, its chroma relative to lightness q, and
// the position t of q's nearest manifold point (ChromaCoordinates). A region (or segment) sits at
// a reference position, the median t of its pixels; moving it from there to t' maps its pixels'
// chroma by the similarity of the chroma plane that takes the manifold's colour at the reference
// to the one at t' (q' = q * c(t') / c(t_ref) as complex numbers: a hue rotation and a chroma
// scale about neutral). So the region's typical colour lands on the manifold at t', its texture
// keeps its relations (one similarity for the whole region), near-neutral highlights stay near
// neutral, and lightness is kept exactly (shading): no move gives the image back. Where the
// manifold's colour at the reference is itself near neutral (|c| < 1e-3) the chroma is moved by
// c(t') - c(t_ref) instead, and the scale is clamped to 8, so nothing divides by zero or blows up.
// Targets are clamped to the manifold's [0, 1]; a reference may lie beyond its ends (on the
// straight continuations of ChromaCoordinates), where a region's colours project.

struct ChromaLayers {
    int width = 0, height = 0;
    std::vector<float> L, t1, t2, qa, qb;  // per pixel; t2 all 0 for a curve; q relative chroma
};

// Parallel over rows; non-finite pixels become black.
ChromaLayers analyseChroma(ConstImageView linear, const ChromaCoordinates& coords,
                           int nthreads = 0);

// Per-pixel moves: from (the reference position) and to (the target). A pixel with from == to,
// or empty vectors, is not moved.
struct Moves {
    std::vector<float> from, to;
};

// Linear RGB with every pixel's chroma moved as `moves` says.
Image recolour(const ChromaLayers& layers, const ChromaCoordinates& coords, const Moves& moves,
               int nthreads = 0);

// The weighted median of t1 over pixels with weight >= 0.5 (all when `weight` is empty or
// selects none): where a region sits on the manifold.
double medianPosition(const ChromaLayers& layers, std::span<const float> weight = {});

// N equally spaced manifold positions, (k + 0.5) / N: a gallery's targets.
std::vector<double> galleryPositions(int n);

// Moves a region (weight per pixel in [0, 1]; soft edges move part of the way) from its median
// position to `target`.
Moves regionMoves(const ChromaLayers& layers, std::span<const float> weight, double target);

// Segments for stylization: connected components of pixels whose positions fall into the same
// of `bins` quantile bins of t1 (within `mask`, one byte per pixel, empty = all). Components
// smaller than minFraction of the masked pixels are grouped by bin, so that speckle follows its
// colour family. Labels -1 outside the mask.
struct Segments {
    std::vector<int32_t> labels;
    int32_t count = 0;
};
// Segments from a label image's values (one per pixel): each distinct non-zero finite value is a
// segment, numbered in scan order of first appearance; 0, NaN and pixels outside `mask` (one byte
// per pixel, empty = all) are -1.
Segments segmentsFromLabels(std::span<const float> values, std::span<const uint8_t> mask = {});

Segments segmentByPosition(const ChromaLayers& layers, std::span<const uint8_t> mask, int bins = 4,
                           double minFraction = 0.01);

// Stylization (hue permutation that stays on the manifold): each segment moves from its median
// position to a new one drawn uniformly in [0, 1] from `seed`. Labels < 0 are not moved. Same
// seed, same result.
Moves stylizeMoves(const ChromaLayers& layers, std::span<const int32_t> labels, int32_t count,
                   uint64_t seed);

// The pipelines, one call each for the hosts (the analysis is done once per image).
// Suggestions: a region (weights as regionMoves; empty = the whole image) at each target. The
// images are linear RGB, 3 channels (a host puts the input's alpha back).
struct Suggestions {
    std::vector<Image> images;  // one per target
    double regionPosition = 0;  // where the region sat: medianPosition
    int64_t regionPixels = 0;   // pixels of weight >= 0.5 (all of them without weights)
};
Suggestions suggestRecolourings(ConstImageView linear, const ChromaCoordinates& coords,
                                std::span<const float> weight, const std::vector<double>& targets,
                                int nthreads = 0);

// Stylization: the segments of a label image's values when given (segmentsFromLabels), else
// segmentByPosition into `bins`, both within `mask` (one byte per pixel, empty = all); one image
// per seed.
struct StylizeParams {
    std::vector<float> labelValues;
    std::vector<uint8_t> mask;
    int bins = 1;
    std::vector<uint64_t> seeds{1};
};
struct Stylized {
    std::vector<Image> images;  // one per seed, linear RGB, 3 channels
    int32_t segments = 0;
};
Stylized stylizeImage(ConstImageView linear, const ChromaCoordinates& coords,
                      const StylizeParams& params, int nthreads = 0);

}  // namespace appear
