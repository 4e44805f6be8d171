#pragma once

// Colour strokes as JSON polylines (`appear subspace edit --strokes F.json`), the form a painting
// tool or a script records, instead of a stroke image:
//
//   {"strokes": [{"colour": "#c83c28", "width": 12, "points": [[40, 60], [80, 64], [120, 70]]},
//                {"colour": [0.2, 0.6, 0.2], "width": 6, "opacity": 0.8, "points": [[30, 90]]}]}
//
// colour: "#rrggbb" or three sRGB-encoded values in [0, 1]; width: pixels (> 0); opacity:
// [0, 1], default 1; points: [x, y] in the image's pixels, at least one (one paints a dot).

#include <string>
#include <string_view>
#include <vector>

#include <appear/image/draw.h>

namespace appear::files {

// Colours come back linear. Throws InputError naming `what` and the stroke for JSON that does
// not parse, a missing or wrong field, a colour out of range, a width that is not positive, a
// non-finite point, or no strokes.
std::vector<Stroke> parseStrokesJson(std::string_view text, const std::string& what);
std::vector<Stroke> readStrokesJson(const std::string& path);

}  // namespace appear::files
