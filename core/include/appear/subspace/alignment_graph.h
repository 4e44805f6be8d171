#pragma once

#include <vector>

#include <appear/image/image.h>

namespace appear {

// The thesis's constants imply two scales of CIELAB. Its patch data term must be in units of
// 100 (L in [0, 1]) for w_mag = 0.1 to weigh anything: a flow across the whole window then
// counts like 10 ΔE of patch difference (in plain units it would be a tie-breaker, and on flat
// objects matches wander: measured, docs/subspace.md). Its graph's ε = 0.1, "a small constant to
// penalise longer paths", is small only in plain ΔE: in units of 100 it would be 10 ΔE per hop,
// more than the distance between most neighbours, and the graph would never route. So the data
// term is scaled by kLabUnit and the image distance is plain ΔE.
constexpr double kLabUnit = 100.0;

// The image distance of the alignment graph (thesis §6.2.1): the mean over pixels x of
//   min over y, z in [-s, s]^2 of ‖a(x + y) − b(x + z)‖  (ΔE, plain CIELAB),
// with a and b in CIELAB (3 channels, same size) and s in pixels (the thesis's s = 0.01 of the
// image size). Small when the images differ by a deformation below s and look alike, large when
// their colours or shapes differ. Edges clamp. Exact: the pair (y, z) is enumerated as
// u = z − y, and for each u the min over y is a separable min filter of ‖a(p) − b(p + u)‖.
double minPooledDistance(ConstImageView labA, ConstImageView labB, int s, int nthreads = 0);

// The alignment graph over n images: the complete graph with edge weights distance(i, j) + ε
// (ε penalises long paths; thesis ε = 0.1), its all-pairs shortest paths, the reference image
// (the smallest total shortest-path length to all others; ties go to the lower index) and the
// shortest-path tree from it, along which every image is aligned to the reference.
struct AlignmentGraph {
    int reference = 0;
    std::vector<int> parent;  // next image towards the reference on the tree (-1 at the reference)
    std::vector<double> pathLength;   // shortest-path length to the reference
    std::vector<double> totalLength;  // each image's sum of shortest-path lengths to all others
    std::vector<std::vector<double>> edge;  // the weights used, distance + ε (0 on the diagonal)

    int size() const { return int(parent.size()); }
    // The images from `image` to the reference, both included (just {reference} for it).
    std::vector<int> pathToReference(int image) const;
};

// Throws InputError when the matrix is not square, not symmetric within 1e-9 relative, or holds
// a negative or non-finite distance, or when ε is negative or not finite. One image gives a
// graph of one node, its own reference.
AlignmentGraph buildAlignmentGraph(const std::vector<std::vector<double>>& distance,
                                   double epsilon = 0.1);

}  // namespace appear
