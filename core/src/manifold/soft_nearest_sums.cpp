#include "soft_nearest_sums.h"

#include <appear/util/vector_math.h>

namespace appear::detail {

namespace {

constexpr int kLanes = 8;

struct Partial {
    double weight[kLanes] = {}, L[kLanes] = {}, a[kLanes] = {}, b[kLanes] = {};

    // Sample i into lane j: weight e^-gap, none beyond 30 softness units (e^-30 ~ 1e-13).
    void add(int j, size_t i, const float* d, const float* L0, const float* a0, const float* b0,
             float dmin, float inv) {
        const float gap = (d[i] - dmin) * inv;
        const double w = gap <= 30.0f ? double(expNegative(gap)) : 0.0;
        weight[j] += w, L[j] += w * L0[i], a[j] += w * a0[i], b[j] += w * b0[i];
    }
};

__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void accumulate(
    const float* __restrict d, const float* __restrict L, const float* __restrict a,
    const float* __restrict b, size_t blocks, float dmin, float inv, Partial& p) {
    for (size_t k = 0; k < blocks; ++k)
        for (int j = 0; j < kLanes; ++j) p.add(j, k * kLanes + size_t(j), d, L, a, b, dmin, inv);
}

}  // namespace

SoftNearestSums softNearestSums(const float* d, const float* L, const float* a, const float* b,
                                size_t n, float dmin, float softness) {
    const float inv = 1.0f / softness;
    Partial p;
    const size_t blocks = n / kLanes;
    accumulate(d, L, a, b, blocks, dmin, inv, p);
    for (size_t i = blocks * kLanes; i < n; ++i) p.add(int(i % kLanes), i, d, L, a, b, dmin, inv);
    SoftNearestSums s;
    for (int j = 0; j < kLanes; ++j)
        s.weight += p.weight[j], s.L += p.L[j], s.a += p.a[j], s.b += p.b[j];
    return s;
}

}  // namespace appear::detail
