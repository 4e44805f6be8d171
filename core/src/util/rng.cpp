#include <appear/util/rng.h>

#include <cmath>

#include <appear/util/check.h>

namespace appear {

Rng::Rng(uint64_t seed, uint64_t stream) : m_increment((stream << 1u) | 1u) {
    nextU32();
    m_state += seed;
    nextU32();
}

uint32_t Rng::nextU32() {
    const uint64_t old = m_state;
    m_state = old * 6364136223846793005ULL + m_increment;
    const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
}

float Rng::uniformFloat() {
    return static_cast<float>(nextU32() >> 8) * 0x1p-24f;
}

double Rng::uniformDouble() {
    const uint64_t hi = nextU32() >> 5;  // 27 bits
    const uint64_t lo = nextU32() >> 6;  // 26 bits
    return static_cast<double>((hi << 26) | lo) * 0x1p-53;
}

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
