#pragma once

// A diffuse floor for the render and radiance tests: the square [-h, h]² in the plane y = 0,
// two triangles wound to face +y, one object "floor" of one material "grey" of albedo kd.
// Lights, environment and cameras are the test's to add.

#include <appear/scene/scene.h>

namespace appear::test {

inline Scene diffuseFloor(double halfSize, double kd) {
    Scene s;
    const float h = float(halfSize);
    s.mesh.positions = {{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}};
    s.mesh.triangles = {{0, 2, 1}, {0, 3, 2}};
    s.mesh.objectIds = {0, 0}, s.mesh.materialIds = {0, 0};
    s.objects = {{"floor"}};
    Material m;
    m.name = "grey";
    m.kd = {kd, kd, kd};
    s.materials = {m};
    return s;
}

}  // namespace appear::test
