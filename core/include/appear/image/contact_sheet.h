#pragma once

// A contact sheet: tiles laid out in a grid on a transparent background, each with an optional
// colour swatch strip under it (the colour a recolouring aimed at). Layout only: pixels are
// copied, never computed.

#include <array>
#include <optional>
#include <vector>

#include <appear/image/image.h>

namespace appear {

struct SheetTile {
    ConstImageView image;                        // 3 (opaque) or 4 channels, linear
    std::optional<std::array<float, 3>> swatch;  // linear RGB of the strip under the tile
};

// Cells are as large as the largest tile; `columns` per row (>= 1), `gap` pixels between cells.
// RGBA, linear.
Image contactSheet(const std::vector<SheetTile>& tiles, int columns, int gap = 6,
                   int swatchHeight = 10);

}  // namespace appear
