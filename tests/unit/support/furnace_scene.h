#pragma once

// The white furnace of the render tests: a closed cube seen from inside, every face the same
// emitting diffuse material, so the radiance is known everywhere for any albedo and bounce count.

#include <appear/image/image.h>
#include <appear/scene/scene.h>

namespace appear::test {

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
    s.mesh.objectIds.assign(12, 0);
    s.mesh.materialIds.assign(12, 0);
    s.objects = {{"box"}};
    Material m;
    m.name = "furnace";
    m.kd = {rho, rho, rho};
    m.emission = {Le, Le, Le};
    s.materials = {m};
    Camera c;
    c.eye = {0.1, -0.2, 0.3}, c.target = {1, 0.5, -0.2};
    c.width = 16, c.height = 12, c.verticalFovDegrees = 90;
    s.cameras = {c};
    s.validate();
    return s;
}

// The mean of one channel over the image.
inline double meanOf(const Image& im, int channel) {
    double sum = 0;
    for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x) sum += im.at(x, y, channel);
    return sum / (double(im.width()) * im.height());
}

}  // namespace appear::test
