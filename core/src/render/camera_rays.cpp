#include <appear/render/camera_rays.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace appear {

CameraFrame cameraFrame(const Camera& c) {
    CameraFrame f;
    f.eye = c.eye;
    f.forward = glm::normalize(c.target - c.eye);
    f.right = glm::normalize(glm::cross(f.forward, c.up));
    f.up = glm::cross(f.right, f.forward);
    f.tanHalfFov = std::tan(0.5 * c.verticalFovDegrees * std::numbers::pi / 180.0);
    f.width = c.width, f.height = c.height;
    f.aspect = double(c.width) / double(c.height);
    return f;
}

Ray primaryRay(const CameraFrame& f, double x, double y) {
    const double sx = (2.0 * x / f.width - 1.0) * f.tanHalfFov * f.aspect;
    const double sy = (1.0 - 2.0 * y / f.height) * f.tanHalfFov;
    const glm::dvec3 d = glm::normalize(f.forward + sx * f.right + sy * f.up);
    Ray r;
    r.origin = glm::vec3(f.eye);
    r.direction = glm::vec3(d);
    return r;
}

}  // namespace appear
