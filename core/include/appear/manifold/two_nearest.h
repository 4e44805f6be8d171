#pragma once

// The SOM's inner loop (reduce_som.cpp): the two nodes nearest a colour by squared CIELAB
// distance, over nodes stored as three planes. Two forms that must agree exactly (ties: the
// smaller index first; distances finite): a scalar scan, and an SSE2 kernel (part of every
// x86-64) that computes the distances four at a time and takes two minimum passes, which has
// shorter dependency chains. The test compares them; bestMatch uses the SSE2 one where it exists.

#include <cstddef>
#include <vector>

namespace appear {

struct TwoNearest {
    int first = 0, second = 0;  // node indices; second == first when there is one node
    float firstDistance = 0, secondDistance = 0;  // squared CIELAB
};

TwoNearest twoNearestScalar(const float* L, const float* a, const float* b, size_t n, float qL,
                            float qa, float qb);

// `scratch` holds the distances (resized to n). Without SSE2 it is the scalar scan.
TwoNearest twoNearestSse2(const float* L, const float* a, const float* b, size_t n, float qL,
                          float qa, float qb, std::vector<float>& scratch);

}  // namespace appear
