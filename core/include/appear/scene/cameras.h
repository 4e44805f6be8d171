#pragma once

// The cameras a render uses: the scene's own, or, for a scene that has none (an OBJ, PLY or OFF
// file alone), one that frames the whole mesh.

#include <optional>
#include <vector>

#include <appear/scene/scene.h>

namespace appear {

// A camera on the +z side of the mesh's bounding box looking at its centre, far enough (2.2 of
// the box's half-diagonal) for a 40-degree vertical field of view to take all of it in.
Camera framingCamera(const TriangleMesh& mesh, int width = 640, int height = 480);

// Camera `index` of the scene, or all of them (nullopt); a scene without cameras has the framing
// camera as its camera 0. width and height, when > 0, replace each camera's resolution. Throws
// InputError for an index beyond the scene's cameras and for a resolution Scene::validate
// refuses.
std::vector<Camera> camerasToRender(const Scene& scene, std::optional<int> index, int width = 0,
                                    int height = 0);

}  // namespace appear
