#include <appear/files/chroma_file.h>

#include <cmath>
#include <cstring>

#include <appear/files/atomic_file.h>
#include <appear/files/cmf_format.h>
#include <appear/files/histogram_file.h>
#include <appear/files/storage_type.h>
#include <appear/image/plane_prediction.h>
#include <appear/util/error.h>

#include "byte_io.h"
#include "zstd_bytes.h"

namespace appear::files {

namespace {

using detail::crcOf;
using detail::putF64;
using detail::putU16;
using detail::putU32;
using detail::Reader;

constexpr char kMagic[8] = {'\x89', 'A', 'P', 'C', '\r', '\n', '\x1a', '\n'};
constexpr uint16_t kFlagAlpha = 1;
constexpr uint16_t kFlagCodebooks = 2;  // version 2: trained codebooks in the payload
// Version 3: bits 2-3 hold the source's storage (kSourceTypes' index).
constexpr int kSourceTypeShift = 2;
constexpr uint16_t kSourceTypeMask = 3 << kSourceTypeShift;
constexpr const char* kSourceTypes[4] = {"uint8", "uint16", "half", "float"};

uint16_t sourceTypeCode(const std::string& t) {
    const std::string kept = writtenStorage(t);
    for (uint16_t k = 1; k < 4; ++k)
        if (kept == kSourceTypes[k]) return k;
    return 0;  // uint8, or unknown
}
constexpr size_t kMaxCodebookLevels = size_t(1) << 22;  // 32 MB of levels
constexpr uint32_t kMaxSide = 65536;
constexpr uint64_t kMaxPixels = uint64_t(1) << 28;  // 268 MPixel
constexpr size_t kMaxFile = size_t(4) << 30;

// Versions 1-3: bits of the codes, LSB first, each code `bits` wide, padded to a whole byte.
void unpackCodes(std::string_view in, size_t& pos, std::vector<uint16_t>& codes, size_t n,
                 int bits) {
    codes.resize(n);
    uint64_t acc = 0;
    int have = 0;
    const uint64_t mask = (uint64_t(1) << bits) - 1;
    for (size_t i = 0; i < n; ++i) {
        while (have < bits) acc |= uint64_t(uint8_t(in[pos++])) << have, have += 8;
        codes[i] = uint16_t(acc & mask);
        acc >>= bits, have -= bits;
    }
}

size_t packedBytes(size_t n, int bits) {
    return (n * size_t(bits) + 7) / 8;
}

// The dependent coordinates of trained codebooks, in ConditionalCodebooks::given order.
constexpr int kGivenCoordinate[3] = {kCodeT2, kCodeResidual0, kCodeResidual1};

// Levels of trained codebooks for these bits: 2^t1 for t1, and 2^t1 x 2^b for each dependent
// coordinate with b > 0 bits. Saturates rather than overflows.
size_t codebookLevels(const ChromaBits& bits) {
    const size_t first = size_t(1) << bits.t[0];
    size_t n = first;
    for (int k : kGivenCoordinate)
        if (bits.of(k) > 0) n += first << bits.of(k);
    return n;
}

// Bytes of one coordinate's codes in the payload: version 4 stores each code (its prediction
// residual) in one byte up to 8 bits and two above; versions 1-3 bit-pack them.
size_t codeBytes(const ChromaCodes& c, int k, int version) {
    const size_t n = c.samplesOf(k);
    return version >= 4 ? n * (c.bitsOf(k) <= 8 ? 1 : 2) : packedBytes(n, c.bitsOf(k));
}

// The payload's exact size for these settings: lightness floats, codebook levels (doubles),
// codes, alpha bytes.
size_t payloadSize(const ChromaCodes& c, bool alpha, bool codebooks, int version) {
    const size_t n = size_t(c.width) * size_t(c.height);
    size_t s = c.bits.lightness == 0 ? 4 * n : 0;
    if (codebooks) s += 8 * codebookLevels(c.bits);
    for (int k = 0; k < kChromaCoordinates; ++k)
        if (c.bitsOf(k) > 0) s += codeBytes(c, k, version);
    return s + (alpha ? n : 0);
}

// Version 4's plane of one coordinate: the prediction residuals (plane_prediction.h) over its
// grid, low bytes first, then the high bytes if the codes are wider than 8 bits. Grouping the
// bytes by significance keeps each run's statistics apart for the entropy coder.
void putPlane(std::string& out, const ChromaCodes& c, int k) {
    const std::vector<uint16_t> r =
        predictionResiduals(c.codes[k], c.gridWidthOf(k), c.gridHeightOf(k), c.bitsOf(k));
    for (uint16_t v : r) out.push_back(char(v & 0xff));
    if (c.bitsOf(k) > 8)
        for (uint16_t v : r) out.push_back(char(v >> 8));
}

// The inverse; codesFromResiduals refuses a residual that does not fit the coordinate's bits
// (damage).
void takePlane(std::string_view in, size_t& pos, ChromaCodes& c, int k) {
    const size_t n = c.samplesOf(k);
    std::vector<uint16_t> r(n);
    for (size_t i = 0; i < n; ++i) r[i] = uint8_t(in[pos + i]);
    pos += n;
    if (c.bitsOf(k) > 8) {
        for (size_t i = 0; i < n; ++i) r[i] = uint16_t(r[i] | (uint8_t(in[pos + i]) << 8));
        pos += n;
    }
    c.codes[k] = codesFromResiduals(r, c.gridWidthOf(k), c.gridHeightOf(k), c.bitsOf(k));
}

}  // namespace

std::string encodeChromaFile(const ChromaFile& f, int zstdLevel) {
    const ChromaCodes& c = f.codes;
    const size_t n = size_t(c.width) * size_t(c.height);
    if (c.width <= 0 || c.height <= 0 || uint32_t(c.width) > kMaxSide ||
        uint32_t(c.height) > kMaxSide || n > kMaxPixels)
        throw InputError("apc: the image size " + std::to_string(c.width) + "x" +
                         std::to_string(c.height) + " is not supported");
    c.bits.validate(f.manifold.dim());
    if (!f.alpha.empty() && f.alpha.size() != n)
        throw InputError("apc: the alpha does not match the image size");
    const bool trained = !c.codebooks.empty();
    if (trained && codebookLevels(c.bits) > kMaxCodebookLevels)
        throw InputError("apc: trained codebooks of " + std::to_string(codebookLevels(c.bits)) +
                         " levels are more than a file holds");
    std::string raw;
    raw.reserve(payloadSize(c, !f.alpha.empty(), trained, kApcVersion));
    if (c.bits.lightness == 0) {
        if (c.lightness.size() != n)
            throw InputError("apc: the lightness does not match the image size");
        for (float v : c.lightness) {
            uint32_t u;
            std::memcpy(&u, &v, 4);
            putU32(raw, u);
        }
    }
    if (trained) {
        checkChromaCodebooks(c.codebooks, c.bits);
        auto put = [&](const ScalarCodebook& cb) {
            for (double v : cb.levels()) putF64(raw, v);
        };
        put(c.codebooks.first);
        for (const auto& given :
             c.codebooks.given)  // in kGivenCoordinate order; none for a 0-bit one
            for (const ScalarCodebook& cb : given) put(cb);
    }
    for (int k = 0; k < kChromaCoordinates; ++k) {
        if (c.bitsOf(k) == 0) continue;
        if (c.codes[k].size() != c.samplesOf(k))
            throw InputError("apc: the codes do not match the image size");
        putPlane(raw, c, k);
    }
    raw.append(reinterpret_cast<const char*>(f.alpha.data()), f.alpha.size());

    if (zstdLevel < 1 || zstdLevel > kMaxZstdLevel)
        throw InputError("apc: the zstd level must be 1.." + std::to_string(kMaxZstdLevel) +
                         ", got " + std::to_string(zstdLevel));
    const std::string packed = detail::zstdBytes(raw, zstdLevel, "apc");

    const std::string cmf = encodeCmf(f.manifold);
    const uint16_t flags =
        uint16_t((f.alpha.empty() ? 0 : kFlagAlpha) | (trained ? kFlagCodebooks : 0) |
                 (sourceTypeCode(f.sourceType) << kSourceTypeShift));
    std::string out =
        detail::openedFile(std::string_view(kMagic, sizeof kMagic), uint16_t(kApcVersion), flags);
    putU32(out, uint32_t(c.width)), putU32(out, uint32_t(c.height));
    for (int k = 0; k < kChromaCoordinates; ++k) out.push_back(char(c.bitsOf(k)));
    out.push_back(char(c.bits.chromaStep));
    for (int k = 0; k < kChromaCoordinates; ++k)
        putF64(out, c.ranges.lo[k]), putF64(out, c.ranges.hi[k]);
    putU32(out, uint32_t(cmf.size()));
    out += cmf;
    putU32(out, uint32_t(packed.size()));
    out += packed;
    detail::closeFile(out);
    return out;
}

ChromaFile decodeChromaFile(std::string_view bytes, const std::string& what) {
    Reader r(bytes, what);
    const auto [version, flags] =
        r.openingOf(std::string_view(kMagic, sizeof kMagic), "an .apc file", 1, kApcVersion);
    const uint16_t known = version >= 3   ? kFlagAlpha | kFlagCodebooks | kSourceTypeMask
                           : version == 2 ? kFlagAlpha | kFlagCodebooks
                                          : kFlagAlpha;
    if (flags & ~known) r.fail("unknown flags set");
    const bool trained = flags & kFlagCodebooks;
    ChromaFile f;
    if (version >= 3) f.sourceType = kSourceTypes[(flags & kSourceTypeMask) >> kSourceTypeShift];
    ChromaCodes& c = f.codes;
    const uint32_t w = r.u32("width"), h = r.u32("height");
    if (w == 0 || h == 0 || w > kMaxSide || h > kMaxSide || uint64_t(w) * h > kMaxPixels)
        r.fail("image size " + std::to_string(w) + "x" + std::to_string(h) + " out of range");
    c.width = int(w), c.height = int(h);
    int bits[kChromaCoordinates];
    for (int& b : bits) b = r.u8("bits");
    c.bits.lightness = bits[kCodeLightness], c.bits.t[0] = bits[kCodeT1],
    c.bits.t[1] = bits[kCodeT2];
    c.bits.residual[0] = bits[kCodeResidual0], c.bits.residual[1] = bits[kCodeResidual1];
    if (version >= 4) c.bits.chromaStep = r.u8("chroma step");
    for (int k = 0; k < kChromaCoordinates; ++k) {
        c.ranges.lo[k] = r.f64("range"), c.ranges.hi[k] = r.f64("range");
        if (bits[k] > 0 && !(std::isfinite(c.ranges.lo[k]) && std::isfinite(c.ranges.hi[k]) &&
                             c.ranges.hi[k] > c.ranges.lo[k]))
            r.fail("the range of coordinate " + std::to_string(k) + " is empty or not finite");
    }
    const uint32_t cmfSize = r.u32("manifold length");
    const std::string_view cmf = r.take(cmfSize, "manifold");
    const uint32_t packedSize = r.u32("payload length");
    const std::string_view packed = r.take(packedSize, "payload");
    r.checksum();
    f.manifold = decodeCmf(cmf, what + " (embedded manifold)");
    try {
        c.bits.validate(f.manifold.dim());
    } catch (const InputError& e) {
        r.fail(e.what());
    }

    const size_t n = size_t(w) * size_t(h);
    const bool alpha = flags & kFlagAlpha;
    if (trained && codebookLevels(c.bits) > kMaxCodebookLevels)
        r.fail("trained codebooks of more than 2^22 levels");
    // Deflate never shrinks data more than ~1032:1, zstd 32768:1: a payload too short for the
    // size the header claims is damage, refused before allocating for it.
    const size_t expected = payloadSize(c, alpha, trained, version);
    const bool deflated = version < 4;
    if (deflated && expected > 1100 * size_t(packed.size()) + 1024)
        r.fail("the payload is too short for a " + std::to_string(w) + "x" + std::to_string(h) +
               " image");
    std::string raw;
    const bool unpacked = deflated ? detail::inflateExact(packed, expected, raw)
                                   : detail::unzstdExact(packed, expected, raw);
    if (!unpacked)
        r.fail("the payload does not " + std::string(deflated ? "inflate" : "decompress") +
               " to the codes of a " + std::to_string(w) + "x" + std::to_string(h) + " image");
    size_t pos = 0;
    if (c.bits.lightness == 0) {
        c.lightness.resize(n);
        for (size_t i = 0; i < n; ++i, pos += 4) {
            uint32_t u = 0;
            for (int b = 0; b < 4; ++b) u |= uint32_t(uint8_t(raw[pos + size_t(b)])) << (8 * b);
            std::memcpy(&c.lightness[i], &u, 4);
            if (!std::isfinite(c.lightness[i])) r.fail("a lightness value is not finite");
        }
    }
    if (trained) {
        // The levels, read as the header's fields are; each codebook's must be finite and
        // ascending (ScalarCodebook checks).
        Reader levelsIn(std::string_view(raw).substr(pos, 8 * codebookLevels(c.bits)), what);
        pos += 8 * codebookLevels(c.bits);
        auto take = [&](int width) {
            std::vector<double> levels(size_t(1) << width);
            for (double& v : levels) v = levelsIn.f64("codebook level");
            try {
                return ScalarCodebook(std::move(levels));
            } catch (const InputError& e) {
                r.fail(std::string("trained codebooks: ") + e.what());
            }
        };
        c.codebooks.first = take(c.bits.t[0]);
        for (int g = 0; g < 3; ++g) {
            const int b = c.bits.of(kGivenCoordinate[g]);
            if (b == 0) continue;
            for (size_t k = 0; k < c.codebooks.first.levels().size(); ++k)
                c.codebooks.given[g].push_back(take(b));
        }
    }
    for (int k = 0; k < kChromaCoordinates; ++k) {
        if (c.bitsOf(k) == 0) continue;
        if (deflated) {
            unpackCodes(raw, pos, c.codes[k], n, c.bitsOf(k));
            continue;
        }
        try {
            takePlane(raw, pos, c, k);
        } catch (const InputError&) {
            r.fail("a code of coordinate " + std::to_string(k) + " does not fit its " +
                   std::to_string(c.bitsOf(k)) + " bits");
        }
    }
    if (alpha) f.alpha.assign(raw.begin() + std::ptrdiff_t(pos), raw.end());
    return f;
}

void writeChromaFile(const std::string& path, const ChromaFile& f, int zstdLevel) {
    writeFileAtomic(path, encodeChromaFile(f, zstdLevel));
}

ChromaFile readChromaFile(const std::string& path) {
    return decodeChromaFile(readSmallFile(path, kMaxFile), path);
}

}  // namespace appear::files
