#pragma once

// 3D models as inputs of a colour-manifold acquisition (`appear manifold histogram | build |
// family`, thesis §7.2.1): a model's textures are its reflectance, sampled where its surface
// shows them (core/scene's reflectanceAtlas: texture times kd, masked by the texels the
// triangles' UVs cover). Everything else is read as plugins/oiio reads it.

#include <string>

#include <appear/manifold/acquisition.h>
#include <appear/oiio/acquisition.h>

namespace appear::openmesh {

// Whether a path names a scene the mesh adapter reads (.obj, .ply, .off, .stl, a .json scene
// file), by its extension.
bool isSceneFileName(const std::string& path);

// The model's reflectance atlas as one input of kind "model" whose alpha is its coverage. Throws
// InputError naming the file when it cannot be read, or when no material its triangles use has
// a colour texture with texture coordinates (a model's colours come from its textures; a PLY,
// OFF or STL mesh has none).
AcquisitionInput readModelReflectances(const std::string& path);

// A scene file by readModelReflectances, anything else by oiio::readAcquisitionInput.
AcquisitionInput readAcquisitionInput(const std::string& path,
                                      const oiio::SpectraLighting& lighting);

}  // namespace appear::openmesh
