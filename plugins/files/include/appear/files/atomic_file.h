#pragma once

#include <string>
#include <string_view>

namespace appear::files {

// Writes bytes to path atomically: a temporary sibling is written, flushed to disk (fsync) with
// every error checked, then renamed over path. On any failure (missing folder, permission, full
// disk) the temporary is removed and InputError names path and the reason; path is untouched.
// An existing non-regular target (a device such as /dev/full, a pipe) is written directly.
void writeFileAtomic(const std::string& path, std::string_view bytes);

// Throws InputError naming path unless the folder it would be written into exists.
void requireOutputFolder(const std::string& path);

// A fresh temporary name beside path (same folder, hidden, unique per process and call).
std::string temporarySibling(const std::string& path);

}  // namespace appear::files
