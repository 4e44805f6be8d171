#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/collection_alignment.h>
#include <appear/subspace/flow.h>

namespace appear {

// Collections with known correspondences, made from one real photograph (issue 6, point 8):
// image k is the base canvas pulled through a smooth deformation D_k and recoloured in CIELAB
// (chroma turned by θ_k, lightness scaled by s_k around 50). The images form a one-parameter
// family: D_k = u_k A + J_k and θ_k = u_k Θ, with u_k evenly spaced in [-1/2, 1/2], A and J_k
// smooth random fields (A of at most `deformation`, J_k of at most `jitter`, fractions of the
// canvas), so neighbours in the family are alike and its ends differ a lot: the situation the
// alignment graph is for.
struct SyntheticCollectionParams {
    int images = 12;
    double deformation = 0.12;  // of the canvas size, end to end of the family
    double jitter = 0.015;
    double hueTurn = 1.5;         // Θ, radians end to end
    double lightnessScale = 0.3;  // s_k = 1 + u_k × this
    uint32_t seed = 1;
    void validate() const;
};

struct SyntheticCollection {
    std::vector<Image> labs;                   // the images' canvases in CIELAB
    std::vector<Flow> deformation;             // D_k: on image k's grid, into the base canvas
    std::vector<std::vector<uint8_t>> object;  // image k's object pixels (alpha > 0.5)
};

// base: a working canvas (toCanvas, 4 channels). Deterministic for a seed.
SyntheticCollection makeSyntheticCollection(ConstImageView baseCanvas,
                                            const SyntheticCollectionParams& params,
                                            int nthreads = 0);

// Member k as an opaque RGBA canvas (linear RGB, unclamped), whose canvasLab gives back its
// CIELAB: what a subspace, a training set or a query of the family is made of.
Image memberCanvas(const SyntheticCollection& collection, int k, int nthreads = 0);

// The true flow from grid i into image j: x + D_i(x) = y + D_j(y), solved for y through the
// inverse of D_j (invertFlow: a contraction while D_j's gradient stays below 1, as the smooth
// fields here do).
Flow trueFlow(const Flow& deformationFrom, const Flow& deformationTo, int nthreads = 0);

// End-point errors of a collection alignment against the truth, over the reference's object
// pixels: per image (the reference itself is left out), their mean and median, and the success
// rate (images whose mean end-point error is below successPixels).
struct AlignmentScore {
    std::vector<double> endPointError;  // per image; NaN for the reference
    double mean = 0, median = 0, successRate = 0;
};
AlignmentScore scoreAlignment(const CollectionAlignment& alignment,
                              const SyntheticCollection& truth, double successPixels,
                              int nthreads = 0);

}  // namespace appear
