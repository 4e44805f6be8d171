#include <appear/files/output_guard.h>

#include <filesystem>
#include <system_error>

#include <appear/util/error.h>

namespace appear::files {

void requireNotAnInput(const std::string& output, const std::vector<std::string>& inputs,
                       bool inPlace) {
    if (inPlace) return;
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(output, ec)) return;
    for (const std::string& in : inputs) {
        if (fs::equivalent(output, in, ec))
            throw InputError(output +
                             ": refusing to overwrite an input file (write elsewhere: another "
                             "-o or --out-dir, or a --suffix)");
    }
}

}  // namespace appear::files
