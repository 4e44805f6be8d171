#pragma once

// Filled radiance caches on disk (`appear render --caches-out`, read back by the VTK module):
// the .arc format, docs/radiance-cache-file.md. Little-endian: the shared 8-byte signature
// "\x89ARC\r\n\x1a\n", u16 version 1, u16 flags 0; u32 width w (4 .. 256), u32 count N (at most
// 2^24); per cache 12 f64 (position, normal, tangent, bitangent) and u32 triangle, u32 object;
// then N w² x 3 f32 radiances (the maps in ParaboloidGrid order, linear RGB) and N w² f32
// distances (+inf where a texel sees the environment); a CRC-32 of everything before it.
// The reader refuses, naming the file and the field (and the cache), anything the caches do
// not promise: a width or count out of range, non-unit or non-orthogonal frames, non-finite
// positions, negative or non-finite radiance, a distance that is not positive.

#include <string>

#include <appear/radiance/cache_fill.h>

namespace appear::files {

std::string encodeRadianceCaches(const RadianceCaches& caches);
RadianceCaches decodeRadianceCaches(const std::string& bytes,
                                    const std::string& what = "radiance caches");
void writeRadianceCaches(const std::string& path, const RadianceCaches& caches);
RadianceCaches readRadianceCaches(const std::string& path);

}  // namespace appear::files
