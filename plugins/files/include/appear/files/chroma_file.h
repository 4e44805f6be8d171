#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <appear/manifold/compression.h>
#include <appear/manifold/manifold.h>

namespace appear::files {

// The .apc compressed-chroma format, version 4 (specified in docs/apc.md): the codes of
// encodeChroma or encodeChromaTrained, the manifold that decodes them (embedded, as .cmf bytes,
// so a file decodes on its own), the trained codebooks if any, an optional 8-bit alpha and the
// source image's storage. Each coordinate's codes are stored as their prediction residuals
// (plane_prediction.h) and the payload is compressed with zstd; a CRC-32 covers the file.
// Versions 1-3 (bit-packed codes, deflated; 1 without codebooks, 2 without the storage) are still
// read.
constexpr int kApcVersion = 4;

struct ChromaFile {
    ChromaCodes codes;
    Manifold manifold;
    std::vector<uint8_t> alpha;  // empty, or one byte per pixel (0..255)
    // The source's per-channel storage, so decoding writes the image as it came: "uint8",
    // "uint16", "half" or "float" (written from any OIIO type name: int16 and uint32 as uint16,
    // double as float, others as uint8); "" when unknown (a version 1 or 2 file).
    std::string sourceType;
};

// zstd's level for the payload, 1..22: 19 is within 1-2% of 22's size at two thirds of its time,
// and a quarter smaller than 9 (docs/apc.md has the measurements).
constexpr int kDefaultZstdLevel = 19;
constexpr int kMaxZstdLevel = 22;

// Throws InputError for a level outside 1..kMaxZstdLevel or codes that do not fit the header.
std::string encodeChromaFile(const ChromaFile& file, int zstdLevel = kDefaultZstdLevel);
// Parses an .apc file's bytes. Throws InputError naming `what` (usually the path) and the
// problem: bad signature, unsupported version, truncation, sizes that disagree, bad bit widths
// or ranges, a damaged embedded manifold, a checksum mismatch.
ChromaFile decodeChromaFile(std::string_view bytes, const std::string& what = "apc");

// Atomic write (nothing partial is ever left), and read of a whole file.
void writeChromaFile(const std::string& path, const ChromaFile& file,
                     int zstdLevel = kDefaultZstdLevel);
ChromaFile readChromaFile(const std::string& path);

}  // namespace appear::files
