#pragma once

#include <functional>
#include <string>

#include <appear/openmesh/scene_io.h>

namespace appear::openmesh {

// Reads one mesh file of a scene file (readScene's OBJ / PLY / OFF / STL branches).
using MeshReader = std::function<LoadedScene(const std::string& path)>;

// readScene's JSON branch (docs/scene-file.md), before validation and the energy policy.
LoadedScene readSceneFile(const std::string& path, const MeshReader& readMesh);

}  // namespace appear::openmesh
