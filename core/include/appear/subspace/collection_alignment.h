#pragma once

#include <string>
#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/alignment_graph.h>
#include <appear/subspace/flow.h>
#include <appear/subspace/pairwise_alignment.h>
#include <appear/util/progress.h>

namespace appear {

// Alignment of a whole class to one reference (thesis §6.2.1): the min-pooled distances of all
// pairs (at a small size, distanceSize², with s = poolingFraction of it, at least 1 pixel),
// the alignment graph, one pairwise alignment per edge of the shortest-path tree, and per image
// the concatenation of the edges' flows along its path (flows composed, images warped once).
// Images whose backward-warped version stays unlike the reference (SSIM below minSsim, on the
// sRGB-encoded canvases) are reported and not kept.
struct CollectionParams {
    PairwiseParams pair;
    int distanceSize = 64;
    double poolingFraction = 0.01;  // s (thesis)
    double epsilon = 0.1;           // ε (thesis)
    double minSsim = 0.3;
    bool indirect = true;  // false: align every image directly to the reference
    void validate() const;
    std::string toString() const;  // "key=value ...", the pairwise settings first
    // The settings toString wrote; keys it does not name keep their defaults. Throws InputError
    // for an unknown key or a value that does not parse or validate.
    static CollectionParams fromString(const std::string& text);
};

struct CollectionAlignment {
    AlignmentGraph graph;
    // backward[i]: on the reference's grid, into image i (warpByFlow(image i, backward[i]) is
    // image i in the reference's shape). forward[i]: on image i's grid, into the reference (the
    // reference in image i's shape). Identity for the reference itself.
    std::vector<Flow> backward, forward;
    std::vector<double> ssim;  // reference against backward-warped image
    std::vector<bool> kept;
    int edgesAligned = 0;  // pairwise alignments run
};

// The graph's distance works on small versions of the canvases: distanceSize on the longer side,
// pooled over s = poolingFraction of it (at least 1 pixel).
Image distanceImage(const Image& lab, const CollectionParams& params, int nthreads = 0);
int poolingPixels(const CollectionParams& params);

// labs: the class's working canvases in CIELAB (canvasLab), all of one size. Throws InputError
// for no images or sizes that differ.
CollectionAlignment alignCollection(const std::vector<Image>& labs, const CollectionParams& params,
                                    int nthreads = 0, const ProgressCallback& progress = {});

}  // namespace appear
