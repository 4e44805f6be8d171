#pragma once

#include <string>
#include <utility>
#include <vector>

namespace appear {

// appear's own version, e.g. "0.1.0".
std::string appearVersion();

// Name and version of each library core links (compile-time headers and, where the library
// reports one, its run-time version).
std::vector<std::pair<std::string, std::string>> coreLibraryVersions();

}  // namespace appear
