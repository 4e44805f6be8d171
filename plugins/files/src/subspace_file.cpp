#include <appear/files/subspace_file.h>

#include <cmath>
#include <cstring>
#include <span>

#include <nlohmann/json.hpp>

#include <appear/color/srgb.h>
#include <appear/files/atomic_file.h>
#include <appear/files/histogram_file.h>
#include <appear/subspace/alignment_graph.h>
#include <appear/util/error.h>

#include "byte_io.h"

namespace appear::files {
namespace {

using detail::crcOf;
using detail::putU16;
using detail::putU32;
using detail::Reader;
using nlohmann::json;

constexpr char kMagic[8] = {'\x89', 'A', 'P', 'S', '\r', '\n', '\x1a', '\n'};
constexpr size_t kMaxHeader = size_t(16) << 20;
constexpr size_t kMaxFile = size_t(2) << 30;
constexpr int kMaxResolution = 256, kMaxBasis = 1000, kMaxCanvas = 4096, kMaxImages = 100000;

void putFloats(std::string& s, std::span<const float> v) {
    const size_t at = s.size();
    s.resize(at + 4 * v.size());
    for (size_t i = 0; i < v.size(); ++i) {
        uint32_t u;
        std::memcpy(&u, &v[i], 4);
        for (int b = 0; b < 4; ++b) s[at + 4 * i + size_t(b)] = char((u >> (8 * b)) & 0xff);
    }
}

// Reads `n` floats from raw at pos; refuses non-finite values (naming `field`).
std::vector<float> takeFloats(const std::string& raw, size_t& pos, size_t n, Reader& r,
                              const char* field) {
    std::vector<float> v(n);
    for (size_t i = 0; i < n; ++i, pos += 4) {
        uint32_t u = 0;
        for (int b = 0; b < 4; ++b) u |= uint32_t(uint8_t(raw[pos + size_t(b)])) << (8 * b);
        std::memcpy(&v[i], &u, 4);
        if (!std::isfinite(v[i])) r.fail(std::string("a value of the ") + field + " is not finite");
    }
    return v;
}

}  // namespace

std::string encodeSubspaceFile(const SubspaceFile& f) {
    const Subspace& s = f.subspace;
    s.validate();
    const SubspaceRecord& rec = f.record;
    const size_t kept = s.coordinates.size();
    if (s.canvasSize < 8 || s.canvasSize > kMaxCanvas || s.reference.width() != s.canvasSize ||
        s.reference.height() != s.canvasSize || s.reference.channels() != 4)
        throw InputError("subspace: the reference must be an RGBA canvas of the canvas size");
    if (rec.kept.size() != rec.images.size() || rec.ssim.size() != rec.images.size())
        throw InputError("subspace: the build record needs one kept flag and SSIM per image");
    json h;
    h["format"] = "appear subspace";
    h["resolution"] = s.resolution;
    h["colour_weight"] = s.colourWeight;
    h["canvas_size"] = s.canvasSize;
    h["background"] = {s.background[0], s.background[1], s.background[2]};
    h["basis_vectors"] = s.size();
    h["eigenvalues"] = s.eigenvalues;
    h["total_variance"] = s.totalVariance;
    h["colour_variance"] = s.colourVariance;
    h["deformation_variance"] = s.deformationVariance;
    h["training_images"] = kept;
    h["images"] = rec.images;
    h["kept"] = rec.kept;
    h["ssim"] = rec.ssim;
    h["reference"] = rec.reference;
    h["alignment"] = rec.alignment;
    const TrainingSet& t = f.training;
    const size_t n = t.canvases.size();
    const int flowSize = std::min(kTrainingFlowSize, s.canvasSize);
    if (!t.empty()) {
        t.validate(s);
        if (n != rec.images.size())
            throw InputError(
                "subspace: the training set must hold every image of the build record");
        // The graph's edge weights (distance + ε) as they were used, in full double precision: the
        // reader rebuilds the graph from them with ε = 0 and gets the same reference and tree.
        h["training"] = {{"images", n}, {"flow_size", flowSize}, {"edges", t.alignment.graph.edge}};
    }
    const std::string header = h.dump(1);

    std::string raw;
    putFloats(raw, s.mean);
    for (const auto& b : s.basis) putFloats(raw, b);
    for (const auto& x : s.coordinates) {
        if (x.size() != s.basis.size())
            throw InputError("subspace: a training image's coordinates do not match the basis");
        putFloats(raw, x);
    }
    putFloats(raw, s.reference.values());
    for (size_t i = 0; i < n; ++i)
        for (const Flow* flow : {&t.alignment.backward[i], &t.alignment.forward[i]})
            putFloats(raw, resizeFlow(*flow, flowSize, flowSize).field.values());
    for (const Image& c : t.canvases)
        for (std::ptrdiff_t p = 0; p < c.pixelCount(); ++p) {
            const float* v = c.data() + 4 * p;
            // Colour sRGB-encoded, alpha linear, 8 bits each: enough to align to and to look at.
            for (int k = 0; k < 4; ++k) {
                const float e = k < 3 ? srgbEncodeF(v[k]) : v[k];
                raw.push_back(char(uint8_t(
                    std::lround(255.0f * std::clamp(std::isfinite(e) ? e : 0.0f, 0.0f, 1.0f)))));
            }
        }
    const std::string packed = detail::deflateBytes(raw, 6, "subspace");

    std::string out =
        detail::openedFile(std::string_view(kMagic, sizeof kMagic), uint16_t(kSubspaceVersion), 0);
    putU32(out, uint32_t(header.size()));
    out += header;
    putU32(out, uint32_t(raw.size()));
    putU32(out, uint32_t(packed.size()));
    out += packed;
    detail::closeFile(out);
    return out;
}

SubspaceFile decodeSubspaceFile(std::string_view bytes, const std::string& what) {
    Reader r(bytes, what);
    const auto opening = r.openingOf(std::string_view(kMagic, sizeof kMagic), "a .subspace file", 1,
                                     kSubspaceVersion);
    if (opening.flags != 0) r.fail("unknown flags set");
    const uint32_t headerSize = r.u32("header length");
    if (headerSize > kMaxHeader) r.fail("the header is too long");
    const std::string_view headerText = r.take(headerSize, "header");
    const uint32_t rawSize = r.u32("payload size");
    const uint32_t packedSize = r.u32("payload length");
    const std::string_view packed = r.take(packedSize, "payload");
    r.checksum();

    SubspaceFile f;
    Subspace& s = f.subspace;
    size_t kept = 0, trainingImages = 0;
    int m = 0, flowSize = 0;
    std::vector<std::vector<double>> edges;
    try {
        const json h = json::parse(headerText);
        if (h.at("format") != "appear subspace")
            r.fail("the header is not an appear subspace header");
        s.resolution = h.at("resolution").get<int>();
        s.colourWeight = h.at("colour_weight").get<double>();
        s.canvasSize = h.at("canvas_size").get<int>();
        const auto bg = h.at("background").get<std::vector<float>>();
        if (bg.size() != 3) r.fail("the background needs three values");
        std::copy(bg.begin(), bg.end(), s.background);
        m = h.at("basis_vectors").get<int>();
        s.eigenvalues = h.at("eigenvalues").get<std::vector<double>>();
        s.totalVariance = h.at("total_variance").get<double>();
        s.colourVariance = h.at("colour_variance").get<double>();
        s.deformationVariance = h.at("deformation_variance").get<double>();
        kept = h.at("training_images").get<size_t>();
        f.record.images = h.at("images").get<std::vector<std::string>>();
        f.record.kept = h.at("kept").get<std::vector<bool>>();
        f.record.ssim = h.at("ssim").get<std::vector<double>>();
        f.record.reference = h.at("reference").get<int>();
        f.record.alignment = h.at("alignment").get<std::string>();
        if (h.contains("training")) {
            if (opening.version < 2) r.fail("a version 1 file cannot hold a training set");
            const json& t = h.at("training");
            trainingImages = t.at("images").get<size_t>();
            flowSize = t.at("flow_size").get<int>();
            edges = t.at("edges").get<std::vector<std::vector<double>>>();
        }
    } catch (const json::exception& e) {
        r.fail(std::string("the header is not the documented JSON (") + e.what() + ")");
    }
    if (s.resolution < 2 || s.resolution > kMaxResolution)
        r.fail("resolution " + std::to_string(s.resolution) + " out of range");
    if (m < 0 || m > kMaxBasis || size_t(m) != s.eigenvalues.size())
        r.fail("the basis count does not match the eigenvalues");
    if (s.canvasSize < 8 || s.canvasSize > kMaxCanvas)
        r.fail("canvas size " + std::to_string(s.canvasSize) + " out of range");
    if (kept > size_t(kMaxImages) || f.record.images.size() > size_t(kMaxImages))
        r.fail("too many images");
    if (f.record.kept.size() != f.record.images.size() ||
        f.record.ssim.size() != f.record.images.size())
        r.fail("the build record needs one kept flag and SSIM per image");
    if (f.record.reference < 0 ||
        (f.record.images.size() > 0 && size_t(f.record.reference) >= f.record.images.size()))
        r.fail("the reference index is out of range");
    for (double v : {s.colourWeight, s.totalVariance, s.colourVariance, s.deformationVariance})
        if (!std::isfinite(v)) r.fail("a header value is not finite");
    for (float v : s.background)
        if (!std::isfinite(v)) r.fail("the background is not finite");

    const size_t d = size_t(5) * size_t(s.resolution) * size_t(s.resolution);
    const size_t canvasValues = size_t(4) * size_t(s.canvasSize) * size_t(s.canvasSize);
    if (trainingImages > 0) {
        if (trainingImages != f.record.images.size() || edges.size() != trainingImages)
            r.fail(
                "the training set must hold every image of the build record, with a row of graph "
                "edges each");
        if (flowSize < 2 || flowSize > s.canvasSize)
            r.fail("the training flow size is out of range");
    }
    const size_t flowValues = size_t(2) * size_t(flowSize) * size_t(flowSize);
    const size_t expected = 4 * (d * (1 + size_t(m)) + kept * size_t(m) + canvasValues) +
                            trainingImages * (4 * 2 * flowValues + canvasValues);
    if (rawSize != expected) r.fail("the payload size does not match the header");
    if (expected > 1100 * size_t(packed.size()) + 1024)
        r.fail("the payload is too short for the sizes the header gives");
    std::string raw;
    if (!detail::inflateExact(packed, expected, raw))
        r.fail("the payload does not inflate to the sizes the header gives");
    size_t pos = 0;
    s.mean = takeFloats(raw, pos, d, r, "mean");
    for (int j = 0; j < m; ++j) s.basis.push_back(takeFloats(raw, pos, d, r, "basis"));
    for (size_t k = 0; k < kept; ++k)
        s.coordinates.push_back(takeFloats(raw, pos, size_t(m), r, "coordinates"));
    s.reference = Image(s.canvasSize, s.canvasSize, 4);
    const std::vector<float> reference = takeFloats(raw, pos, canvasValues, r, "reference canvas");
    s.reference.values().assign(reference.begin(), reference.end());
    TrainingSet& t = f.training;
    std::vector<Flow> small;
    for (size_t i = 0; i < 2 * trainingImages; ++i) {
        small.emplace_back(flowSize, flowSize);
        const std::vector<float> flow = takeFloats(raw, pos, flowValues, r, "training flows");
        small.back().field.values().assign(flow.begin(), flow.end());
    }
    for (size_t i = 0; i < trainingImages; ++i) {
        Image c(s.canvasSize, s.canvasSize, 4);
        for (size_t v = 0; v < canvasValues; ++v, ++pos) {
            const float e = float(uint8_t(raw[pos])) / 255.0f;
            c.values()[v] = v % 4 < 3 ? srgbDecodeF(e) : e;
        }
        t.canvases.push_back(std::move(c));
    }
    try {
        s.validate();
        if (trainingImages > 0) {
            t.alignment.graph = buildAlignmentGraph(edges, 0.0);
            for (size_t i = 0; i < trainingImages; ++i) {
                t.alignment.backward.push_back(
                    resizeFlow(small[2 * i], s.canvasSize, s.canvasSize));
                t.alignment.forward.push_back(
                    resizeFlow(small[2 * i + 1], s.canvasSize, s.canvasSize));
            }
            t.alignment.ssim = f.record.ssim, t.alignment.kept = f.record.kept;
            t.validate(s);
        }
    } catch (const InputError& e) {
        r.fail(e.what());
    }
    if (trainingImages > 0 && t.alignment.graph.reference != f.record.reference)
        r.fail("the training set's graph does not give the recorded reference");
    return f;
}

void writeSubspaceFile(const std::string& path, const SubspaceFile& f) {
    writeFileAtomic(path, encodeSubspaceFile(f));
}

SubspaceFile readSubspaceFile(const std::string& path) {
    return decodeSubspaceFile(readSmallFile(path, kMaxFile), path);
}

}  // namespace appear::files
