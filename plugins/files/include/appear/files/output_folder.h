#pragma once

#include <string>

namespace appear::files {

// Makes `folder` (parents too) and proves it can be written, before any long work starts: a
// probe file is created in it and removed. Throws InputError "WHAT: cannot create the folder F
// (why)" for a parent that is a regular file, no permission or a read-only file system; `what`
// names where the folder came from, e.g. "--out-dir graded/".
void prepareOutputFolder(const std::string& folder, const std::string& what);

// prepareOutputFolder for the folder the file `path` goes into (the current folder for a bare
// name).
void prepareOutputFile(const std::string& path, const std::string& what);

}  // namespace appear::files
