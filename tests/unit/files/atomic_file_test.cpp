#include <appear/files/atomic_file.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear::files {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("appear-atomic-" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string contents(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(AtomicFile, PiecesAndSeeksBackLandInPlaceOnlyAtCommit) {
    // An encoder's pattern: a header left blank, the body, then the header written last.
    const fs::path d = freshFolder("pieces"), target = d / "out.bin";
    std::ofstream(target) << "old";
    {
        AtomicFile f(target.string());
        ASSERT_TRUE(f.writeAt("....", 4, 0));
        ASSERT_TRUE(f.writeAt("body", 4, 4));
        ASSERT_TRUE(f.writeAt("HEAD", 4, 0));
        EXPECT_EQ(f.size(), 8);
        EXPECT_FALSE(f.failed());
        EXPECT_EQ(contents(target), "old");  // untouched until commit
        f.commit();
    }
    EXPECT_EQ(contents(target), "HEADbody");
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(AtomicFile, WithoutCommitNothingIsLeftAndTheTargetIsUntouched) {
    const fs::path d = freshFolder("abandon"), target = d / "out.bin";
    std::ofstream(target) << "old";
    {
        AtomicFile f(target.string());
        ASSERT_TRUE(f.writeAt("new", 3, 0));
    }
    EXPECT_EQ(contents(target), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
    EXPECT_THROW(AtomicFile((d / "missing" / "x.bin").string()), InputError);
}

TEST(AtomicFile, AFullDeviceIsReportedWithItsReason) {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    AtomicFile f("/dev/full");
    EXPECT_FALSE(f.writeAt("x", 1, 0));
    EXPECT_TRUE(f.failed());
    try {
        f.commit();
        FAIL() << "commit accepted a failed write";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
    }
    AtomicFile g("/dev/null");  // a device is written in order: it cannot seek back
    EXPECT_TRUE(g.writeAt("ab", 2, 0));
    EXPECT_FALSE(g.writeAt("c", 1, 0));
}

}  // namespace
}  // namespace appear::files
