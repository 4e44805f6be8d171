#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <appear/manifold/compression.h>
#include <appear/manifold/manifold.h>

namespace appear::files {

// The .apc compressed-chroma format, version 2 (specified in docs/apc.md): the codes of
// encodeChroma or encodeChromaTrained, the manifold that decodes them (embedded, as .cmf bytes,
// so a file decodes on its own), the trained codebooks if any, and an optional 8-bit alpha. The
// codes are bit-packed at their nominal widths and the payload deflated; a CRC-32 covers the
// file. Version 1 files (no codebooks) are still read.
constexpr int kApcVersion = 2;

struct ChromaFile {
    ChromaCodes codes;
    Manifold manifold;
    std::vector<uint8_t> alpha;  // empty, or one byte per pixel (0..255)
};

std::string encodeChromaFile(const ChromaFile& file);
// Parses an .apc file's bytes. Throws InputError naming `what` (usually the path) and the
// problem: bad signature, unsupported version, truncation, sizes that disagree, bad bit widths
// or ranges, a damaged embedded manifold, a checksum mismatch.
ChromaFile decodeChromaFile(std::string_view bytes, const std::string& what = "apc");

// Atomic write (nothing partial is ever left), and read of a whole file.
void writeChromaFile(const std::string& path, const ChromaFile& file);
ChromaFile readChromaFile(const std::string& path);

}  // namespace appear::files
