#pragma once

#include <cstdint>
#include <functional>
#include <memory>

namespace appear {

// The one way core runs loops in parallel (over oneTBB). nthreads = 0 uses every core, 1 runs
// serially on the calling thread, n > 1 caps the concurrency at n. Exceptions thrown by the body
// propagate to the caller. Iterations must be independent.

// Calls body(begin, end) on disjoint chunks covering [begin, end); grain is the smallest chunk.
void parallelForRange(int64_t begin, int64_t end, const std::function<void(int64_t, int64_t)>& body,
                      int nthreads = 0, int64_t grain = 1);

// Calls body(i) for every i in [begin, end).
void parallelFor(int64_t begin, int64_t end, const std::function<void(int64_t)>& body,
                 int nthreads = 0, int64_t grain = 1);

// For loops of many short parallel steps (an iterative solver's inner loops): one arena kept for
// the whole run instead of one per call, so each step costs a task dispatch and nothing more.
class ThreadArena {
  public:
    explicit ThreadArena(int nthreads = 0);
    ~ThreadArena();
    ThreadArena(const ThreadArena&) = delete;
    ThreadArena& operator=(const ThreadArena&) = delete;

    int threads() const { return m_threads; }
    // Runs fn inside the arena; parallelForRange calls made by fn (with any nthreads) use it.
    void run(const std::function<void()>& fn);

  private:
    struct Impl;
    int m_threads;
    std::unique_ptr<Impl> m_impl;
};

// The number of threads nthreads resolves to (0 -> hardware concurrency).
int resolveThreadCount(int nthreads);

}  // namespace appear
