#include <appear/files/chroma_file.h>

#include <cstring>

#include <functional>

#include <gtest/gtest.h>
#include <zlib.h>
#include <zstd.h>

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

void put(std::string& s, uint64_t v, int bytes) {
    for (int b = 0; b < bytes; ++b) s.push_back(char((v >> (8 * b)) & 0xff));
}
void putDouble(std::string& s, double v) {
    uint64_t u;
    std::memcpy(&u, &v, 8);
    put(s, u, 8);
}

// A file as versions 1-3 wrote it (docs/apc.md), built field by field from the specification:
// the header without the chroma step, the codes bit-packed LSB first, the payload deflated.
// Older releases left such files on disk, and the reader is held to them. `flags` as written.
std::string legacyApc(const files::ChromaFile& f, int version, uint16_t flags) {
    const ChromaCodes& c = f.codes;
    EXPECT_EQ(c.bits.chromaStep, 1) << "versions 1-3 code the chroma per pixel";
    std::string raw;
    for (float v : c.lightness) {
        uint32_t u;
        std::memcpy(&u, &v, 4);
        put(raw, u, 4);
    }
    if (!c.codebooks.empty()) {
        for (double v : c.codebooks.first.levels()) putDouble(raw, v);
        for (const auto& given : c.codebooks.given)
            for (const ScalarCodebook& cb : given)
                for (double v : cb.levels()) putDouble(raw, v);
    }
    for (int k = 0; k < kChromaCoordinates; ++k) {
        uint64_t acc = 0;
        int have = 0;
        for (uint16_t code : c.codes[k]) {
            acc |= uint64_t(code) << have, have += c.bitsOf(k);
            while (have >= 8) raw.push_back(char(acc & 0xff)), acc >>= 8, have -= 8;
        }
        if (have > 0) raw.push_back(char(acc & 0xff));
    }
    raw.append(f.alpha.begin(), f.alpha.end());
    uLongf size = compressBound(uLong(raw.size()));
    std::string packed(size, '\0');
    compress2(reinterpret_cast<Bytef*>(packed.data()), &size,
              reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 6);
    packed.resize(size);
    const std::string cmf = files::encodeCmf(f.manifold);
    std::string out =
        "\x89"
        "APC\r\n\x1a\n";
    put(out, uint64_t(version), 2), put(out, flags, 2);
    put(out, uint64_t(c.width), 4), put(out, uint64_t(c.height), 4);
    for (int k = 0; k < kChromaCoordinates; ++k) out.push_back(char(c.bitsOf(k)));
    for (int k = 0; k < kChromaCoordinates; ++k)
        putDouble(out, c.ranges.lo[k]), putDouble(out, c.ranges.hi[k]);
    put(out, cmf.size(), 4), out += cmf, put(out, packed.size(), 4), out += packed;
    put(out, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(out.data()), uInt(out.size()))), 4);
    return out;
}

uint32_t getU32(const std::string& s, size_t at) {
    uint32_t v = 0;
    for (int b = 0; b < 4; ++b) v |= uint32_t(uint8_t(s[at + size_t(b)])) << (8 * b);
    return v;
}

// A version 4 file with its payload's decompressed bytes changed by `edit`, compressed again and
// the checksum renewed: damage that only the payload's own checks can find.
std::string withRawPayload(const std::string& bytes,
                           const std::function<void(std::string&)>& edit) {
    const size_t cmfAt = 8 + 2 + 2 + 4 + 4 + 5 + 1 + 5 * 16;
    const size_t payloadAt = cmfAt + 4 + getU32(bytes, cmfAt) + 4;
    const std::string packed = bytes.substr(payloadAt, getU32(bytes, payloadAt - 4));
    std::string raw(ZSTD_getFrameContentSize(packed.data(), packed.size()), '\0');
    EXPECT_EQ(ZSTD_decompress(raw.data(), raw.size(), packed.data(), packed.size()), raw.size());
    edit(raw);
    std::string again(ZSTD_compressBound(raw.size()), '\0');
    again.resize(ZSTD_compress(again.data(), again.size(), raw.data(), raw.size(), 3));
    std::string out = bytes.substr(0, payloadAt - 4);
    put(out, again.size(), 4), out += again;
    put(out, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(out.data()), uInt(out.size()))), 4);
    return out;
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
    // Version 3 wrote the storage in flag bits 2-3 (half = 2); version 2 had no such bits.
    const files::ChromaFile v3 = files::decodeChromaFile(legacyApc(f, 3, 2 << 2), "v3.apc");
    EXPECT_EQ(v3.sourceType, "half");
    EXPECT_EQ(v3.codes.codes[kCodeT1], f.codes.codes[kCodeT1]);
    EXPECT_EQ(files::decodeChromaFile(legacyApc(f, 2, 0)).sourceType, "");
    EXPECT_TRUE(refusedFor(legacyApc(f, 2, 2 << 2), "unknown flags"));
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
    // A version 2 file with codebooks reads to the same codes; version 1 had none, so the flag is
    // refused there, and a plain version 1 file still reads.
    const files::ChromaFile v2 = files::decodeChromaFile(legacyApc(f, 2, 2), "v2.apc");
    EXPECT_EQ(v2.codes.codebooks.first.levels(), cb.first.levels());
    for (int k = 0; k < kChromaCoordinates; ++k) EXPECT_EQ(v2.codes.codes[k], f.codes.codes[k]);
    EXPECT_TRUE(refusedFor(legacyApc(f, 1, 2), "unknown flags"));
    files::ChromaFile plain = f;
    plain.codes = encodeChroma(img, coords, bits, {}, 1);
    EXPECT_NO_THROW((void)files::decodeChromaFile(legacyApc(plain, 1, 0), "old.apc"));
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
    future[8] = 5;
    EXPECT_TRUE(refused(future, "format version 5"));
    std::string flipped = good;
    flipped[good.size() - 20] ^= 0x55;
    EXPECT_TRUE(refused(flipped, "checksum mismatch"));
    EXPECT_TRUE(refused(good + "z", "unexpected bytes"));
    // Inside the payload: a residual wider than its coordinate's bits (t1 has 6; its plane
    // follows the 16 x 8 lightness floats) and payloads that decompress to another size.
    EXPECT_NO_THROW((void)files::decodeChromaFile(withRawPayload(good, [](std::string&) {})));
    EXPECT_TRUE(refused(withRawPayload(good, [](std::string& raw) { raw[4 * 16 * 8] = char(64); }),
                        "does not fit its 6 bits"));
    EXPECT_TRUE(refused(withRawPayload(good, [](std::string& raw) { raw.pop_back(); }),
                        "does not decompress"));
    EXPECT_TRUE(refused(withRawPayload(good, [](std::string& raw) { raw += "extra"; }),
                        "does not decompress"));
    // Codes that do not fit the image are refused on writing too.
    f.codes.codes[kCodeT1].pop_back();
    EXPECT_THROW(files::encodeChromaFile(f), InputError);
}

}  // namespace
}  // namespace appear
