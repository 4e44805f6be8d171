#include <appear/openmesh/scene_io.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <appear/util/error.h>

#include "obj_reader.h"
#include "openmesh_reader.h"
#include "scene_file.h"

namespace appear::openmesh {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e.empty() ? e : e.substr(1);
}

// One mesh file, by its extension.
LoadedScene readMesh(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such file");
    const std::string e = lowerExtension(path);
    if (e == "obj") return readObj(path);
    if (e == "ply" || e == "off" || e == "stl") return readOpenMesh(path, e);
    throw InputError(path + ": unknown scene format '." + e +
                     "' (reads .json scene files and .obj, .ply, .off, .stl meshes)");
}

}  // namespace

LoadedScene readScene(const std::string& path, const SceneReadOptions& options) {
    // Each branch checks that its file exists (the scene file's meshes are read the same way).
    LoadedScene loaded =
        lowerExtension(path) == "json" ? readSceneFile(path, readMesh) : readMesh(path);
    try {
        loaded.scene.validate();
    } catch (const InputError& error) {
        throw InputError(path + ": " + error.what());
    }
    if (options.conserveEnergy)
        for (Material& m : loaded.scene.materials) {
            const Rgb kd = m.kd, ks = m.ks;
            if (conserveEnergy(m))
                loaded.warnings.push_back("material '" + m.name + "': kd + ks exceeds 1 (kd " +
                                          std::to_string(kd.r) + " " + std::to_string(kd.g) + " " +
                                          std::to_string(kd.b) + ", ks " + std::to_string(ks.r) +
                                          " " + std::to_string(ks.g) + " " + std::to_string(ks.b) +
                                          "): both scaled to conserve energy");
        }
    return loaded;
}

}  // namespace appear::openmesh
