#pragma once

#include <string>

#include <appear/openmesh/scene_io.h>

namespace appear::openmesh {

// readScene's PLY / OFF / STL branch (format: "ply", "off", "stl"), before validation.
LoadedScene readOpenMesh(const std::string& path, const std::string& format);

}  // namespace appear::openmesh
