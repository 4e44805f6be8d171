#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace appear::files {

// A file written atomically in pieces, for encoders that stream and seek back (an EXR's offset
// table): the bytes go to a temporary sibling with every write checked, commit() flushes it to
// disk (fsync) and renames it over the path, and a file destroyed without commit() removes its
// temporary, leaving the path untouched. An existing non-regular target (a device such as
// /dev/full, a pipe) is written directly and in order.
class AtomicFile {
  public:
    // Throws InputError naming `path` when the folder is missing or the file cannot be created.
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Writes `size` bytes at `offset`; false (the first error kept for commit) on failure.
    bool writeAt(const void* data, size_t size, int64_t offset);
    // Whether a write has failed (commit() then throws with the reason).
    bool failed() const { return m_error != 0; }
    // The furthest byte written so far.
    int64_t size() const { return m_size; }
    // fsync, close and rename; throws InputError naming the path with the first error.
    void commit();

  private:
    std::string m_path, m_temporary;  // m_temporary empty: writing the target directly
    int m_fd = -1;
    int m_error = 0;  // errno of the first failure
    int64_t m_size = 0;
    bool m_committed = false;
};

// Writes bytes to path atomically: a temporary sibling is written, flushed to disk (fsync) with
// every error checked, then renamed over path. On any failure (missing folder, permission, full
// disk) the temporary is removed and InputError names path and the reason; path is untouched.
// An existing non-regular target (a device such as /dev/full, a pipe) is written directly.
void writeFileAtomic(const std::string& path, std::string_view bytes);

// Throws InputError naming path unless the folder it would be written into exists.
void requireOutputFolder(const std::string& path);

// A fresh temporary name beside path (same folder, hidden, unique per process and call).
std::string temporarySibling(const std::string& path);

}  // namespace appear::files
