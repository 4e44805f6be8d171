#include <appear/image/contact_sheet.h>

#include <algorithm>

#include <appear/image/compose.h>
#include <appear/util/error.h>

namespace appear {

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
        pasteRgba(sheet, t.image, x0, y0);
        if (!t.swatch) continue;
        const float swatch[4] = {(*t.swatch)[0], (*t.swatch)[1], (*t.swatch)[2], 1.0f};
        fillRect(sheet, x0, y0 + ch + gap / 2, t.image.width, swatchHeight, swatch);
    }
    return sheet;
}

}  // namespace appear
