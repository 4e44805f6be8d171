#pragma once

// The soft nearest colour's inner loop (private to core/manifold), in a file of its own so that
// it is compiled to vectorise (core/CMakeLists.txt).

#include <cstddef>

namespace appear::detail {

struct SoftNearestSums {
    double weight = 0, L = 0, a = 0, b = 0;
};

// Sums of w_k and w_k (L, a, b)_k with w_k = e^-((d_k - dmin) / softness), the samples more than
// 30 softness units beyond dmin left out (e^-30 ~ 1e-13). The sums are double, accumulated in 8
// interleaved partial sums in a fixed order, so the result is the same whatever vector width the
// CPU runs.
SoftNearestSums softNearestSums(const float* d, const float* L, const float* a, const float* b,
                                size_t n, float dmin, float softness);

}  // namespace appear::detail
