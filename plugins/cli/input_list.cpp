#include "input_list.h"

#include <appear/files/file_name.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <appear/util/error.h>

#include "usage_error.h"

namespace appear::cli {

namespace fs = std::filesystem;

namespace {

bool isImageName(const fs::path& p, const std::vector<std::string>& extensions) {
    const std::string e = files::lowerExtension(p.string());
    const std::vector<std::string>& wanted = extensions.empty() ? imageExtensions() : extensions;
    return std::find(wanted.begin(), wanted.end(), e) != wanted.end();
}

void readList(const fs::path& list, std::vector<std::string>& out) {
    std::ifstream in(list);
    if (!in) throw InputError(list.string() + ": cannot open the list file");
    std::string line;
    size_t before = out.size();
    while (std::getline(in, line)) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
            line.pop_back();
        const size_t start = line.find_first_not_of(" \t");
        if (start == std::string::npos || line[start] == '#') continue;
        fs::path p = line.substr(start);
        if (p.is_relative()) p = list.parent_path() / p;
        out.push_back(p.string());
    }
    if (out.size() == before) throw InputError(list.string() + ": the list file names no inputs");
}

// "image files", or the extensions asked for ("files ending in .apc").
std::string describe(const std::vector<std::string>& extensions) {
    if (extensions.empty()) return "image files";
    std::string text = "files ending in ";
    for (size_t i = 0; i < extensions.size(); ++i) {
        if (i == 6) return text + ", ...";
        text += (i ? ", " : "") + extensions[i];
    }
    return text;
}

}  // namespace

const std::vector<std::string>& imageExtensions() {
    static const std::vector<std::string> extensions = {".png", ".jpg",  ".jpeg", ".tif", ".tiff",
                                                        ".exr", ".hdr",  ".bmp",  ".tga", ".ppm",
                                                        ".pfm", ".webp", ".gif",  ".dpx", ".psd"};
    return extensions;
}

std::vector<std::string> expandInputs(const std::vector<std::string>& args,
                                      const std::vector<std::string>& extensions) {
    std::vector<std::string> out;
    for (const std::string& a : args) {
        if (!a.empty() && a[0] == '@') {
            readList(a.substr(1), out);
            continue;
        }
        const fs::path p(a);
        std::error_code ec;
        if (!fs::exists(p, ec)) throw InputError(a + ": no such file or folder");
        if (fs::is_directory(p, ec)) {
            std::vector<std::string> files;
            for (const auto& e : fs::directory_iterator(p))
                if (e.is_regular_file() && isImageName(e.path(), extensions))
                    files.push_back(e.path().string());
            if (files.empty())
                throw InputError(a + ": the folder holds no " + describe(extensions));
            std::sort(files.begin(), files.end());
            out.insert(out.end(), files.begin(), files.end());
            continue;
        }
        const std::string ext = p.extension().string();
        if (ext == ".txt" || ext == ".lst") {
            readList(p, out);
            continue;
        }
        out.push_back(a);
    }
    if (out.empty()) throw InputError("no inputs given");
    return out;
}

Shard parseShard(const std::string& text) {
    const size_t slash = text.find('/');
    Shard s;
    try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        size_t used = 0;
        s.index = std::stoi(text.substr(0, slash), &used);
        if (used != slash) throw std::invalid_argument("index");
        const std::string n = text.substr(slash + 1);
        s.count = std::stoi(n, &used);
        if (used != n.size()) throw std::invalid_argument("count");
    } catch (const std::exception&) {
        throw UsageError("--shard '" + text + "': expected i/N, e.g. 0/8");
    }
    if (s.count < 1 || s.index < 0 || s.index >= s.count)
        throw UsageError("--shard '" + text + "': need 0 <= i < N");
    return s;
}

std::vector<size_t> shardIndices(size_t total, const Shard& shard) {
    std::vector<size_t> out;
    for (size_t i = size_t(shard.index); i < total; i += size_t(shard.count)) out.push_back(i);
    return out;
}

}  // namespace appear::cli
