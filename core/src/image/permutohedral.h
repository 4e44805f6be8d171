#pragma once

// Permutohedral lattice for high-dimensional Gaussian filtering (Adams, Baek & Davis, "Fast
// High-Dimensional Filtering Using the Permutohedral Lattice", Eurographics 2010). Private to
// core/image. Positions are given already divided by their standard deviations; the lattice
// approximates a unit-variance Gaussian in that space.

#include <cstdint>
#include <vector>

namespace appear::detail {

class PermutohedralLattice {
  public:
    // Up to kMaxDims position dimensions.
    static constexpr int kMaxDims = 8;

    // positions: n x d floats; values: n x vd floats. Writes n x vd normalised results
    // (Σ w v / Σ w) to out.
    static void filter(const float* positions, int d, const float* values, int vd, int64_t n,
                       float* out, int nthreads);
};

}  // namespace appear::detail
