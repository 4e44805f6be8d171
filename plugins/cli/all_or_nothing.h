#pragma once

// Several files written as one result (an edit and its sidecars, a subspace and its sheet, a
// family and its members): each is written atomically, and if any write fails, or the result is
// abandoned before commit(), the ones already written are removed, so a failure leaves nothing
// partial behind.

#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

namespace appear::cli {

class AllOrNothing {
  public:
    AllOrNothing() = default;
    AllOrNothing(const AllOrNothing&) = delete;
    AllOrNothing& operator=(const AllOrNothing&) = delete;
    ~AllOrNothing() {
        if (m_committed) return;
        std::error_code ec;
        for (const std::string& p : m_written) std::filesystem::remove(p, ec);
    }
    // Runs write(path), which writes the file atomically or throws; remembers it once written.
    void write(const std::string& path, const std::function<void(const std::string&)>& write) {
        write(path);
        m_written.push_back(path);
    }
    void commit() { m_committed = true; }
    const std::vector<std::string>& written() const { return m_written; }

  private:
    std::vector<std::string> m_written;
    bool m_committed = false;
};

}  // namespace appear::cli
