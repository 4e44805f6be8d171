#pragma once

// Exact binary labelling of a pixel grid by a minimum s-t cut (Boykov & Kolmogorov 2004): the
// energy sum_i D_i(l_i) + sum_{i~j} w_ij [l_i != l_j] over 8-connected neighbours, which is
// submodular for w_ij >= 0, so the cut is its global minimum.

#include <cstdint>
#include <memory>
#include <vector>

namespace appear {

// The pairwise part, per pixel (y * width + x): the weight of its edge to the right (x+1, y),
// down (x, y+1), down-right and down-left neighbours; >= 0, ignored where the neighbour is
// outside the grid.
struct GridCutWeights {
    int width = 0, height = 0;
    std::vector<double> right, down, downRight, downLeft;
};

// The graph is built once from the weights; solve() may then be called for many data terms
// (GrabCut's rounds change only those), each a fresh exact minimum.
class GridCut {
  public:
    // Throws InputError when a size or a weight is invalid (negative, NaN).
    explicit GridCut(const GridCutWeights& weights);
    ~GridCut();
    GridCut(const GridCut&) = delete;
    GridCut& operator=(const GridCut&) = delete;

    // A cost that no sum of the finite edge weights reaches: the label it forbids never wins.
    double hardCost() const { return m_hardCost; }

    // Per pixel, >= 0: the cost of labelling it foreground and background (a pixel that must
    // take one label gets hardCost() for the other). 1 = foreground, 0 = background; pixels
    // the cut leaves free (either label costs the same) are background. Throws InputError for
    // a wrong size or an invalid cost.
    std::vector<uint8_t> solve(const std::vector<double>& costForeground,
                               const std::vector<double>& costBackground);

  private:
    struct Graph;
    std::unique_ptr<Graph> m_graph;
    size_t m_pixels = 0;
    double m_hardCost = 0;
};

}  // namespace appear
