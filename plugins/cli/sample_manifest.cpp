#include "sample_manifest.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include <appear/util/error.h>

namespace appear::cli {

std::string defaultSamplesFolder() {
    if (const char* s = std::getenv("APPEAR_SAMPLES"); s && *s) return s;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
        return std::string(x) + "/appear/samples";
    const char* home = std::getenv("HOME");
    return std::string(home ? home : ".") + "/.cache/appear/samples";
}

std::optional<SampleManifest> readSampleManifest(const std::string& folder) {
    const std::string path = folder + "/manifest.json";
    if (!std::filesystem::exists(path)) return std::nullopt;
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open the sample manifest");
    SampleManifest m;
    m.root = folder;
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.value("format", "") != "appear-samples-1")
            throw InputError(path + ": not an appear sample manifest (format appear-samples-1)");
        for (const auto& f : j.at("files")) {
            SampleFile s;
            s.relative = f.at("file").get<std::string>();
            s.path = folder + "/" + s.relative;
            s.package = f.at("package").get<std::string>();
            s.version = f.at("version").get<std::string>();
            s.licence = f.at("licence").get<std::string>();
            s.copyright = f.value("copyright", "");
            s.kind = f.at("kind").get<std::string>();
            s.sha256 = f.at("sha256").get<std::string>();
            s.bytes = f.at("bytes").get<long long>();
            m.files.push_back(std::move(s));
        }
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": malformed sample manifest: " + e.what());
    }
    return m;
}

std::string SampleManifest::pathOf(const std::string& fileName) const {
    for (const SampleFile& f : files)
        if (std::filesystem::path(f.relative).filename() == fileName) return f.path;
    return "";
}

std::string SampleManifest::folderOf(const std::string& needle) const {
    for (const SampleFile& f : files)
        if (f.relative.find(needle) != std::string::npos)
            return std::filesystem::path(f.path).parent_path().string();
    return "";
}

}  // namespace appear::cli
