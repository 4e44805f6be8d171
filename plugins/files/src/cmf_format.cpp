#include <appear/files/cmf_format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>

#include <appear/files/atomic_file.h>
#include <appear/files/histogram_file.h>
#include <appear/util/error.h>

#include "byte_io.h"

namespace appear::files {

namespace {

using detail::crcOf;
using detail::putU16;
using detail::putU32;
using detail::Reader;

// PNG-style signature: a high byte and CR LF / ^Z / LF catch 7-bit and text-mode transfers.
constexpr char kMagic[8] = {'\x89', 'C', 'M', 'F', '\r', '\n', '\x1a', '\n'};
constexpr uint32_t kMaxMeta = 65536;
constexpr uint32_t kMaxPayload = 16u << 20;
constexpr size_t kMaxFile = 16u << 20;

// Planar, delta-coded 16-bit channels (L, a, b / R, G, B, density): smooth grids become runs of
// small numbers that deflate well.
std::string gridBytes(const Manifold& m) {
    const size_t n = m.nodes().size();
    std::string raw;
    raw.reserve(8 * n);
    for (int c = 0; c < 4; ++c) {
        uint16_t prev = 0;
        for (size_t k = 0; k < n; ++k) {
            uint16_t q;
            if (c < 3) {
                const Rgb& v = m.nodes()[k];
                q = Manifold::quantizeCoord(m.space(), c, c == 0 ? v.r : c == 1 ? v.g : v.b);
            } else {
                q = uint16_t(std::lround(m.density()[k] * 65535.0));
            }
            putU16(raw, uint16_t(q - prev));
            prev = q;
        }
    }
    return raw;
}

nlohmann::json pairsToJson(const std::vector<std::pair<std::string, std::string>>& p) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& [k, v] : p) a.push_back({k, v});
    return a;
}

}  // namespace

std::string encodeCmf(const Manifold& m) {
    if (m.empty()) throw InputError("cmf: cannot write an empty manifold");
    nlohmann::json meta = {{"class", m.info().className},
                           {"method", toString(m.info().method)},
                           {"space", toString(m.space())},
                           {"dim", m.dim()},
                           {"width", m.width()},
                           {"height", m.height()},
                           {"parameters", pairsToJson(m.info().parameters)},
                           {"provenance", m.info().provenance}};
    const std::string metaText = meta.dump();
    if (metaText.size() > kMaxMeta)
        throw InputError("cmf: metadata exceeds 64 KiB (too much provenance?)");

    const std::string raw = gridBytes(m);
    const std::string packed = detail::deflateBytes(raw, 9, "cmf");

    std::string out =
        detail::openedFile(std::string_view(kMagic, sizeof kMagic), uint16_t(kCmfVersion), 0);
    putU32(out, uint32_t(metaText.size()));
    out += metaText;
    putU32(out, uint32_t(packed.size()));
    out += packed;
    detail::closeFile(out);
    return out;
}

Manifold decodeCmf(std::string_view bytes, const std::string& what) {
    Reader r(bytes, what);
    if (r.opening(std::string_view(kMagic, sizeof kMagic), "a .cmf file", kCmfVersion) != 0)
        r.fail("unknown flags set");
    const uint32_t metaSize = r.u32("metadata length");
    if (metaSize > kMaxMeta)
        r.fail("metadata length " + std::to_string(metaSize) + " exceeds 64 KiB");
    const std::string_view metaText = r.take(metaSize, "metadata");
    const uint32_t packedSize = r.u32("grid length");
    if (packedSize > kMaxPayload) r.fail("grid length exceeds 16 MiB");
    const std::string_view packed = r.take(packedSize, "grid");
    r.checksum();

    nlohmann::json meta = nlohmann::json::parse(metaText.begin(), metaText.end(), nullptr, false);
    if (meta.is_discarded() || !meta.is_object()) r.fail("metadata is not a JSON object");
    auto str = [&](const char* k) {
        if (!meta.contains(k) || !meta[k].is_string())
            r.fail(std::string("metadata field '") + k + "' missing or not a string");
        return meta[k].get<std::string>();
    };
    auto integer = [&](const char* k, int lo, int hi) {
        if (!meta.contains(k) || !meta[k].is_number_integer())
            r.fail(std::string("metadata field '") + k + "' missing or not an integer");
        const int64_t v = meta[k].get<int64_t>();
        if (v < lo || v > hi)
            r.fail(std::string("metadata field '") + k + "' = " + std::to_string(v) +
                   " out of range");
        return int(v);
    };
    ManifoldInfo info;
    info.className = str("class");
    SourceSpace space;
    try {
        info.method = parseReductionMethod(str("method"));
        space = parseSourceSpace(str("space"));
    } catch (const InputError& e) {
        r.fail(e.what());
    }
    const int dim = integer("dim", 1, 2);
    const int width = integer("width", 2, 4096);
    const int height = integer("height", 1, 4096);
    if (!meta.contains("parameters") || !meta["parameters"].is_array())
        r.fail("metadata field 'parameters' missing or not an array");
    for (const auto& p : meta["parameters"]) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
            r.fail("each parameter must be a [name, value] pair of strings");
        info.parameters.push_back({p[0].get<std::string>(), p[1].get<std::string>()});
    }
    if (!meta.contains("provenance") || !meta["provenance"].is_array())
        r.fail("metadata field 'provenance' missing or not an array");
    for (const auto& p : meta["provenance"]) {
        if (!p.is_string()) r.fail("provenance entries must be strings");
        info.provenance.push_back(p.get<std::string>());
    }

    const size_t n = size_t(width) * size_t(height);
    std::string raw;
    if (!detail::inflateExact(packed, 8 * n, raw))
        r.fail("the grid does not inflate to " + std::to_string(width) + "x" +
               std::to_string(height) + " nodes");
    std::vector<Rgb> nodes(n);
    std::vector<double> density(n);
    for (int c = 0; c < 4; ++c) {
        uint16_t prev = 0;
        for (size_t k = 0; k < n; ++k) {
            const size_t at = 2 * (size_t(c) * n + k);
            const uint16_t q =
                uint16_t(prev + uint16_t(uint8_t(raw[at]) | (uint8_t(raw[at + 1]) << 8)));
            prev = q;
            if (c == 3)
                density[k] = double(q) / 65535.0;
            else
                (c == 0   ? nodes[k].r
                 : c == 1 ? nodes[k].g
                          : nodes[k].b) = Manifold::dequantizeCoord(space, c, q);
        }
    }
    uint16_t maxDensity = 0;
    for (double d : density) maxDensity = std::max(maxDensity, uint16_t(std::lround(d * 65535.0)));
    if (maxDensity != 65535)
        r.fail("densities are not normalised (the densest node must be 65535)");
    try {
        return Manifold(space, dim, width, height, std::move(nodes), std::move(density),
                        std::move(info));
    } catch (const InputError& e) {
        r.fail(e.what());
    }
}

void writeCmf(const std::string& path, const Manifold& m) {
    writeFileAtomic(path, encodeCmf(m));
}

Manifold readCmf(const std::string& path) {
    return decodeCmf(readSmallFile(path, kMaxFile), path);
}

}  // namespace appear::files
