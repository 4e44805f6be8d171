#include <appear/files/atomic_file.h>

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <appear/util/error.h>

namespace appear::files {

namespace fs = std::filesystem;

namespace {
fs::path parentFolder(const std::string& path) {
    const fs::path target(path);
    return target.has_parent_path() ? target.parent_path() : fs::path(".");
}
}  // namespace

void requireOutputFolder(const std::string& path) {
    std::error_code ec;
    if (!fs::is_directory(parentFolder(path), ec))
        throw InputError(path + ": cannot write: folder " + parentFolder(path).string() +
                         " does not exist");
}

std::string temporarySibling(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    return (parentFolder(path) / ("." + fs::path(path).filename().string() + ".tmp-" +
                                  std::to_string(::getpid()) + "-" + std::to_string(counter++)))
        .string();
}

namespace {

// Writes everything to fd; returns 0 or the errno of the failure.
int writeAll(int fd, std::string_view bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        done += size_t(n);
    }
    return 0;
}

}  // namespace

void writeFileAtomic(const std::string& path, std::string_view bytes) {
    std::error_code ec;
    if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) {
        const int fd = ::open(path.c_str(), O_WRONLY);
        if (fd < 0) throw InputError(path + ": cannot write: " + std::strerror(errno));
        const int err = writeAll(fd, bytes);
        ::close(fd);
        if (err) throw InputError(path + ": cannot write: " + std::strerror(err));
        return;
    }
    requireOutputFolder(path);
    const std::string tmp = temporarySibling(path);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0) throw InputError(path + ": cannot write: " + std::strerror(errno));
    int err = writeAll(fd, bytes);
    if (!err && ::fsync(fd) != 0) err = errno;
    if (::close(fd) != 0 && !err) err = errno;
    if (err) {
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot write: " + std::strerror(err));
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot move the finished file into place: " + ec.message());
    }
}

}  // namespace appear::files
