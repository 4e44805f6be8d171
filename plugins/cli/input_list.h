#pragma once

#include <string>
#include <vector>

namespace appear::cli {

// Expands command-line inputs into files, in a stable order: a file is itself; a folder gives
// its image files (sorted by name, not recursive); @list.txt (or a .txt/.lst file) gives one
// path per line (blank lines and # comments skipped, relative paths taken from the list's
// folder). `extensions` (lower case, with the dot) replaces the image extensions a folder is
// filtered by, e.g. {".apc"}. Throws InputError naming anything missing or empty.
// What a folder gives by default: the image files, by extension (lower case, with the dot).
const std::vector<std::string>& imageExtensions();

std::vector<std::string> expandInputs(const std::vector<std::string>& args,
                                      const std::vector<std::string>& extensions = {});

// "--shard i/N": this process takes inputs i, i + N, i + 2N, ... (0-based i < N).
struct Shard {
    int index = 0, count = 1;
};
Shard parseShard(const std::string& text);
std::vector<size_t> shardIndices(size_t total, const Shard& shard);

}  // namespace appear::cli
