#include <appear/files/atomic_file.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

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

// Writes everything to fd at offset (or, for a non-regular target, in order); returns 0 or the
// errno of the failure.
int writeAll(int fd, const char* bytes, size_t size, int64_t offset, bool sequential) {
    size_t done = 0;
    while (done < size) {
        const ssize_t n =
            sequential ? ::write(fd, bytes + done, size - done)
                       : ::pwrite(fd, bytes + done, size - done, off_t(offset + int64_t(done)));
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        if (n == 0) return EIO;  // no progress: do not spin
        done += size_t(n);
    }
    return 0;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : m_path(std::move(path)) {
    std::error_code ec;
    if (fs::exists(m_path, ec) && !fs::is_regular_file(m_path, ec)) {
        m_fd = ::open(m_path.c_str(), O_WRONLY);
    } else {
        requireOutputFolder(m_path);
        m_temporary = temporarySibling(m_path);
        m_fd = ::open(m_temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    }
    if (m_fd < 0) throw InputError(m_path + ": cannot write: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (m_fd >= 0) ::close(m_fd);
    std::error_code ec;
    if (!m_committed && !m_temporary.empty()) fs::remove(m_temporary, ec);
}

bool AtomicFile::writeAt(const void* data, size_t size, int64_t offset) {
    if (m_error) return false;
    const bool sequential = m_temporary.empty();
    if (sequential && offset != m_size) m_error = ESPIPE;  // a device cannot seek back
    if (!m_error)
        m_error = writeAll(m_fd, static_cast<const char*>(data), size, offset, sequential);
    if (m_error) return false;
    m_size = std::max(m_size, offset + int64_t(size));
    return true;
}

void AtomicFile::commit() {
    int err = m_error;
    if (!err && !m_temporary.empty() && ::fsync(m_fd) != 0) err = errno;
    if (::close(m_fd) != 0 && !err) err = errno;
    m_fd = -1;
    if (err) throw InputError(m_path + ": cannot write: " + std::strerror(err));
    if (m_temporary.empty()) {
        m_committed = true;
        return;
    }
    std::error_code ec;
    fs::rename(m_temporary, m_path, ec);
    if (ec)
        throw InputError(m_path + ": cannot move the finished file into place: " + ec.message());
    m_committed = true;
}

void writeFileAtomic(const std::string& path, std::string_view bytes) {
    AtomicFile file(path);
    file.writeAt(bytes.data(), bytes.size(), 0);
    file.commit();
}

}  // namespace appear::files
