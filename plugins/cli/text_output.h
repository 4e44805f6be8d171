#pragma once

#include <string>

namespace appear::cli {

// Creates a folder (and its parents) for output; throws InputError naming it on failure.
void makeOutputFolder(const std::string& path);

}  // namespace appear::cli
