#pragma once

// The paraboloid map of a hemisphere (Heidrich and Seidel 1998), in which each radiance cache
// stores its incident light (thesis §3.2.1): the hemisphere about +z of the cache's local frame
// onto the unit disk,
//
//     p(ω) = (ωx, ωy) / (1 + ωz),     ω(p) = (2 px, 2 py, 1 − |p|²) / (1 + |p|²),
//
// with Jacobian dω = 4 / (1 + |p|²)² dpx dpy: a texel at the centre spans 4 times the solid angle
// of one at the rim (the thesis treats them as equal; paraboloidGrid gives both, so what the
// correction buys can be measured). A w x w map covers [−1, 1]², texel (i, j) centred at
// ((i + ½) 2/w − 1, (j + ½) 2/w − 1); a texel's centre outside the disk has no direction of its
// own and takes the value of the nearest texel whose centre is inside, so that bilinear filters
// and MIP levels never read undefined data.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace appear {

// The point of the disk a direction maps to; a direction below the horizon (ωz < 0) maps to the
// rim point of its azimuth. `direction` must be a unit vector; a zero one maps to the centre.
// Inline: every cache lookup starts with it.
inline glm::dvec2 paraboloidPoint(const glm::dvec3& d) {
    if (d.z >= 0) return glm::dvec2(d.x, d.y) / (1.0 + d.z);
    const double r = std::sqrt(d.x * d.x + d.y * d.y);  // below the horizon: its azimuth's rim
    return r > 0 ? glm::dvec2(d.x, d.y) / r : glm::dvec2(1.0, 0.0);
}
// The unit direction (ωz ≥ 0) a point of the disk maps to; a point beyond the rim gives the
// rim's direction of its azimuth (on the horizon).
glm::dvec3 paraboloidDirection(const glm::dvec2& point);
// dω / (dpx dpy) at a point of the disk, 4 / (1 + |p|²)²: 4 at the centre, 1 at the rim.
double paraboloidJacobian(const glm::dvec2& point);

// The midpoint rule over the part of texel (i, j) of a w x w map that lies in the disk:
// visit(point, dω) for each of k² points inside, k = subdivisions, or rimFactor times that where
// the rim crosses the texel (the disk's edge is where the rule errs); dω is the Jacobian times the
// point's area. A texel wholly outside the disk has none.
template <class Visit>
void forEachTexelPoint(int w, int i, int j, int subdivisions, int rimFactor, Visit&& visit) {
    const double texel = 2.0 / w;
    const double cx = (i + 0.5) * texel - 1.0, cy = (j + 0.5) * texel - 1.0;
    const double far = std::hypot(std::abs(cx) + texel / 2, std::abs(cy) + texel / 2);
    const double near = std::hypot(std::max(0.0, std::abs(cx) - texel / 2),
                                   std::max(0.0, std::abs(cy) - texel / 2));
    if (near > 1.0) return;
    const int k = far > 1.0 ? rimFactor * subdivisions : subdivisions;
    const double h = texel / k;
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a) {
            const glm::dvec2 p(cx - texel / 2 + (a + 0.5) * h, cy - texel / 2 + (b + 0.5) * h);
            if (p.x * p.x + p.y * p.y > 1.0) continue;
            visit(p, paraboloidJacobian(p) * h * h);
        }
}

// The texels of a w x w paraboloid map (row j, column i at j w + i).
struct ParaboloidGrid {
    int width = 0;
    std::vector<glm::dvec3> directions;  // through each texel's centre (or its source's)
    // The texel's exact share of the hemisphere: ∫ Jacobian over its part of the disk (sr). The
    // weights a convolution integrates with; they sum to 2π.
    std::vector<double> solidAngles;
    // The thesis's equal weights: 2π / (texels whose centre is inside) for those, 0 for the rest.
    std::vector<double> equalSolidAngles;
    // For each texel, the texel it takes its value from: itself when its centre is inside the
    // disk, else the nearest one whose centre is.
    std::vector<int32_t> source;
    bool inside(int texel) const { return source[size_t(texel)] == texel; }
};

// The texel a direction below the horizon (ωz < 0) reads, as the lookups map it to the rim point
// of its azimuth φ: the value of the texel there (its source). The radiance below a cache's
// horizon is unknown; continuing the rim's is what a bilinear lookup there does.
int32_t rimTexel(const ParaboloidGrid& grid, double azimuth);

// The hemisphere below the horizon in `azimuths` x `rings` cells of equal solid angle (uniform
// in ωz), for integrals over the rim's continuation: each cell's centre direction, solid angle
// and the rim texel it reads.
struct BelowHorizonCell {
    glm::dvec3 direction{0.0, 0.0, -1.0};
    double solidAngle = 0;
    int32_t texel = 0;
};
std::vector<BelowHorizonCell> belowHorizonCells(const ParaboloidGrid& grid, int azimuths,
                                                int rings);

// Gives each texel whose centre is outside the disk its source's value, in one map of `channels`
// floats per texel (ParaboloidGrid order).
void copyFromSources(const ParaboloidGrid& grid, float* map, int channels);

// The grid of a w x w map, w in [2, 1024]; solid angles by the midpoint rule on `subdivisions`²
// points per texel (8 times finer in texels the rim crosses), then scaled to sum to 2π exactly
// (the scale differs from 1 by under 1e-4 at w = 8 with the default).
ParaboloidGrid paraboloidGrid(int width, int subdivisions = 16);

}  // namespace appear
