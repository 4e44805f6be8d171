#pragma once

// Importance sampling of the environment map (issue 17, points 1 and 3): directions drawn in
// proportion to the map's brightness times the solid angle its texels cover, so that a sun or a
// window in a panorama is found by the light samples rather than left to chance.
//
// The map is latitude-longitude (scene.h's EnvironmentLight): a point (u, v) of [0, 1)² looks at
// θ = π v from +y and φ = 2π (u − 1/2) about it (φ = 0 towards −z, growing towards +x), turned
// by the map's rotation about +y. A texel row at θ covers dω = 2π² sin θ du dv, so the pdf per
// solid angle of a point drawn with density p(u, v) is p / (2π² sin θ).
//
// The distribution lives on a grid of at most kEnvironmentSamplingWidth x half that cells (the
// map's own texels for a smaller map). Each cell's weight is the brightest mean channel of the
// texels it covers and their neighbours (the lookup is bilinear, so a dark texel beside a bright
// one still shows some of it, and must keep a share) times sin θ at its centre; rows then
// columns are drawn by their cumulative weights, the point uniformly inside the cell. Every
// direction the lookup sees as bright has a positive pdf.

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <appear/scene/scene.h>

namespace appear {

// The map point (u, v) in [0, 1]² the direction `towards` (unit, into the sky) looks up.
glm::dvec2 environmentMapPoint(double rotationDegrees, const glm::dvec3& towards);
// The unit direction into the sky that looks up map point (u, v): the inverse of the above.
glm::dvec3 environmentDirection(double rotationDegrees, const glm::dvec2& uv);

inline constexpr int kEnvironmentSamplingWidth = 256;

struct EnvironmentDistribution {
    int width = 0, height = 0;  // of the sampling grid
    double rotationDegrees = 0;
    std::vector<double> rowCdf;                // height entries, ascending, the last 1
    std::vector<double> columnCdf;             // per row, width entries, ascending, the last 1
    std::vector<double> texelProbability;      // per cell, row by row; sums to 1
    bool empty() const { return width == 0; }  // no environment, or a black one
};

EnvironmentDistribution environmentDistribution(const EnvironmentLight& environment);

struct EnvironmentSample {
    glm::dvec3 direction{0.0, 1.0, 0.0};  // unit, into the sky
    double pdf = 0;                       // per steradian; 0 for an empty distribution
};

// A direction from two uniforms in [0, 1).
EnvironmentSample sampleEnvironment(const EnvironmentDistribution& d, double u1, double u2);
// The pdf per steradian sampleEnvironment draws `direction` (unit) with.
double environmentPdf(const EnvironmentDistribution& d, const glm::dvec3& direction);

}  // namespace appear
