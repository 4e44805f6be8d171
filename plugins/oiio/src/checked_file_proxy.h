#pragma once

// An OpenImageIO output proxy onto an AtomicFile: the encoder streams (and seeks back) into a
// temporary sibling with every write checked, and the file is renamed into place only when the
// caller commits. OIIO's own writers do not all report a short write (its PNG writer truncates
// silently on a full disk); here a failed write is kept and reported by commit(). Private to
// plugins/oiio.

#include <string>

#include <OpenImageIO/filesystem.h>

#include <appear/files/atomic_file.h>

namespace appear::oiio::detail {

class CheckedFileProxy final : public OIIO::Filesystem::IOProxy {
  public:
    explicit CheckedFileProxy(const std::string& path) : IOProxy(path, Write), m_file(path) {}
    const char* proxytype() const override { return "appear-checked-file"; }
    size_t write(const void* buf, size_t size) override {
        if (!m_file.writeAt(buf, size, m_pos)) return 0;
        m_pos += int64_t(size);
        return size;
    }
    size_t pwrite(const void* buf, size_t size, int64_t offset) override {
        return m_file.writeAt(buf, size, offset) ? size : 0;
    }
    size_t size() const override { return size_t(m_file.size()); }
    bool failed() const { return m_file.failed(); }
    // fsync and rename into place; throws InputError naming the path with the first error.
    void commit() { m_file.commit(); }

  private:
    files::AtomicFile m_file;
};

}  // namespace appear::oiio::detail
