#pragma once

#include <appear/util/progress.h>

namespace appear::cli {

// A progress callback that draws a one-line bar on stderr when stderr is a terminal, and does
// nothing otherwise (logs and pipes stay clean).
ProgressCallback terminalProgress();

}  // namespace appear::cli
