#include <appear/files/chroma_file.h>

#include <gtest/gtest.h>
#include <zlib.h>

#include <appear/files/cmf_format.h>
#include <appear/manifold/reduce.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

namespace appear {
namespace {

Manifold curve(int dim = 1) {
    Histogram3 h(SourceSpace::Lab, 16);
    for (const auto& s : syntheticColours(SyntheticShape::Helix, 4000, true, 5))
        h.add(toSourceSpace(SourceSpace::Lab, s.rgb));
    ReductionParams p;
    p.method = ReductionMethod::Som;
    p.dim = dim;
    p.som.steps1D = p.som.steps2D = 200;
    return reduce(compactColors(h, DensityParams{}), p);
}

Image photo(int w, int h) {
    Image img(w, h, 3);
    Rng rng(9);
    for (float& v : img.values()) v = float(0.05 + 0.9 * rng.uniformDouble());
    return img;
}

TEST(ChromaFile, RoundTripsCodesRangesLightnessAndAlpha) {
    for (int lightness : {0, 9})
        for (int dim : {1, 2}) {
            files::ChromaFile f;
            f.manifold = curve(dim);
            ChromaBits bits;
            bits.lightness = lightness, bits.t[0] = 5, bits.t[1] = dim == 2 ? 3 : 0,
            bits.residual[0] = 7, bits.residual[1] = dim == 2 ? 2 : 1;
            f.codes = encodeChroma(photo(37, 23), ChromaCoordinates(f.manifold), bits, {}, 1);
            for (int i = 0; i < 37 * 23; ++i) f.alpha.push_back(uint8_t(i * 7));
            const std::string bytes = files::encodeChromaFile(f);
            const files::ChromaFile back = files::decodeChromaFile(bytes);
            EXPECT_TRUE(back.manifold == f.manifold);
            EXPECT_EQ(back.codes.width, 37);
            EXPECT_EQ(back.codes.lightness, f.codes.lightness);
            for (int k = 0; k < kChromaCoordinates; ++k) {
                EXPECT_EQ(back.codes.codes[k], f.codes.codes[k]) << k;
                EXPECT_EQ(back.codes.bitsOf(k), f.codes.bitsOf(k)) << k;
                EXPECT_EQ(back.codes.ranges.lo[k], f.codes.ranges.lo[k]) << k;
                EXPECT_EQ(back.codes.ranges.hi[k], f.codes.ranges.hi[k]) << k;
            }
            EXPECT_EQ(back.alpha, f.alpha);
            EXPECT_EQ(files::encodeChromaFile(back), bytes);
        }
}

// Rewrites the version field and the checksum, as an older writer would have written the file.
std::string withVersion(std::string bytes, char version) {
    bytes[8] = version;
    const uint32_t crc =
        uint32_t(crc32(0, reinterpret_cast<const Bytef*>(bytes.data()), uInt(bytes.size() - 4)));
    for (int b = 0; b < 4; ++b) bytes[bytes.size() - 4 + size_t(b)] = char((crc >> (8 * b)) & 0xff);
    return bytes;
}

bool refusedFor(const std::string& bytes, const std::string& reason) {
    try {
        (void)files::decodeChromaFile(bytes, "x.apc");
    } catch (const InputError& e) {
        return std::string(e.what()).find(reason) != std::string::npos &&
               std::string(e.what()).find("x.apc") == 0;
    }
    return false;
}

// The source's storage rides along, so decompress writes a 16-bit PNG back as 16-bit; a version 2
// file (before the field) reads as unknown, and the field's bits are refused there.
TEST(ChromaFile, TheSourcesStorageRoundTrips) {
    files::ChromaFile f;
    f.manifold = curve();
    f.codes = encodeChroma(photo(9, 7), ChromaCoordinates(f.manifold), ChromaBits{}, {}, 1);
    const std::pair<const char*, const char*> cases[] = {
        {"uint8", "uint8"}, {"uint16", "uint16"}, {"int16", "uint16"}, {"half", "half"},
        {"float", "float"}, {"double", "float"},  {"", "uint8"}};
    for (const auto& [given, kept] : cases) {
        f.sourceType = given;
        EXPECT_EQ(files::decodeChromaFile(files::encodeChromaFile(f)).sourceType, kept) << given;
    }
    f.sourceType = "uint8";
    EXPECT_EQ(files::decodeChromaFile(withVersion(files::encodeChromaFile(f), 2)).sourceType, "");
    f.sourceType = "half";
    EXPECT_TRUE(refusedFor(withVersion(files::encodeChromaFile(f), 2), "unknown flags"));
}

TEST(ChromaFile, TrainedCodebooksRoundTripAndDecodeTheSameImage) {
    files::ChromaFile f;
    f.manifold = curve();
    const ChromaCoordinates coords(f.manifold);
    ChromaBits bits;
    bits.t[0] = 4, bits.residual[0] = 3, bits.residual[1] = 1;
    const Image train = photo(40, 30), img = photo(21, 13);
    const ConditionalCodebooks cb =
        fitChromaCodebooks({train.view()}, {std::span<const uint8_t>{}}, coords, bits, 1);
    f.codes = encodeChromaTrained(img, coords, bits, cb, 1);
    const std::string bytes = files::encodeChromaFile(f);
    const files::ChromaFile back = files::decodeChromaFile(bytes);
    ASSERT_FALSE(back.codes.codebooks.empty());
    EXPECT_EQ(back.codes.codebooks.first.levels(), cb.first.levels());
    for (int g = 0; g < 3; ++g) {
        ASSERT_EQ(back.codes.codebooks.given[g].size(), cb.given[g].size()) << g;
        for (size_t k = 0; k < cb.given[g].size(); ++k)
            EXPECT_EQ(back.codes.codebooks.given[g][k].levels(), cb.given[g][k].levels());
    }
    const Image a = decodeChroma(f.codes, coords, 1), b = decodeChroma(back.codes, coords, 1);
    EXPECT_EQ(std::vector<float>(a.values().begin(), a.values().end()),
              std::vector<float>(b.values().begin(), b.values().end()));
    EXPECT_EQ(files::encodeChromaFile(back), bytes);
    // A version 1 file has no codebooks: the flag is refused there, and a plain file still reads.
    EXPECT_TRUE(refusedFor(withVersion(bytes, 1), "unknown flags"));
    files::ChromaFile plain = f;
    plain.codes = encodeChroma(img, coords, bits, {}, 1);
    EXPECT_NO_THROW(
        (void)files::decodeChromaFile(withVersion(files::encodeChromaFile(plain), 1), "old.apc"));
    // The reader builds each codebook through ScalarCodebook, which refuses levels that do not
    // ascend; codebooks that do not match the bits are refused on writing.
    files::ChromaFile bad = f;
    std::vector<double> levels = cb.first.levels();
    std::swap(levels.front(), levels.back());
    EXPECT_THROW(ScalarCodebook{levels}, InputError);
    bad.codes.codebooks.given[1].pop_back();
    EXPECT_THROW(files::encodeChromaFile(bad), InputError);
}

TEST(ChromaFile, DamageIsRefusedWithTheReason) {
    files::ChromaFile f;
    f.manifold = curve();
    f.codes = encodeChroma(photo(16, 8), ChromaCoordinates(f.manifold), ChromaBits{}, {}, 1);
    const std::string good = files::encodeChromaFile(f);
    auto refused = [](const std::string& bytes, const std::string& reason) {
        try {
            (void)files::decodeChromaFile(bytes, "x.apc");
        } catch (const InputError& e) {
            return std::string(e.what()).find(reason) != std::string::npos &&
                   std::string(e.what()).find("x.apc") == 0;
        }
        return false;
    };
    EXPECT_TRUE(refused(good.substr(0, good.size() - 9), "truncated"));
    EXPECT_TRUE(refused("PNG" + good, "bad signature"));
    std::string future = good;
    future[8] = 4;
    EXPECT_TRUE(refused(future, "format version 4"));
    std::string flipped = good;
    flipped[good.size() - 20] ^= 0x55;
    EXPECT_TRUE(refused(flipped, "checksum mismatch"));
    EXPECT_TRUE(refused(good + "z", "unexpected bytes"));
    // Codes that do not fit the image are refused on writing too.
    f.codes.codes[kCodeT1].pop_back();
    EXPECT_THROW(files::encodeChromaFile(f), InputError);
}

}  // namespace
}  // namespace appear
