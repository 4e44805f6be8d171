#pragma once

#include <cstdint>
#include <functional>

namespace appear {

// The one way core runs loops in parallel (over oneTBB). nthreads = 0 uses every core, 1 runs
// serially on the calling thread, n > 1 caps the concurrency at n. Exceptions thrown by the body
// propagate to the caller. Iterations must be independent.

// Calls body(begin, end) on disjoint chunks covering [begin, end); grain is the smallest chunk.
void parallelForRange(int64_t begin, int64_t end,
                      const std::function<void(int64_t, int64_t)>& body, int nthreads = 0,
                      int64_t grain = 1);

// Calls body(i) for every i in [begin, end).
void parallelFor(int64_t begin, int64_t end, const std::function<void(int64_t)>& body,
                 int nthreads = 0, int64_t grain = 1);

// The number of threads nthreads resolves to (0 -> hardware concurrency).
int resolveThreadCount(int nthreads);

}  // namespace appear
