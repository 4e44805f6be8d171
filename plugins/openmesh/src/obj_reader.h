#pragma once

#include <string>

#include <appear/openmesh/scene_io.h>

namespace appear::openmesh {

// readScene's OBJ branch, before validation and the energy policy.
LoadedScene readObj(const std::string& path);

}  // namespace appear::openmesh
