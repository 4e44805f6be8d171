#pragma once

#include <string>
#include <vector>

#include <appear/color/types.h>

namespace appear::files {

// A colour list: CSV with a header naming the columns, case-insensitive: L,a,b (CIELAB) or
// r,g,b (sRGB-encoded, 0..1, or 0..255 when any value exceeds 1), and optionally weight.
// Other columns (a name, an id) are ignored. Lines starting with # are comments.
struct ColourList {
    enum class Space { Lab, Srgb } space = Space::Lab;
    std::vector<Rgb> values;      // as written (Lab, or sRGB scaled to 0..1)
    std::vector<double> weights;  // 1 when there is no weight column
};

// Throws InputError naming the file and line for a missing header, a short row, a value that is
// not a finite number, a negative weight or an empty list.
ColourList readColourCsv(const std::string& path);

}  // namespace appear::files
