#include "batch_outputs.h"

#include <filesystem>
#include <map>

#include "usage_error.h"

namespace appear::cli {

namespace fs = std::filesystem;

namespace {

// The folder every input lies in (absolute, lexically normal): their parents' common prefix.
fs::path commonFolder(const std::vector<std::string>& inputs) {
    fs::path common;
    bool first = true;
    for (const std::string& in : inputs) {
        const fs::path parent = fs::absolute(in).lexically_normal().parent_path();
        if (first) {
            common = parent, first = false;
            continue;
        }
        fs::path shared;
        for (auto a = common.begin(), b = parent.begin(); a != common.end() && b != parent.end();
             ++a, ++b) {
            if (*a != *b) break;
            shared /= *a;
        }
        common = shared;
    }
    return common;
}

// The same file whatever the spelling (./x, a/../x): absolute and lexically normal.
std::string identity(const std::string& path) {
    return fs::absolute(path).lexically_normal().string();
}

}  // namespace

std::vector<std::string> outputPaths(const std::vector<std::string>& inputs,
                                     const OutputNaming& n) {
    if (!n.out.empty()) return std::vector<std::string>(inputs.size(), n.out);
    const fs::path common = n.keepFolders ? commonFolder(inputs) : fs::path();
    std::vector<std::string> outputs;
    std::map<std::string, size_t> writer;  // output identity -> the input that writes it
    for (size_t i = 0; i < inputs.size(); ++i) {
        const fs::path in(inputs[i]);
        fs::path folder(n.outDir);
        if (n.keepFolders)
            folder /= fs::absolute(in).lexically_normal().parent_path().lexically_relative(common);
        const std::string ext = n.extension.empty() ? in.extension().string() : n.extension;
        outputs.push_back(
            (folder / (in.stem().string() + n.suffix + ext)).lexically_normal().string());
        const auto [at, fresh] = writer.emplace(identity(outputs.back()), i);
        if (fresh) continue;
        const std::string& other = inputs[at->second];
        const bool apart = fs::absolute(other).lexically_normal().parent_path() !=
                           fs::absolute(in).lexically_normal().parent_path();
        throw UsageError(other + " and " + inputs[i] + " would both be written to " +
                         outputs.back() +
                         (apart && !n.keepFolders
                              ? "; --keep-folders keeps the inputs' folders apart under --out-dir"
                              : "; give them different names, or run them separately with "
                                "different --suffix"));
    }
    return outputs;
}

}  // namespace appear::cli
