#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace appear {

// Core reports progress through this callback; hosts draw it (the CLI draws a bar on a
// terminal). fraction is in [0, 1]; stage names the work ("bilateral filter"). An empty
// function means nobody is listening. Calls come from one thread at a time.
using ProgressCallback = std::function<void(double fraction, const std::string& stage)>;

// Counts finished work items from any thread and forwards the fraction to a callback at most
// every `step` of the total (default 1%), serialised, so parallel loops can report cheaply.
class ProgressCounter {
  public:
    ProgressCounter(ProgressCallback callback, std::string stage, int64_t total,
                    double step = 0.01);
    // Adds n finished items.
    void add(int64_t n = 1);
    // Reports completion (fraction 1) once.
    void finish();

  private:
    ProgressCallback m_callback;
    std::string m_stage;
    int64_t m_total;
    int64_t m_stepItems;
    std::atomic<int64_t> m_done{0};
    std::atomic<int64_t> m_nextReport;
    std::mutex m_mutex;
    bool m_finished = false;
};

}  // namespace appear
