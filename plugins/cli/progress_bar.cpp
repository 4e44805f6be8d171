#include "progress_bar.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

namespace appear::cli {

namespace {

std::atomic<bool> g_quiet{false};

}  // namespace

std::string clockTime(double seconds) {
    const long s = long(seconds + 0.5);
    return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60)
                     : fmt::format("{}:{:02}", s / 60, s % 60);
}

void setQuietProgress(bool quiet) {
    g_quiet = quiet;
}

bool quietProgress() {
    return g_quiet;
}

bool showsProgress() {
    return !g_quiet && ::isatty(STDERR_FILENO) && ::isatty(STDOUT_FILENO);
}

ProgressCallback terminalProgress() {
    if (!showsProgress()) return {};
    // Per stage: when it started, so the time left is the stage's rate so far.
    struct Stage {
        std::string name;
        std::chrono::steady_clock::time_point start;
        bool finished = false;  // its 100% line is drawn once
    };
    auto stage = std::make_shared<Stage>();
    return [stage](double fraction, const std::string& name) {
        const auto now = std::chrono::steady_clock::now();
        if (name != stage->name) stage->name = name, stage->start = now, stage->finished = false;
        if (stage->finished) return;
        stage->finished = fraction >= 1.0;
        const double elapsed = std::chrono::duration<double>(now - stage->start).count();
        constexpr int kWidth = 30;
        const int filled = int(fraction * kWidth + 0.5);
        std::string bar(size_t(filled), '#');
        bar.resize(kWidth, '.');
        // The time left once there is a rate to go by (a few percent and a second in).
        std::string left;
        if (fraction >= 1.0)
            left = fmt::format("{} in all", clockTime(elapsed));
        else if (fraction > 0.02 && elapsed > 1.0)
            left = fmt::format("{} left", clockTime(elapsed * (1 - fraction) / fraction));
        std::fprintf(stderr, "\r%-28.28s [%s] %3d%% %-14s", name.c_str(), bar.c_str(),
                     int(fraction * 100 + 0.5), left.c_str());
        if (fraction >= 1.0) std::fputc('\n', stderr);
        std::fflush(stderr);
    };
}

}  // namespace appear::cli
