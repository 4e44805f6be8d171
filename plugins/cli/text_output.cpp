#include "text_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <appear/util/error.h>

namespace appear::cli {

namespace fs = std::filesystem;

void makeOutputFolder(const std::string& path) {
    std::error_code ec;
    fs::create_directories(path, ec);
    if (ec || !fs::is_directory(path, ec))
        throw InputError(path + ": cannot create the output folder: " +
                         (ec ? ec.message() : std::string("not a folder")));
    if (::access(path.c_str(), W_OK) != 0)
        throw InputError(path + ": the output folder is not writable");
}

}  // namespace appear::cli
