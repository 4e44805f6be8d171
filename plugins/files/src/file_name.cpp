#include <appear/files/file_name.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace appear::files {

std::string lowerExtension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}

}  // namespace appear::files
