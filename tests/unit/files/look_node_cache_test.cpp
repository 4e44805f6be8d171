// The look-node cache between processes: what is written reads back bit for bit under its id,
// and nothing else reads as anything: another id, a damaged or truncated file, a missing folder.
#include <appear/files/look_node_cache.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace appear::files {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("appear-look-nodes-" + name);
    fs::remove_all(d);
    return d;
}

LookTableNodes someNodes() {
    LookTableNodes n;
    n.size = 5;
    n.index = {0, 7, 124};
    n.value = {0.f, 1.f, -0.f, 0.1f, 1e-30f, 3.5f, 0.25f, 0.5f, 0.75f};
    return n;
}

TEST(LookNodeCache, WhatIsWrittenReadsBackBitForBitUnderItsIdOnly) {
    const fs::path d = freshFolder("round-trip") / "made" / "on write";
    const LookNodeCache cache = LookNodeCache::inFolder(d.string());
    const std::string id = "appear.manifold:abc:project:fwd:s0.7:table65";
    EXPECT_FALSE(cache.read(id));  // nothing kept yet, the folder does not even exist
    ASSERT_TRUE(cache.write(id, someNodes()));
    const auto back = cache.read(id);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->size, 5);
    EXPECT_EQ(back->index, someNodes().index);
    ASSERT_EQ(back->value.size(), 9u);
    EXPECT_TRUE(std::signbit(back->value[2]));  // -0 stays -0: bits, not text
    EXPECT_EQ(back->value, someNodes().value);
    EXPECT_FALSE(cache.read(id + "1"));  // a near-equal id (another strength) reads nothing
}

TEST(LookNodeCache, DamagedTruncatedOrForeignFilesReadAsNothing) {
    const fs::path d = freshFolder("damaged");
    const LookNodeCache cache = LookNodeCache::inFolder(d.string());
    const std::string id = "look";
    ASSERT_TRUE(cache.write(id, someNodes()));
    const std::string file = cache.fileFor(id);
    std::string bytes;
    {
        std::ifstream in(file, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    auto rewrite = [&](const std::string& b) { std::ofstream(file, std::ios::binary) << b; };
    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x10;
    rewrite(flipped);
    EXPECT_FALSE(cache.read(id));
    rewrite(bytes.substr(0, bytes.size() - 7));
    EXPECT_FALSE(cache.read(id));
    rewrite("not a cache file at all");
    EXPECT_FALSE(cache.read(id));
    rewrite(bytes);
    EXPECT_TRUE(cache.read(id));
}

TEST(LookNodeCache, AnUnwritableFolderSkipsTheWriteAndDisabledDoesNothing) {
    const fs::path d = freshFolder("unwritable");
    fs::create_directories(d);
    std::ofstream(d / "file") << "x";
    const LookNodeCache underAFile = LookNodeCache::inFolder((d / "file" / "cache").string());
    EXPECT_FALSE(underAFile.write("look", someNodes()));
    EXPECT_FALSE(underAFile.read("look"));
    const LookNodeCache off(false);
    EXPECT_FALSE(off.enabled());
    EXPECT_FALSE(off.write("look", someNodes()));
    EXPECT_FALSE(off.read("look"));
}

TEST(LookNodeCache, ItsFolderFollowsTheEnvironment) {
    // The process's own variables, put back afterwards.
    struct Saved {
        std::string name, value;
        bool set;
    };
    std::vector<Saved> saved;
    for (const char* name : {"APPEAR_CACHE_DIR", "XDG_CACHE_HOME", "HOME"}) {
        const char* v = std::getenv(name);
        saved.push_back({name, v ? v : "", v != nullptr});
    }
    ::setenv("APPEAR_CACHE_DIR", "/tmp/appear-cache-dir", 1);
    EXPECT_EQ(LookNodeCache().folder(), "/tmp/appear-cache-dir");
    ::unsetenv("APPEAR_CACHE_DIR");
    ::setenv("XDG_CACHE_HOME", "/tmp/xdg", 1);
    EXPECT_EQ(LookNodeCache().folder(), "/tmp/xdg/appear/look-nodes");
    ::unsetenv("XDG_CACHE_HOME");
    ::setenv("HOME", "/home/someone", 1);
    EXPECT_EQ(LookNodeCache().folder(), "/home/someone/.cache/appear/look-nodes");
    for (const Saved& s : saved)
        s.set ? ::setenv(s.name.c_str(), s.value.c_str(), 1) : ::unsetenv(s.name.c_str());
}

}  // namespace
}  // namespace appear::files
