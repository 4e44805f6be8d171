#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace appear::cli {

ProgressCallback terminalProgress() {
    if (!::isatty(STDERR_FILENO)) return {};
    return [](double fraction, const std::string& stage) {
        constexpr int kWidth = 30;
        const int filled = int(fraction * kWidth + 0.5);
        std::string bar(size_t(filled), '#');
        bar.resize(kWidth, '.');
        std::fprintf(stderr, "\r%-28.28s [%s] %3d%%", stage.c_str(), bar.c_str(),
                     int(fraction * 100 + 0.5));
        if (fraction >= 1.0) std::fputc('\n', stderr);
        std::fflush(stderr);
    };
}

}  // namespace appear::cli
