#include <appear/util/vector_math.h>

namespace appear {

__attribute__((target_clones("avx2", "default"))) void expNegativeBatch(const float* __restrict x,
                                                                        size_t n,
                                                                        float* __restrict out) {
    for (size_t k = 0; k < n; ++k) out[k] = expNegative(x[k]);
}

}  // namespace appear
