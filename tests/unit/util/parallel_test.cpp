#include <appear/util/parallel.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

TEST(ParallelFor, VisitsEveryIndexExactlyOnce) {
    for (int threads : {0, 1, 2, 3}) {
        std::vector<std::atomic<int>> hits(10007);
        parallelFor(
            0, 10007, [&](int64_t i) { hits[size_t(i)]++; }, threads);
        for (auto& h : hits) ASSERT_EQ(h.load(), 1) << "threads=" << threads;
    }
}

TEST(ParallelFor, RangesAreDisjointAndCoverTheInterval) {
    std::mutex m;
    std::vector<std::pair<int64_t, int64_t>> ranges;
    parallelForRange(
        5, 1005,
        [&](int64_t b, int64_t e) {
            std::lock_guard<std::mutex> lock(m);
            ranges.emplace_back(b, e);
        },
        2, 10);
    std::sort(ranges.begin(), ranges.end());
    int64_t next = 5;
    for (auto [b, e] : ranges) {
        EXPECT_EQ(b, next);
        EXPECT_GE(e - b, 1);
        next = e;
    }
    EXPECT_EQ(next, 1005);
}

TEST(ParallelFor, OneThreadRunsOnTheCaller) {
    const auto caller = std::this_thread::get_id();
    std::set<std::thread::id> ids;
    parallelFor(
        0, 1000, [&](int64_t) { ids.insert(std::this_thread::get_id()); }, 1);
    ASSERT_EQ(ids.size(), 1u);
    EXPECT_EQ(*ids.begin(), caller);
}

TEST(ParallelFor, ConcurrencyIsCappedByNthreads) {
    std::atomic<int> active{0}, peak{0};
    parallelFor(
        0, 64,
        [&](int64_t) {
            const int now = ++active;
            int p = peak.load();
            while (now > p && !peak.compare_exchange_weak(p, now)) {
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            --active;
        },
        2);
    EXPECT_LE(peak.load(), 2);
}

TEST(ParallelFor, ExceptionsReachTheCaller) {
    EXPECT_THROW(parallelFor(0, 100,
                             [](int64_t i) {
                                 if (i == 57) throw InputError("bad item 57");
                             }),
                 InputError);
}

TEST(ParallelFor, EmptyAndNegativeThreadCounts) {
    int calls = 0;
    parallelFor(3, 3, [&](int64_t) { ++calls; });
    EXPECT_EQ(calls, 0);
    EXPECT_THROW(parallelFor(
                     0, 1, [](int64_t) {}, -1),
                 InputError);
    EXPECT_GE(resolveThreadCount(0), 1);
}

}  // namespace
}  // namespace appear
