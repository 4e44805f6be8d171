#pragma once

#include <cstdint>

namespace appear {

// A small seeded generator (PCG32, O'Neill 2014). Same seed and stream -> same sequence on
// every platform, unlike std:: distributions whose output is implementation-defined.
class Rng {
  public:
    explicit Rng(uint64_t seed = 0x853c49e6748fea9bULL, uint64_t stream = 0xda3e39cb94b95bdbULL);

    uint32_t nextU32();
    // Uniform in [0, 1), 24 random bits.
    float uniformFloat();
    // Uniform in [0, 1), 53 random bits.
    double uniformDouble();
    // Uniform integer in [0, bound), without modulo bias; bound must be > 0.
    uint32_t uniformInt(uint32_t bound);
    // Standard normal deviate (Box-Muller on two uniforms).
    double normal();

  private:
    uint64_t m_state = 0;
    uint64_t m_increment = 0;
};

}  // namespace appear
