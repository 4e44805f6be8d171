#pragma once

// Zstandard compression of a file's payload (the .apc codec's entropy coder, docs/apc.md):
// private to plugins/files.

#include <cstdint>
#include <string>
#include <string_view>

#include <zstd.h>

#include <appear/util/error.h>

namespace appear::files::detail {

// One zstd frame holding `raw`, with its size in the frame header; throws InputError naming
// `what` on failure.
inline std::string zstdBytes(std::string_view raw, int level, const std::string& what) {
    std::string packed(ZSTD_compressBound(raw.size()), '\0');
    const size_t got = ZSTD_compress(packed.data(), packed.size(), raw.data(), raw.size(), level);
    if (ZSTD_isError(got))
        throw InputError(what + ": compression failed (" + ZSTD_getErrorName(got) + ")");
    packed.resize(got);
    return packed;
}

// The most a zstd frame expands: a block of up to 128 KiB coded as one repeated byte takes
// 4 bytes (32768:1). A frame claiming more than this for its size is damaged, and is refused
// before anything is allocated for it.
constexpr size_t kZstdMaxRatio = 32768;

// Decompresses a single frame into exactly `size` bytes; false when the frame is damaged, is not
// one whole frame, does not declare its size, or holds another size.
inline bool unzstdExact(std::string_view packed, size_t size, std::string& raw) {
    if (size > kZstdMaxRatio * packed.size() + 64) return false;
    if (ZSTD_findFrameCompressedSize(packed.data(), packed.size()) != packed.size()) return false;
    const unsigned long long declared = ZSTD_getFrameContentSize(packed.data(), packed.size());
    if (declared != uint64_t(size)) return false;  // also the error and unknown-size codes
    raw.assign(size, '\0');
    const size_t got = ZSTD_decompress(raw.data(), raw.size(), packed.data(), packed.size());
    return !ZSTD_isError(got) && got == size;
}

}  // namespace appear::files::detail
