#pragma once

#include <chrono>

namespace appear {

// Monotonic wall-clock timer (steady_clock): immune to system clock changes.
class Timer {
  public:
    Timer() : m_start(std::chrono::steady_clock::now()) {}
    void restart() { m_start = std::chrono::steady_clock::now(); }
    // Seconds since construction or the last restart().
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    }

  private:
    std::chrono::steady_clock::time_point m_start;
};

}  // namespace appear
