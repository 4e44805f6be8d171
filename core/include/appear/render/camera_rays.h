#pragma once

// Primary rays of a pinhole camera (scene.h's Camera): image x to the right, y downwards, pixel
// (i, j) covering [i, i + 1) x [j, j + 1), its centre at (i + 0.5, j + 0.5).

#include <glm/vec3.hpp>

#include <appear/render/ray_tracer.h>
#include <appear/scene/scene.h>

namespace appear {

struct CameraFrame {
    glm::dvec3 eye{0.0}, forward{0.0, 0.0, -1.0}, right{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0};
    double tanHalfFov = 0.0, aspect = 1.0;  // tan(vertical fov / 2), width / height
    int width = 1, height = 1;
};

// The camera's orthonormal frame (right-handed: right x up = −forward). The camera must be
// valid (Scene::validate).
CameraFrame cameraFrame(const Camera& camera);

// The ray from the eye through image point (x, y) in pixels; its direction is unit.
Ray primaryRay(const CameraFrame& frame, double x, double y);

}  // namespace appear
