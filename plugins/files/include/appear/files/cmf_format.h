#pragma once

#include <string>
#include <string_view>

#include <appear/manifold/manifold.h>

namespace appear::files {

// The .cmf colour manifold format, version 1 (specified in docs/cmf.md): a binary header, a
// JSON metadata block (class, method, source space, grid, parameters, provenance) and the grid
// as 16-bit coordinates and densities, delta-coded and deflated, closed by a CRC-32. A manifold
// round-trips bit for bit (Manifold holds exactly the 16-bit values the file stores).

constexpr int kCmfVersion = 1;

std::string encodeCmf(const Manifold& manifold);
// Parses a .cmf file's bytes. Throws InputError naming `what` (usually the path) and the
// problem for anything malformed: bad magic, unknown version or flags, sizes out of range,
// truncation, trailing bytes, a CRC mismatch, bad JSON or fields, a grid that does not inflate
// to its stated size.
Manifold decodeCmf(std::string_view bytes, const std::string& what = "cmf");

// File forms: written atomically; reading refuses files over 16 MiB before loading them.
void writeCmf(const std::string& path, const Manifold& manifold);
Manifold readCmf(const std::string& path);

}  // namespace appear::files
