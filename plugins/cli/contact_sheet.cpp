#include "contact_sheet.h"

#include <algorithm>

#include <appear/util/error.h>

namespace appear::cli {

Image contactSheet(const std::vector<SheetTile>& tiles, int columns, int gap, int swatchHeight) {
    if (tiles.empty()) throw InputError("contact sheet: no tiles");
    columns = std::clamp(columns, 1, int(tiles.size()));
    int cw = 0, ch = 0;
    for (const SheetTile& t : tiles)
        cw = std::max(cw, t.image.width), ch = std::max(ch, t.image.height);
    const bool swatches = std::any_of(tiles.begin(), tiles.end(),
                                      [](const SheetTile& t) { return t.swatch.has_value(); });
    const int cellH = ch + (swatches ? gap / 2 + swatchHeight : 0);
    const int rows = (int(tiles.size()) + columns - 1) / columns;
    Image sheet(columns * cw + (columns + 1) * gap, rows * cellH + (rows + 1) * gap, 4, 0.0f);
    for (size_t k = 0; k < tiles.size(); ++k) {
        const SheetTile& t = tiles[k];
        const int x0 = gap + int(k % size_t(columns)) * (cw + gap),
                  y0 = gap + int(k / size_t(columns)) * (cellH + gap);
        for (int y = 0; y < t.image.height; ++y)
            for (int x = 0; x < t.image.width; ++x) {
                const float* s = t.image.pixel(x, y);
                float* d =
                    sheet.data() + 4 * (size_t(y0 + y) * size_t(sheet.width()) + size_t(x0 + x));
                d[0] = s[0], d[1] = s[1], d[2] = s[2], d[3] = t.image.channels >= 4 ? s[3] : 1.0f;
            }
        if (!t.swatch) continue;
        for (int y = 0; y < swatchHeight; ++y)
            for (int x = 0; x < t.image.width; ++x) {
                float* d =
                    sheet.data() +
                    4 * (size_t(y0 + ch + gap / 2 + y) * size_t(sheet.width()) + size_t(x0 + x));
                d[0] = float(t.swatch->r), d[1] = float(t.swatch->g), d[2] = float(t.swatch->b),
                d[3] = 1.0f;
            }
    }
    return sheet;
}

}  // namespace appear::cli
