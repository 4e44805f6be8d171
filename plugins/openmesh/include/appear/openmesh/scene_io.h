#pragma once

// Scene files <-> core's Scene (the mesh adapter of docs/architecture.md). OBJ with its MTL and
// textures through Debian's tinyobjloader (OpenMesh's own OBJ reader drops groups, material
// names and the Phong exponent); PLY, OFF and STL through OpenMesh. No mathematics here: the
// files' values are carried over as their formats define them, and core validates the result.

#include <cstdint>
#include <string>
#include <vector>

#include <appear/scene/scene.h>

namespace appear::openmesh {

struct SceneReadOptions {
    // Materials with kd + ks > 1 in a channel (common in OBJ files: Kd 0.8 with Ks 0.5) are
    // scaled to the energy-conservation bound (core's conserveEnergy), with a warning; off: kept
    // as the file says.
    bool conserveEnergy = true;
};

struct LoadedScene {
    Scene scene;
    std::string format;                 // "json", "obj", "ply", "off", "stl"
    std::vector<std::string> warnings;  // what was changed or left out, one sentence each
};

// OBJ (.obj, its mtllib, and the textures the MTL names, relative to the MTL's folder):
// objects from `o` and `g` (each shape one SceneObject; unnamed ones "object N"), materials by
// name from the MTL: Kd -> kd, Ks -> ks, Ns -> g (clamped to [0, 10^4], warned), Ke -> emission,
// map_Kd (sRGB-decoded where stored as integers), map_Ks, map_Ns, bump / map_bump with its -bm
// multiplier (linear); faces without a material get "default" (kd 0.5). Polygons are split into
// fans. Normals and texture coordinates are kept when every corner has them; when only some do,
// they are dropped with a warning (flat shading; no textures then).
// JSON (.json): a scene file (docs/scene-file.md): mesh files merged (objects appended,
// materials merged by name), material overrides and new materials, per-object material
// assignments, point lights, an environment map (a linear image file) and cameras; every field
// checked, a misspelt one refused with its path in the file ("cameras[0].fov_degrees").
// PLY, OFF, STL: one object named after the file, one material "default"; vertex normals and
// texture coordinates kept where the file has them.
// Throws InputError naming the file for a missing or unreadable file, an unknown extension, an
// MTL or texture that cannot be read, and every fault Scene::validate finds.
LoadedScene readScene(const std::string& path, const SceneReadOptions& options = {});

// Writes `scene` (valid) as X.obj (objects as `o`, materials by `usemtl`, shared v/vt/vn), X.mtl
// (Kd, Ks, Ns, Ke, map_Kd / map_Ks / map_Ns / bump -bm), its textures as X_textureN.exr (linear
// float) and the environment as X_environment.exr, and X.json, a scene file (docs/scene-file.md)
// of X.obj with the point lights, the environment and the cameras: reading X.json gives the same
// scene back (positions, normals, uvs and albedos to float precision). Deterministic: the same
// scene writes the same bytes. `path` is X.obj; X.mtl and X.json go beside it. Each file is
// written atomically, and a failure removes the ones already written. Returns warnings (names
// with spaces, which OBJ cannot carry, written with underscores). Throws InputError naming the
// file for a path that is not .obj or cannot be written.
std::vector<std::string> writeObjScene(const std::string& path, const Scene& scene);

}  // namespace appear::openmesh
