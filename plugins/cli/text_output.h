#pragma once

#include <string>

namespace appear::cli {

// Writes text to path atomically (temporary sibling + rename); throws InputError naming the
// file when the folder is missing or the disk is full. Leaves no partial file.
void writeTextFileAtomic(const std::string& path, const std::string& text);

// Creates a folder (and its parents) for output; throws InputError naming it on failure.
void makeOutputFolder(const std::string& path);

}  // namespace appear::cli
