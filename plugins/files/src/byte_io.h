#pragma once

// Little-endian byte writing and bounds-checked reading shared by the binary formats (.cmf,
// .apc): private to plugins/files.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include <zlib.h>

#include <appear/util/error.h>

namespace appear::files::detail {

inline void putU16(std::string& s, uint16_t v) {
    s.push_back(char(v & 0xff));
    s.push_back(char(v >> 8));
}
inline void putU32(std::string& s, uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
}
inline void putF64(std::string& s, double v) {
    uint64_t u;
    std::memcpy(&u, &v, 8);
    for (int i = 0; i < 8; ++i) s.push_back(char((u >> (8 * i)) & 0xff));
}

// zlib deflate of bytes; throws InputError naming `what` on failure.
inline std::string deflateBytes(std::string_view raw, int level, const std::string& what) {
    uLongf size = compressBound(uLong(raw.size()));
    std::string packed(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size,
                  reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), level) != Z_OK)
        throw InputError(what + ": compression failed");
    packed.resize(size);
    return packed;
}

// Inflates into exactly `size` bytes; false when the data is damaged or inflates to another size.
inline bool inflateExact(std::string_view packed, size_t size, std::string& raw) {
    raw.assign(size, '\0');
    uLongf got = uLongf(size);
    return uncompress(reinterpret_cast<Bytef*>(raw.data()), &got,
                      reinterpret_cast<const Bytef*>(packed.data()),
                      uLong(packed.size())) == Z_OK &&
           got == size;
}

inline uint32_t crcOf(std::string_view bytes) {
    return uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), uInt(bytes.size())));
}

// The writers' side of Reader::opening and Reader::checksum: a file begins with its signature, a
// u16 version and u16 flags, and ends with a CRC-32 of everything before it.
inline std::string openedFile(std::string_view signature, uint16_t version, uint16_t flags) {
    std::string out(signature);
    putU16(out, version), putU16(out, flags);
    return out;
}
inline void closeFile(std::string& out) {
    putU32(out, crcOf(out));
}

// Reads fields in order; every shortfall throws InputError naming the source and the field.
class Reader {
  public:
    Reader(std::string_view bytes, const std::string& what) : m_b(bytes), m_what(what) {}
    [[noreturn]] void fail(const std::string& m) const { throw InputError(m_what + ": " + m); }
    std::string_view take(size_t n, const char* field) {
        if (m_b.size() - m_pos < n) fail(std::string("truncated (") + field + ")");
        const std::string_view v = m_b.substr(m_pos, n);
        m_pos += n;
        return v;
    }
    uint8_t u8(const char* field) { return uint8_t(take(1, field)[0]); }
    uint16_t u16(const char* field) {
        const auto v = take(2, field);
        return uint16_t(uint8_t(v[0]) | (uint8_t(v[1]) << 8));
    }
    uint32_t u32(const char* field) {
        const auto v = take(4, field);
        uint32_t r = 0;
        for (int i = 0; i < 4; ++i) r |= uint32_t(uint8_t(v[size_t(i)])) << (8 * i);
        return r;
    }
    double f64(const char* field) {
        const auto v = take(8, field);
        uint64_t u = 0;
        for (int i = 0; i < 8; ++i) u |= uint64_t(uint8_t(v[size_t(i)])) << (8 * i);
        double d;
        std::memcpy(&d, &u, 8);
        return d;
    }
    size_t pos() const { return m_pos; }
    size_t remaining() const { return m_b.size() - m_pos; }

    // The opening every binary format shares: its 8-byte signature, then a u16 version that must
    // be `version`; returns the u16 flags that follow (the format checks which it knows).
    // `kind` names the format in messages, e.g. "a .cmf file".
    uint16_t opening(std::string_view signature, const char* kind, uint16_t version) {
        return openingOf(signature, kind, version, version).flags;
    }
    // The same for a format that still reads older versions, oldest to newest.
    struct Opening {
        uint16_t version = 0, flags = 0;
    };
    Opening openingOf(std::string_view signature, const char* kind, uint16_t oldest,
                      uint16_t newest) {
        if (m_b.size() < signature.size() || m_b.substr(0, signature.size()) != signature)
            fail(std::string("not ") + kind + " (bad signature)");
        take(signature.size(), "signature");
        const uint16_t v = u16("version");
        if (v < oldest || v > newest)
            fail("format version " + std::to_string(v) +
                 " is not supported (this build reads version " +
                 (oldest == newest ? std::to_string(newest)
                                   : std::to_string(oldest) + " to " + std::to_string(newest)) +
                 ")");
        return {v, u16("flags")};
    }
    // The closing every binary format shares: a CRC-32 of everything before it, and nothing after.
    void checksum() {
        const size_t at = m_pos;
        const uint32_t crc = u32("checksum");
        if (remaining() != 0)
            fail(std::to_string(remaining()) + " unexpected bytes after the checksum");
        if (crc != crcOf(m_b.substr(0, at))) fail("checksum mismatch (the file is damaged)");
    }

  private:
    std::string_view m_b;
    const std::string& m_what;
    size_t m_pos = 0;
};

}  // namespace appear::files::detail
