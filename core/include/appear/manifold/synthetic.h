#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <appear/color/types.h>

namespace appear {

// Analytical colour distributions in the RGB cube (thesis Fig. 7.9 / 7.11), for tests, sweeps
// and the demo: points with a known curve (or surface) parameter to recover.
enum class SyntheticShape {
    Helix,      // one turn around the grey axis, rising in value
    Sine,       // a sine wave across the cube, one period
    Spiral,     // the Swiss roll's cross-section: a planar spiral, one turn
    SwissRoll,  // the spiral extruded: a 2D surface (second parameter = height)
    Circle,     // a closed loop (cyclic: no end points)
};
const char* toString(SyntheticShape s);
SyntheticShape parseSyntheticShape(const std::string& text);

struct SyntheticColour {
    Rgb rgb;            // in [0, 1]^3, used as linear RGB
    double param = 0;   // position along the curve as a fraction of its arc length, [0, 1)
    double param2 = 0;  // second parameter for SwissRoll, else 0
};

// count points, uniform in arc length (constant density); with varyingDensity, the first half of
// the parameter range is sampled four times as densely as the second (the thesis's "varying
// density" rows). Seeded.
std::vector<SyntheticColour> syntheticColours(SyntheticShape shape, int count, bool varyingDensity,
                                              uint64_t seed = 1);

}  // namespace appear
