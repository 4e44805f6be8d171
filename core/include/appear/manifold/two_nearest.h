#pragma once

// The SOM's inner loop (reduce_som.cpp): the two nodes nearest a colour by squared CIELAB
// distance, over nodes stored as three planes. Two forms that must agree exactly (ties: the
// smaller index first; distances finite): a scalar scan, and an SSE2 kernel (part of every
// x86-64) that computes the distances four at a time and takes two minimum passes, which has
// shorter dependency chains. The test compares them; bestMatch uses the SSE2 one where it exists.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace appear {

struct TwoNearest {
    int first = 0, second = 0;  // node indices; second == first when there is one node
    float firstDistance = 0, secondDistance = 0;  // squared CIELAB
};

// Inline (defined below): it runs once per SOM sample, inside bestMatch's loop.
// twoNearestSse2's `scratch` holds the distances (resized to n); without SSE2 it is the scalar
// scan.
inline TwoNearest twoNearestScalar(const float* L, const float* a, const float* b, size_t n,
                                   float qL, float qa, float qb) {
    TwoNearest t;
    t.firstDistance = t.secondDistance = INFINITY;
    for (size_t k = 0; k < n; ++k) {
        const float dL = L[k] - qL, da = a[k] - qa, db = b[k] - qb;
        const float d = dL * dL + da * da + db * db;
        if (d < t.firstDistance)
            t.secondDistance = t.firstDistance, t.second = t.first, t.firstDistance = d,
            t.first = int(k);
        else if (d < t.secondDistance)
            t.secondDistance = d, t.second = int(k);
    }
    if (n < 2) t.second = t.first, t.secondDistance = t.firstDistance;
    return t;
}

inline TwoNearest twoNearestSse2(const float* L, const float* a, const float* b, size_t n, float qL,
                                 float qa, float qb, std::vector<float>& scratch) {
#if defined(__SSE2__)
    scratch.resize(n);
    float* d = scratch.data();
    const __m128 vL = _mm_set1_ps(qL), va = _mm_set1_ps(qa), vb = _mm_set1_ps(qb);
    size_t k = 0;
    for (; k + 4 <= n; k += 4) {
        const __m128 dL = _mm_sub_ps(_mm_loadu_ps(L + k), vL);
        const __m128 da = _mm_sub_ps(_mm_loadu_ps(a + k), va);
        const __m128 db = _mm_sub_ps(_mm_loadu_ps(b + k), vb);
        _mm_storeu_ps(d + k, _mm_add_ps(_mm_add_ps(_mm_mul_ps(dL, dL), _mm_mul_ps(da, da)),
                                        _mm_mul_ps(db, db)));
    }
    for (; k < n; ++k) {
        const float dL = L[k] - qL, da = a[k] - qa, db = b[k] - qb;
        d[k] = dL * dL + da * da + db * db;
    }
    // The smallest value, then its first index (ties: the smaller index, as the scalar scan).
    auto argmin = [&](float& best) {
        __m128 m = _mm_set1_ps(INFINITY);
        size_t j = 0;
        for (; j + 4 <= n; j += 4) m = _mm_min_ps(m, _mm_loadu_ps(d + j));
        alignas(16) float lanes[4];
        _mm_store_ps(lanes, m);
        best = std::min(std::min(lanes[0], lanes[1]), std::min(lanes[2], lanes[3]));
        for (; j < n; ++j) best = std::min(best, d[j]);
        for (size_t i = 0; i < n; ++i)
            if (d[i] == best) return int(i);
        return 0;
    };
    TwoNearest t;
    t.first = argmin(t.firstDistance);
    const float keep = d[t.first];
    d[t.first] = INFINITY;
    t.second = argmin(t.secondDistance);
    d[t.first] = keep;
    if (n < 2) t.second = t.first, t.secondDistance = t.firstDistance;
    return t;
#else
    (void)scratch;
    return twoNearestScalar(L, a, b, n, qL, qa, qb);
#endif
}

}  // namespace appear
