#include <appear/util/parallel.h>

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <appear/util/error.h>

namespace appear {

int resolveThreadCount(int nthreads) {
    if (nthreads < 0)
        throw InputError("thread count must be >= 0 (0 = all cores), got " +
                         std::to_string(nthreads));
    if (nthreads == 0) return std::max(1, tbb::info::default_concurrency());
    return nthreads;
}

void parallelForRange(int64_t begin, int64_t end, const std::function<void(int64_t, int64_t)>& body,
                      int nthreads, int64_t grain) {
    if (end <= begin) return;
    const int threads = resolveThreadCount(nthreads);
    grain = std::max<int64_t>(1, grain);
    if (threads == 1 || end - begin <= grain) {
        body(begin, end);
        return;
    }
    auto run = [&] {
        tbb::parallel_for(tbb::blocked_range<int64_t>(begin, end, static_cast<size_t>(grain)),
                          [&](const tbb::blocked_range<int64_t>& r) { body(r.begin(), r.end()); });
    };
    // Inside a ThreadArena (or any arena) the caller's arena already caps concurrency.
    if (tbb::this_task_arena::current_thread_index() != tbb::task_arena::not_initialized &&
        tbb::this_task_arena::max_concurrency() <= threads) {
        run();
        return;
    }
    // An arena per call caps concurrency without touching any global scheduler state.
    tbb::task_arena arena(threads);
    arena.execute(run);
}

struct ThreadArena::Impl {
    tbb::task_arena arena;
    explicit Impl(int n) : arena(n) {}
};

ThreadArena::ThreadArena(int nthreads) : m_threads(resolveThreadCount(nthreads)) {
    if (m_threads > 1) m_impl = std::make_unique<Impl>(m_threads);
}

ThreadArena::~ThreadArena() = default;

void ThreadArena::run(const std::function<void()>& fn) {
    if (!m_impl) {
        fn();
        return;
    }
    m_impl->arena.execute(fn);
}

void parallelFor(int64_t begin, int64_t end, const std::function<void(int64_t)>& body, int nthreads,
                 int64_t grain) {
    parallelForRange(
        begin, end,
        [&](int64_t b, int64_t e) {
            for (int64_t i = b; i < e; ++i) body(i);
        },
        nthreads, grain);
}

}  // namespace appear
