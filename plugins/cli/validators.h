#pragma once

// Option checks whose messages read as a person would write them ("--jobs: 0 is not allowed:
// the value must be 1 or more"), where CLI11's own print the largest double in full.

#include <CLI/CLI.hpp>

namespace appear::cli {

// Numbers greater than zero (counts, scales).
CLI::Validator positive();
// Zero or more (thread counts, where 0 means all cores).
CLI::Validator nonNegative();
// Numbers from lo to hi, both included.
CLI::Validator inRange(double lo, double hi);

}  // namespace appear::cli
