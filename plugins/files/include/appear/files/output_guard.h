#pragma once

#include <string>
#include <vector>

namespace appear::files {

// Throws InputError if `output` names the same file as one of `inputs` (after resolving links
// and relative paths), unless inPlace is set: inputs are never overwritten by accident.
void requireNotAnInput(const std::string& output, const std::vector<std::string>& inputs,
                       bool inPlace);

}  // namespace appear::files
