#pragma once

// The white furnace of the render tests: a closed cube seen from inside, every face the same
// emitting diffuse material, so the radiance is known everywhere for any albedo and bounce count.

#include <cmath>
#include <utility>

#include <appear/image/image.h>
#include <appear/scene/scene.h>

namespace appear::test {

// A closed mesh as a furnace: one object of one emitting diffuse material (albedo rho, emission
// Le), and a 16 x 12 camera at `eye` with a 90° view.
inline Scene furnaceOf(Scene s, const char* object, double rho, double Le, glm::dvec3 eye) {
    s.mesh.objectIds.assign(s.mesh.triangles.size(), 0);
    s.mesh.materialIds.assign(s.mesh.triangles.size(), 0);
    s.objects = {{object}};
    Material m;
    m.name = "furnace";
    m.kd = {rho, rho, rho};
    m.emission = {Le, Le, Le};
    s.materials = {m};
    Camera c;
    c.eye = eye, c.target = {1, 0.5, -0.2};
    c.width = 16, c.height = 12, c.verticalFovDegrees = 90;
    s.cameras = {c};
    s.validate();
    return s;
}

// A closed cube [-1, 1]³ seen from inside: every face wound to face inwards, all of one material
// (albedo rho, emission Le). Radiance inside is the same everywhere and in every direction:
// L = Le (1 + rho + ... + rho^n) with n reflections, Le / (1 − rho) in the limit (the furnace).
inline Scene furnace(double rho, double Le) {
    Scene s;
    s.mesh.positions = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                        {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    // Outward-wound quads, then reversed: inward.
    const unsigned quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                  {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    for (const auto& q : quads) {
        s.mesh.triangles.push_back({q[0], q[2], q[1]});
        s.mesh.triangles.push_back({q[0], q[3], q[2]});
    }
    return furnaceOf(std::move(s), "box", rho, Le, {0.1, -0.2, 0.3});
}

// The same furnace as a closed sphere of radius 1 (a latitude-longitude mesh, `rings` x 2 rings
// quads, wound inwards), seen from near its centre. Inside a sphere cos θ cos θ' / r² is the
// same for every pair of points, so sampling the emitters by area has (almost, the mesh being
// flat-faceted) no variance: unlike the cube, whose edges put emitters next to receivers and give
// light sampling a heavy tail, its one-bounce closed forms hold at a few samples.
inline Scene furnaceSphere(double rho, double Le, int rings = 24) {
    Scene s;
    const double pi = 3.14159265358979323846;
    const int segments = 2 * rings;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double theta = pi * i / rings, phi = 2 * pi * j / segments;
            s.mesh.positions.push_back({float(std::sin(theta) * std::cos(phi)),
                                        float(std::sin(theta) * std::sin(phi)),
                                        float(std::cos(theta))});
        }
    const auto at = [&](int i, int j) { return unsigned(i * segments + (j % segments)); };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            // Outward would be (a, b, c) counter-clockwise seen from outside; reversed: inward.
            const unsigned a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (i > 0) s.mesh.triangles.push_back({a, d, b});
            if (i + 1 < rings) s.mesh.triangles.push_back({b, d, c});
        }
    return furnaceOf(std::move(s), "sphere", rho, Le, {0.1, -0.2, 0.15});
}

// The mean of one channel over the image.
inline double meanOf(const Image& im, int channel) {
    double sum = 0;
    for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x) sum += im.at(x, y, channel);
    return sum / (double(im.width()) * im.height());
}

}  // namespace appear::test
