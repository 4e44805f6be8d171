#pragma once

// The fetched samples (scripts/fetch-samples) for tests that read real files, and a scratch
// folder per test.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace appear::test {

// The first file called `name` under $APPEAR_SAMPLES, or "" (not fetched, or no such sample).
inline std::string findSample(const std::string& name) {
    namespace fs = std::filesystem;
    const char* root = std::getenv("APPEAR_SAMPLES");
    std::error_code ec;
    if (!root || !fs::is_directory(root, ec)) return "";
    for (auto it = fs::recursive_directory_iterator(root, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->path().filename() == name) return it->path().string();
    return "";
}

// A folder of its own for the running test (prefix, pid, test name), made on construction and
// removed with everything in it on destruction.
class ScratchFolder {
  public:
    explicit ScratchFolder(const std::string& prefix)
        : m_dir(std::filesystem::temp_directory_path() /
                (prefix + "-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
        std::filesystem::create_directories(m_dir);
    }
    ~ScratchFolder() {
        std::error_code ec;
        std::filesystem::remove_all(m_dir, ec);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    const std::filesystem::path& path() const { return m_dir; }

  private:
    std::filesystem::path m_dir;
};

}  // namespace appear::test

// Declares `var` as the sample's path, or skips the test (reported as skipped, never passed).
#define NEED_SAMPLE(var, name)                                \
    const std::string var = ::appear::test::findSample(name); \
    if (var.empty()) GTEST_SKIP() << "sample " name " not fetched (scripts/fetch-samples)"
