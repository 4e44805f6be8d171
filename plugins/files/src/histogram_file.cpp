#include <appear/files/histogram_file.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <appear/files/atomic_file.h>
#include <appear/util/error.h>

namespace appear::files {

namespace {
constexpr const char* kFormat = "appear-histogram";
constexpr int kVersion = 1;
}  // namespace

std::string readSmallFile(const std::string& path, size_t maxBytes) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) throw InputError(path + ": no such file");
    if (std::filesystem::is_directory(status)) throw InputError(path + ": is a folder, not a file");
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > maxBytes)
        throw InputError(path + ": " + std::to_string(size) + " bytes is larger than the " +
                         std::to_string(maxBytes) + " this format allows");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot be opened for reading");
    std::ostringstream os;
    os << in.rdbuf();
    if (in.bad()) throw InputError(path + ": read error");
    std::string s = os.str();
    if (s.size() > maxBytes) throw InputError(path + ": larger than this format allows");
    return s;
}

std::string encodeHistogram(const HistogramFile& f) {
    const Histogram3& h = f.histogram;
    nlohmann::json cells = nlohmann::json::array();
    const auto& w = h.weights();
    const auto& s = h.sums();
    for (size_t i = 0; i < w.size(); ++i)
        if (w[i] > 0) cells.push_back({i, w[i], s[3 * i], s[3 * i + 1], s[3 * i + 2]});
    const nlohmann::json j = {{"format", kFormat},
                              {"version", kVersion},
                              {"space", toString(h.space())},
                              {"bins", h.bins()},
                              {"out_of_range", h.outOfRangeWeight()},
                              {"images", f.images},
                              {"settings", f.settings},
                              {"inputs", f.inputs},
                              {"cells", cells}};
    return j.dump() + "\n";
}

HistogramFile decodeHistogram(const std::string& text, const std::string& what) {
    auto fail = [&](const std::string& m) -> void { throw InputError(what + ": " + m); };
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) fail("not a JSON object (is this a histogram file?)");
    if (!j.contains("format") || j["format"] != kFormat)
        fail("not an appear histogram (format field)");
    if (!j.contains("version") || !j["version"].is_number_integer() ||
        j["version"].get<int>() != kVersion)
        fail("unsupported histogram version");
    try {
        HistogramFile f;
        const SourceSpace space = parseSourceSpace(j.at("space").get<std::string>());
        const int bins = j.at("bins").get<int>();
        Histogram3 probe(space, bins);  // validates bins
        const size_t n = probe.weights().size();
        std::vector<double> weights(n, 0.0), sums(3 * n, 0.0);
        for (const auto& c : j.at("cells")) {
            if (!c.is_array() || c.size() != 5)
                fail("each cell must be [index, weight, sum0, sum1, sum2]");
            const auto idx = c[0].get<int64_t>();
            if (idx < 0 || size_t(idx) >= n)
                fail("cell index " + std::to_string(idx) + " outside the lattice");
            const double w = c[1].get<double>();
            if (!(w > 0)) fail("cell weights must be > 0");
            if (weights[size_t(idx)] != 0) fail("cell " + std::to_string(idx) + " appears twice");
            weights[size_t(idx)] = w;
            for (int a = 0; a < 3; ++a)
                sums[3 * size_t(idx) + size_t(a)] = c[size_t(a + 2)].get<double>();
        }
        f.histogram = Histogram3::fromRaw(space, bins, std::move(weights), std::move(sums),
                                          j.at("out_of_range").get<double>());
        f.images = j.at("images").get<int64_t>();
        f.settings = j.at("settings").get<std::string>();
        f.inputs = j.at("inputs").get<std::vector<std::string>>();
        if (f.images < 0) fail("negative image count");
        return f;
    } catch (const nlohmann::json::exception& e) {
        fail(std::string("malformed field: ") + e.what());
    } catch (const InputError& e) {
        const std::string m = e.what();
        if (m.rfind(what + ":", 0) == 0) throw;
        fail(m);
    }
    throw InputError(what + ": unreadable");
}

void writeHistogram(const std::string& path, const HistogramFile& f) {
    writeFileAtomic(path, encodeHistogram(f));
}

HistogramFile readHistogram(const std::string& path) {
    return decodeHistogram(readSmallFile(path, size_t(512) << 20), path);
}

}  // namespace appear::files
