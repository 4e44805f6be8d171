#pragma once

// How hosts tell files apart by name.

#include <string>

namespace appear::files {

// The file name's extension in lower case, with its dot (".exr"; "" when there is none).
std::string lowerExtension(const std::string& path);

}  // namespace appear::files
