#pragma once

// Test support: a manifold reduced from an analytical colour distribution (all bins kept), the
// fixture several test files share.

#include <appear/manifold/reduce.h>
#include "fixtures/synthetic.h"

namespace appear::test {

inline Manifold syntheticManifold(SyntheticShape shape, int dim, ReductionMethod method,
                                  int nthreads = 0) {
    Histogram3 h(SourceSpace::LinearRgb, 16);
    for (const auto& s : syntheticColours(shape, 20000, false, 3)) h.add(s.rgb);
    DensityParams dp;
    dp.keepFraction = 1;
    ReductionParams p;
    p.dim = dim;
    p.method = method;
    return reduce(compactColors(h, dp), p, nthreads);
}

// The helix curve (SOM, 1D) the look tests share, reduced once.
inline const Manifold& helixCurve() {
    static const Manifold m = syntheticManifold(SyntheticShape::Helix, 1, ReductionMethod::Som, 2);
    return m;
}

}  // namespace appear::test
