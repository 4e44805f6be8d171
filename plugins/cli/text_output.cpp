#include "text_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <appear/util/error.h>

namespace appear::cli {

namespace fs = std::filesystem;

void writeTextFileAtomic(const std::string& path, const std::string& text) {
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(path + ": cannot write: folder " + dir.string() + " does not exist");
    const std::string tmp =
        (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw InputError(path + ": cannot write: " + std::strerror(errno));
    const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const int writeErrno = errno;
    const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    const int flushErrno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!wrote || !flushed || !closed) {
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot write: " +
                         std::strerror(!wrote ? writeErrno : flushErrno));
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot move the finished file into place: " + ec.message());
    }
}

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
