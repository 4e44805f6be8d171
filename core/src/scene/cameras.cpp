#include <appear/scene/cameras.h>

#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <appear/util/error.h>

namespace appear {

Camera framingCamera(const TriangleMesh& mesh, int width, int height) {
    glm::dvec3 lo(0.0), hi(0.0);
    if (!mesh.positions.empty()) lo = hi = glm::dvec3(mesh.positions[0]);
    for (const glm::vec3& p : mesh.positions)
        lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
    const glm::dvec3 centre = 0.5 * (lo + hi);
    // A flat or empty mesh still gets a camera that is not at its target.
    const double radius = std::max(0.5 * glm::length(hi - lo), 1e-6);
    Camera c;
    c.name = "framing";
    c.target = centre;
    c.eye = centre + glm::dvec3(0, 0, 2.2 * radius);
    c.verticalFovDegrees = 40, c.width = width, c.height = height;
    return c;
}

std::vector<Camera> camerasToRender(const Scene& scene, std::optional<int> index, int width,
                                    int height) {
    std::vector<Camera> all = scene.cameras;
    if (all.empty()) all.push_back(framingCamera(scene.mesh));
    if (index && (*index < 0 || size_t(*index) >= all.size()))
        throw InputError("camera " + std::to_string(*index) + " asked for, the scene has " +
                         (all.size() == 1 ? std::string("only camera 0")
                                          : "cameras 0.." + std::to_string(all.size() - 1)));
    std::vector<Camera> chosen = index ? std::vector<Camera>{all[size_t(*index)]} : all;
    for (Camera& c : chosen) {
        if (width > 0) c.width = width;
        if (height > 0) c.height = height;
    }
    for (const Camera& c : chosen) validateCamera(c);
    return chosen;
}

}  // namespace appear
