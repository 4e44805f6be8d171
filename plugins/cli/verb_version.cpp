// appear version: appear's version and the version of every library it links.

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#ifdef APPEAR_HAVE_OCIO
#include <OpenColorIO/OpenColorIO.h>
#endif
#ifdef APPEAR_HAVE_VTK
#include <vtkVersion.h>
#endif
#ifdef APPEAR_HAVE_OPENMESH
#include <OpenMesh/Core/System/config.h>
#endif

#include <appear/util/build_info.h>

#include "verbs.h"

namespace appear::cli {

namespace {

std::vector<std::pair<std::string, std::string>> linkedLibraries() {
    auto libs = coreLibraryVersions();
    libs.emplace_back("OpenImageIO", OIIO_VERSION_STRING);
    libs.back().second += " (runtime " + std::to_string(OIIO::openimageio_version()) + ")";
#ifdef APPEAR_HAVE_OCIO
    libs.emplace_back("OpenColorIO", OCIO_NAMESPACE::GetVersion());
#else
    libs.emplace_back("OpenColorIO", "not built (APPEAR_WITH_OCIO=OFF)");
#endif
#ifdef APPEAR_HAVE_VTK
    libs.emplace_back("VTK", vtkVersion::GetVTKVersion());
#else
    libs.emplace_back("VTK", "not built (APPEAR_WITH_VTK=OFF)");
#endif
#ifdef APPEAR_HAVE_OPENMESH
    libs.emplace_back("OpenMesh",
                      fmt::format("{}.{}", (OM_VERSION >> 16) & 0xff, (OM_VERSION >> 8) & 0xff));
#else
    libs.emplace_back("OpenMesh", "not built (APPEAR_WITH_OPENMESH=OFF)");
#endif
    libs.emplace_back("CLI11", CLI11_VERSION);
    libs.emplace_back("fmt", fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100,
                                         FMT_VERSION % 100));
    libs.emplace_back("nlohmann-json",
                      fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR,
                                  NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH));
    return libs;
}

}  // namespace

void addVersionVerb(CLI::App& app, ExitCode& exit) {
    auto* cmd = app.add_subcommand("version", "Print appear's version and every linked library's");
    auto json = std::make_shared<bool>(false);
    cmd->add_flag("--json", *json, "Print a JSON object instead of text");
    cmd->footer("Example:\n  appear version --json");
    cmd->callback([json, &exit] {
        const auto libs = linkedLibraries();
        if (*json) {
            nlohmann::json j;
            j["appear"] = appearVersion();
            for (const auto& [name, version] : libs) j["libraries"][name] = version;
            fmt::print("{}\n", j.dump(2));
        } else {
            fmt::print("appear {}\n", appearVersion());
            for (const auto& [name, version] : libs) fmt::print("  {:<14} {}\n", name, version);
        }
        exit.value = 0;
    });
}

}  // namespace appear::cli
