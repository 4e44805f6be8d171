#pragma once

#include <stdexcept>
#include <string>

namespace appear {

// Bad input: an expected outcome that the caller reports to the user (a file that does not
// parse, a parameter out of range, an image with NaN pixels). The message names the input and
// the problem. This is the one error type core throws for bad input.
class InputError : public std::runtime_error {
  public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A broken invariant inside appear (a bug, not bad input); thrown by the APPEAR_CHECK macros
// with the failing expression and the values involved.
class InvariantError : public std::logic_error {
  public:
    explicit InvariantError(const std::string& message) : std::logic_error(message) {}
};

}  // namespace appear
