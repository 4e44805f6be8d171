#pragma once

// Counts in messages: "1 input", "2 inputs" (a report that says "1 inputs" reads as careless).

#include <cstddef>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace appear::cli {

// n and the noun, plural unless n is 1; `plural` for nouns that do not take an s.
inline std::string counted(size_t n, std::string_view noun, std::string_view plural = {}) {
    if (n == 1) return fmt::format("1 {}", noun);
    return plural.empty() ? fmt::format("{} {}s", n, noun) : fmt::format("{} {}", n, plural);
}

}  // namespace appear::cli
