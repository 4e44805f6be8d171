#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include <appear/files/cache_file.h>
#include <appear/util/error.h>

#include <zlib.h>

namespace appear {
namespace {

// Two caches of 4² texels with distinct values everywhere, one texel seeing the sky.
RadianceCaches sample() {
    RadianceCaches c;
    c.width = 4;
    c.points.resize(2);
    c.points[0].position = {1, 2, 3}, c.points[0].normal = {0, 0, 1};
    c.points[0].triangle = 7, c.points[0].object = 1;
    c.points[1].position = {-0.5, 0.25, 1e3}, c.points[1].normal = {0, 1, 0};
    c.points[1].triangle = 9, c.points[1].object = 0;
    c.tangents = {{1, 0, 0}, {0, 0, 1}}, c.bitangents = {{0, 1, 0}, {1, 0, 0}};
    for (size_t k = 0; k < 2 * 16 * 3; ++k) c.radiance.push_back(float(k) * 0.125f);
    for (size_t k = 0; k < 2 * 16; ++k) c.distance.push_back(1.0f + float(k));
    c.distance[5] = std::numeric_limits<float>::infinity();
    return c;
}

bool refused(const std::string& bytes, const std::string& reason) {
    try {
        (void)files::decodeRadianceCaches(bytes, "x.arc");
    } catch (const InputError& e) {
        return std::string(e.what()).find(reason) != std::string::npos &&
               std::string(e.what()).find("x.arc") == 0;
    }
    return false;
}

// The bytes with the float at `offset` replaced and the checksum redone, as a writer with a bug
// would leave them: the reader's own checks, not the checksum, must refuse them.
std::string withFloat(std::string bytes, size_t offset, float v) {
    std::memcpy(&bytes[offset], &v, 4);
    bytes.resize(bytes.size() - 4);
    const uint32_t crc =
        uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), uInt(bytes.size())));
    for (int i = 0; i < 4; ++i) bytes.push_back(char((crc >> (8 * i)) & 0xff));
    return bytes;
}

constexpr size_t kHeader = 8 + 2 + 2 + 4 + 4, kPerCache = 96 + 8;

}  // namespace

TEST(RadianceCacheFile, RoundTripsExactly) {
    const RadianceCaches c = sample();
    const RadianceCaches d = files::decodeRadianceCaches(files::encodeRadianceCaches(c));
    ASSERT_EQ(d.width, 4);
    ASSERT_EQ(d.count(), 2u);
    EXPECT_EQ(d.points[1].position, c.points[1].position);
    EXPECT_EQ(d.points[0].triangle, 7u);
    EXPECT_EQ(d.points[0].object, 1);
    EXPECT_EQ(d.tangents[1], c.tangents[1]);
    EXPECT_EQ(d.radiance, c.radiance);
    EXPECT_EQ(d.distance, c.distance);
}

TEST(RadianceCacheFile, RefusesDamagedTruncatedAndImpossibleFiles) {
    const std::string good = files::encodeRadianceCaches(sample());
    EXPECT_TRUE(refused("hello", "bad signature"));
    EXPECT_TRUE(refused(good.substr(0, good.size() - 9), "size does not match"));
    std::string flipped = good;
    flipped[kHeader + 3] ^= 1;
    EXPECT_TRUE(refused(flipped, "checksum"));
    const size_t radiance = kHeader + 2 * kPerCache, distance = radiance + 2 * 16 * 3 * 4;
    EXPECT_TRUE(refused(withFloat(good, radiance + 4 * 17, std::nanf("")), "cache 0: a radiance"));
    EXPECT_TRUE(refused(withFloat(good, radiance + 4 * 60, -1.0f), "cache 1: a radiance"));
    EXPECT_TRUE(refused(withFloat(good, distance + 4 * 3, 0.0f), "cache 0: a distance"));
    RadianceCaches skew = sample();
    skew.tangents[1] = {0, 1, 0};  // along the normal
    EXPECT_TRUE(refused(files::encodeRadianceCaches(skew), "cache 1: its frame"));
    RadianceCaches wide = sample();
    wide.width = 2;
    wide.radiance.resize(2 * 4 * 3), wide.distance.resize(2 * 4);
    EXPECT_TRUE(refused(files::encodeRadianceCaches(wide), "map width 2"));
}

}  // namespace appear
