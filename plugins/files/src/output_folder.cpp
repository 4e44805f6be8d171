#include <appear/files/output_folder.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <appear/files/atomic_file.h>
#include <appear/util/error.h>

namespace appear::files {

namespace fs = std::filesystem;

void prepareOutputFolder(const std::string& folder, const std::string& what) {
    const fs::path dir = folder.empty() ? fs::path(".") : fs::path(folder);
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        throw InputError(what + ": " + dir.string() + " exists and is not a folder");
    fs::create_directories(dir, ec);
    if (ec)
        throw InputError(what + ": cannot create the folder " + dir.string() + " (" + ec.message() +
                         ")");
    // Root ignores permission bits, and a read-only mount only shows on a write: try one.
    const std::string probe = temporarySibling((dir / "probe").string());
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0)
        throw InputError(what + ": cannot write in the folder " + dir.string() + " (" +
                         std::strerror(errno) + ")");
    ::close(fd);
    fs::remove(probe, ec);
}

void prepareOutputFile(const std::string& path, const std::string& what) {
    const fs::path parent = fs::path(path).parent_path();
    prepareOutputFolder(parent.empty() ? "." : parent.string(), what + " " + path);
}

}  // namespace appear::files
