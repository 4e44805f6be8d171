#include <appear/util/progress.h>

#include <mutex>
#include <vector>

#include <gtest/gtest.h>

#include <appear/util/parallel.h>
#include <appear/util/timer.h>

namespace appear {
namespace {

TEST(Progress, ReportsMonotonicFractionsEndingAtOne) {
    std::vector<double> seen;
    ProgressCounter counter(
        [&](double f, const std::string& stage) {
            EXPECT_EQ(stage, "work");
            seen.push_back(f);
        },
        "work", 1000, 0.1);
    parallelFor(
        0, 1000, [&](int64_t) { counter.add(); }, 2);
    counter.finish();
    counter.finish();  // idempotent
    ASSERT_GE(seen.size(), 3u);
    EXPECT_EQ(seen.front(), 0.0);
    EXPECT_EQ(seen.back(), 1.0);
    EXPECT_LE(seen.size(), 14u) << "reports are throttled to the step";
    for (size_t i = 1; i < seen.size(); ++i) EXPECT_LE(seen[i - 1], seen[i]);
}

TEST(Progress, NoCallbackIsFine) {
    ProgressCounter counter({}, "quiet", 10);
    counter.add(10);
    counter.finish();
}

TEST(Timer, IsMonotonic) {
    Timer t;
    const double a = t.seconds();
    const double b = t.seconds();
    EXPECT_GE(a, 0.0);
    EXPECT_GE(b, a);
}

}  // namespace
}  // namespace appear
