#pragma once

#include <cstdint>

namespace appear {

// A small seeded generator (PCG32, O'Neill 2014). Same seed and stream -> same sequence on
// every platform, unlike std:: distributions whose output is implementation-defined.
class Rng {
  public:
    explicit Rng(uint64_t seed = 0x853c49e6748fea9bULL, uint64_t stream = 0xda3e39cb94b95bdbULL)
        : m_increment((stream << 1u) | 1u) {
        nextU32();
        m_state += seed;
        nextU32();
    }

    // Inline: renderers draw several numbers per sample, and a call each cost more than the
    // generator itself (tests/bench/bench_render.cpp).
    uint32_t nextU32() {
        const uint64_t old = m_state;
        m_state = old * 6364136223846793005ULL + m_increment;
        const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }
    // Uniform in [0, 1), 24 random bits.
    float uniformFloat() { return static_cast<float>(nextU32() >> 8) * 0x1p-24f; }
    // Uniform in [0, 1), 53 random bits.
    double uniformDouble() {
        const uint64_t hi = nextU32() >> 5;  // 27 bits
        const uint64_t lo = nextU32() >> 6;  // 26 bits
        return static_cast<double>((hi << 26) | lo) * 0x1p-53;
    }
    // Uniform integer in [0, bound), without modulo bias; bound must be > 0.
    uint32_t uniformInt(uint32_t bound);
    // Standard normal deviate (Box-Muller on two uniforms).
    double normal();

  private:
    uint64_t m_state = 0;
    uint64_t m_increment = 0;
};

}  // namespace appear
