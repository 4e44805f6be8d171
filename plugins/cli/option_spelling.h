#pragma once

// One spelling of each option across verbs: -o/--out for a file, --out-dir for a folder. A
// spelling a verb does not take (an older one, or -o where it writes a folder) is kept only to
// be refused with the right one (a usage error, exit 2), and hidden from --help.

#include <string>

#include <CLI/CLI.hpp>

namespace appear::cli {

void refuseOption(CLI::App* cmd, const std::string& names, const std::string& hint);

}  // namespace appear::cli
