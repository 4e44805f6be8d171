#pragma once

#include <string>

#include <appear/util/progress.h>

namespace appear::cli {

// A progress callback that draws a one-line bar with the time left on stderr, for a person at
// a terminal: only when both stdout and stderr are terminals (a pipe or a log stays clean) and
// not quiet; otherwise it does nothing.
ProgressCallback terminalProgress();

// A duration as a clock reads: "0:42", "1:02:03".
std::string clockTime(double seconds);

// `appear --quiet`: no progress bars (messages and reports are unchanged).
void setQuietProgress(bool quiet);
bool quietProgress();
// Whether progress is shown at all (a terminal, not quiet): verbs ask before printing hints
// meant for a person watching.
bool showsProgress();

}  // namespace appear::cli
