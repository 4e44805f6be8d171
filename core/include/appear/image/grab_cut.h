#pragma once

// Foreground extraction by iterated graph cuts (Rother, Kolmogorov & Blake 2004, "GrabCut"):
// colour models of the foreground and the background (Gaussian mixtures) and an exact binary cut
// with a contrast-sensitive smoothness term, alternated until the labels settle.

#include <cstdint>
#include <string>
#include <vector>

#include <appear/image/image.h>

namespace appear {

// What is known of each pixel before the cut: the hard labels stay, the probable ones are the
// starting guess that the iterations revise.
enum class Trimap : uint8_t {
    Background = 0,
    Foreground = 1,
    ProbablyBackground = 2,
    ProbablyForeground = 3
};

struct GrabCutParams {
    int components = 5;        // per colour model (the paper's K)
    int iterations = 5;        // model fit + cut rounds
    double smoothness = 50;    // gamma: the weight of a label change between equal colours
    double regulariser = 1.0;  // added to each covariance's diagonal, in squared colour units
    uint64_t seed = 1;         // k-means seeding

    void validate() const;
    std::string toString() const;
};

// 1 = foreground per pixel of `colour` (3 channels, any space where Euclidean distance is a
// colour difference, e.g. CIELAB; finite values). `trimap` has one entry per pixel. When the
// trimap leaves either label without a pixel, the probable labels are returned as they are.
std::vector<uint8_t> grabCut(ConstImageView colour, const std::vector<Trimap>& trimap,
                             const GrabCutParams& params = {});

}  // namespace appear
