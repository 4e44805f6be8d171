#include <appear/util/rng.h>

#include <cmath>

#include <appear/util/check.h>

namespace appear {

uint32_t Rng::uniformInt(uint32_t bound) {
    APPEAR_CHECK_GT(bound, 0u);
    // Lemire-style rejection of the biased low range.
    const uint32_t threshold = (0u - bound) % bound;
    for (;;) {
        const uint32_t r = nextU32();
        if (r >= threshold) return r % bound;
    }
}

double Rng::normal() {
    // 1 - u keeps the logarithm's argument in (0, 1].
    const double u1 = 1.0 - uniformDouble();
    const double u2 = uniformDouble();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace appear
