#pragma once

#include <optional>
#include <string>
#include <vector>

namespace appear::cli {

// One file fetched by scripts/fetch-samples (see its manifest.json).
struct SampleFile {
    std::string path;  // absolute
    std::string relative, package, version, licence, copyright, kind, sha256;
    long long bytes = 0;
};

struct SampleManifest {
    std::string root;
    std::vector<SampleFile> files;
    // The absolute path of the first file with this file name, or "".
    std::string pathOf(const std::string& fileName) const;
    // The folder of the first file whose relative path contains `needle`, or "".
    std::string folderOf(const std::string& needle) const;
};

// The samples folder: $APPEAR_SAMPLES, else ${XDG_CACHE_HOME:-~/.cache}/appear/samples.
std::string defaultSamplesFolder();

// Reads <folder>/manifest.json; nullopt when it does not exist (samples not fetched). Throws
// InputError naming the file when it exists but is malformed.
std::optional<SampleManifest> readSampleManifest(const std::string& folder);

}  // namespace appear::cli
