#include <appear/files/look_node_cache.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <appear/files/atomic_file.h>
#include <appear/files/histogram_file.h>
#include <appear/util/error.h>

#include "byte_io.h"

namespace appear::files {

namespace {

constexpr std::string_view kSignature = "APPEARLN";
constexpr uint16_t kVersion = 1;
// A 129^3 table with every node evaluated, with room to spare.
constexpr size_t kMaxBytes = size_t(64) << 20;

std::string environment(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
}

std::string usualFolder() {
    if (std::string dir = environment("APPEAR_CACHE_DIR"); !dir.empty()) return dir;
    if (std::string xdg = environment("XDG_CACHE_HOME"); !xdg.empty())
        return xdg + "/appear/look-nodes";
    if (std::string home = environment("HOME"); !home.empty())
        return home + "/.cache/appear/look-nodes";
    return {};
}

// FNV-1a: file names only; the file holds the whole id, compared on reading.
uint64_t nameHash(const std::string& s) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}

std::string encode(const std::string& cacheId, const LookTableNodes& nodes) {
    using namespace detail;
    std::string out = openedFile(kSignature, kVersion, 0);
    putU32(out, uint32_t(cacheId.size()));
    out += cacheId;
    putU32(out, uint32_t(nodes.size));
    putU32(out, uint32_t(nodes.index.size()));
    for (uint32_t i : nodes.index) putU32(out, i);
    for (float v : nodes.value) {
        uint32_t bits;
        std::memcpy(&bits, &v, 4);
        putU32(out, bits);
    }
    closeFile(out);
    return out;
}

LookTableNodes decode(const std::string& bytes, const std::string& path,
                      const std::string& cacheId) {
    detail::Reader r(bytes, path);
    r.opening(kSignature, "a look-node cache file", kVersion);
    const uint32_t idLength = r.u32("id length");
    if (r.take(idLength, "id") != cacheId) r.fail("holds another look");
    LookTableNodes nodes;
    nodes.size = int(r.u32("size"));
    const uint32_t count = r.u32("count");
    if (size_t(count) * 16 > r.remaining()) r.fail("truncated (nodes)");
    nodes.index.resize(count);
    for (uint32_t& i : nodes.index) i = r.u32("index");
    nodes.value.resize(size_t(count) * 3);
    for (float& v : nodes.value) {
        const uint32_t bits = r.u32("value");
        std::memcpy(&v, &bits, 4);
    }
    r.checksum();
    return nodes;
}

}  // namespace

LookNodeCache::LookNodeCache(bool enabled) : m_folder(enabled ? usualFolder() : std::string()) {}

LookNodeCache LookNodeCache::inFolder(std::string folder) {
    LookNodeCache c(false);
    c.m_folder = std::move(folder);
    return c;
}

std::string LookNodeCache::fileFor(const std::string& cacheId) const {
    char name[32];
    std::snprintf(name, sizeof name, "%016" PRIx64 ".nodes", nameHash(cacheId));
    return m_folder + "/" + name;
}

std::optional<LookTableNodes> LookNodeCache::read(const std::string& cacheId) const {
    if (!enabled()) return std::nullopt;
    const std::string path = fileFor(cacheId);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    try {
        return decode(readSmallFile(path, kMaxBytes), path, cacheId);
    } catch (const InputError&) {
        return std::nullopt;  // damaged or foreign: the table is evaluated as without a cache
    }
}

bool LookNodeCache::write(const std::string& cacheId, const LookTableNodes& nodes) const {
    if (!enabled()) return false;
    std::error_code ec;
    std::filesystem::create_directories(m_folder, ec);
    if (ec) return false;
    try {
        writeFileAtomic(fileFor(cacheId), encode(cacheId, nodes));
        return true;
    } catch (const InputError&) {
        return false;
    }
}

}  // namespace appear::files
