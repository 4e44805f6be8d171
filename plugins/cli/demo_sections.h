#pragma once

// The sections of `appear demo`'s report. Each returns its HTML and adds its numbers to the
// JSON report; later capabilities add a section here.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <appear/util/progress.h>

#include "sample_manifest.h"

namespace appear::cli {

struct DemoContext {
    std::string outDir;
    std::optional<SampleManifest> samples;
    std::string samplesFolder;
    std::string benchDir;
    int threads = 0;
    int thumbsPerPackage = 12;
    ProgressCallback progress;
    nlohmann::json report;
};

std::string samplesSection(DemoContext& ctx);
std::string colorChecksSection(DemoContext& ctx);
std::string deltaEExampleSection(DemoContext& ctx);
std::string benchSection(DemoContext& ctx);
std::string manifoldSection(DemoContext& ctx);
std::string ocioSection(DemoContext& ctx);     // only with OpenColorIO
std::string balanceSection(DemoContext& ctx);  // only with OpenColorIO (the CLF of wb)
std::string subspaceSection(DemoContext& ctx);

}  // namespace appear::cli
