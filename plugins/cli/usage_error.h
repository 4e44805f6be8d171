#pragma once

// A usage error: the command line itself is wrong (a missing -o/--out-dir, no inputs, a shard
// outside its array, two inputs that would write one output). main prints it like bad input
// but exits 2, as CLI11's own parse errors do, so scripts can tell a wrong call from a bad file.

#include <appear/util/error.h>

namespace appear::cli {

class UsageError : public InputError {
  public:
    using InputError::InputError;
};

}  // namespace appear::cli
