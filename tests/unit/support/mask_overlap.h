#pragma once

// Test support: how well a found mask covers a true one (the background-removal benches' IoU).

#include <algorithm>
#include <cstdint>
#include <vector>

namespace appear::test {

// |a and b| / |a or b| over two masks of the same size (non-zero = selected); 0 for two empty.
inline double intersectionOverUnion(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    double inter = 0, uni = 0;
    for (size_t i = 0; i < a.size(); ++i) inter += a[i] && b[i], uni += a[i] || b[i];
    return inter / std::max(1.0, uni);
}

}  // namespace appear::test
