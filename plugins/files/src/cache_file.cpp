#include <appear/files/cache_file.h>

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include <appear/files/atomic_file.h>
#include <appear/files/histogram_file.h>
#include <appear/util/error.h>

#include "byte_io.h"

namespace appear::files {
namespace {

using detail::putF64;
using detail::putU32;
using detail::Reader;

constexpr char kSignature[8] = {'\x89', 'A', 'R', 'C', '\r', '\n', '\x1a', '\n'};
constexpr uint16_t kVersion = 1;
constexpr uint32_t kMaxCount = 1u << 24;
constexpr size_t kMaxFile = size_t(16) << 30;

void putVec(std::string& s, const glm::dvec3& v) {
    for (int k = 0; k < 3; ++k) putF64(s, v[k]);
}

void putFloats(std::string& s, const BulkVector<float>& v) {
    const size_t at = s.size();
    s.resize(at + v.size() * 4);
    for (size_t i = 0; i < v.size(); ++i) {
        uint32_t u;
        std::memcpy(&u, &v[i], 4);
        for (int b = 0; b < 4; ++b) s[at + 4 * i + size_t(b)] = char((u >> (8 * b)) & 0xff);
    }
}

void takeFloats(Reader& r, BulkVector<float>& v, size_t n, const char* field) {
    const std::string_view bytes = r.take(n * 4, field);
    v.resize(n);
    for (size_t i = 0; i < n; ++i) {
        uint32_t u = 0;
        for (int b = 0; b < 4; ++b) u |= uint32_t(uint8_t(bytes[4 * i + size_t(b)])) << (8 * b);
        std::memcpy(&v[i], &u, 4);
    }
}

glm::dvec3 takeVec(Reader& r, const char* field) {
    glm::dvec3 v;
    for (int k = 0; k < 3; ++k) v[k] = r.f64(field);
    return v;
}

bool unit(const glm::dvec3& v) {
    return std::isfinite(v.x + v.y + v.z) && std::abs(glm::length(v) - 1) < 1e-6;
}

}  // namespace

std::string encodeRadianceCaches(const RadianceCaches& c) {
    std::string out = detail::openedFile(std::string_view(kSignature, 8), kVersion, 0);
    putU32(out, uint32_t(c.width));
    putU32(out, uint32_t(c.count()));
    for (size_t i = 0; i < c.count(); ++i) {
        putVec(out, c.points[i].position), putVec(out, c.points[i].normal);
        putVec(out, c.tangents[i]), putVec(out, c.bitangents[i]);
        putU32(out, c.points[i].triangle), putU32(out, uint32_t(c.points[i].object));
    }
    putFloats(out, c.radiance);
    putFloats(out, c.distance);
    detail::closeFile(out);
    return out;
}

RadianceCaches decodeRadianceCaches(const std::string& bytes, const std::string& what) {
    Reader r(bytes, what);
    if (r.opening(std::string_view(kSignature, 8), "a radiance cache file (.arc)", kVersion) != 0)
        r.fail("unknown flags");
    RadianceCaches c;
    const uint32_t w = r.u32("width"), n = r.u32("count");
    if (w < 4 || w > 256) r.fail("map width " + std::to_string(w) + " outside [4, 256]");
    if (n > kMaxCount) r.fail("count " + std::to_string(n) + " above 2^24");
    c.width = int(w);
    const size_t texels = size_t(w) * w;
    // The size is known before any allocation: a short file fails here, not after a huge one.
    const size_t need = size_t(n) * (96 + 8 + texels * 16) + 4;
    if (r.remaining() != need)
        r.fail("size does not match " + std::to_string(n) + " caches of " + std::to_string(w) +
               "² texels (" + std::to_string(r.remaining()) + " bytes left, " +
               std::to_string(need) + " expected)");
    c.points.resize(n), c.tangents.resize(n), c.bitangents.resize(n);
    for (size_t i = 0; i < n; ++i) {
        CachePoint& p = c.points[i];
        p.position = takeVec(r, "position"), p.normal = takeVec(r, "normal");
        c.tangents[i] = takeVec(r, "tangent"), c.bitangents[i] = takeVec(r, "bitangent");
        p.triangle = r.u32("triangle");
        p.object = int(r.u32("object"));
        const std::string at = "cache " + std::to_string(i) + ": ";
        if (!std::isfinite(p.position.x + p.position.y + p.position.z))
            r.fail(at + "position is not finite");
        if (!unit(p.normal) || !unit(c.tangents[i]) || !unit(c.bitangents[i]) ||
            std::abs(glm::dot(p.normal, c.tangents[i])) > 1e-6 ||
            std::abs(glm::dot(p.normal, c.bitangents[i])) > 1e-6 ||
            std::abs(glm::dot(c.tangents[i], c.bitangents[i])) > 1e-6)
            r.fail(at + "its frame (normal, tangent, bitangent) is not orthonormal");
    }
    takeFloats(r, c.radiance, size_t(n) * texels * 3, "radiance");
    takeFloats(r, c.distance, size_t(n) * texels, "distance");
    for (size_t k = 0; k < c.radiance.size(); ++k)
        if (!(c.radiance[k] >= 0) || !std::isfinite(c.radiance[k]))
            r.fail("cache " + std::to_string(k / (texels * 3)) +
                   ": a radiance that is negative or not finite");
    for (size_t k = 0; k < c.distance.size(); ++k)
        if (!(c.distance[k] > 0))
            r.fail("cache " + std::to_string(k / texels) + ": a distance that is not positive");
    r.checksum();
    return c;
}

void writeRadianceCaches(const std::string& path, const RadianceCaches& caches) {
    writeFileAtomic(path, encodeRadianceCaches(caches));
}

RadianceCaches readRadianceCaches(const std::string& path) {
    return decodeRadianceCaches(readSmallFile(path, kMaxFile), path);
}

}  // namespace appear::files
