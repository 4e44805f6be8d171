#include "alignment_sheet.h"

#include <appear/image/colormap.h>

#include "contact_sheet.h"

namespace appear::cli {

Image alignmentSheet(const std::vector<Image>& canvases, const CollectionAlignment& al, int groups,
                     int threads) {
    std::vector<Image> warped;
    for (size_t i = 0; i < canvases.size(); ++i) {
        warped.push_back(
            warpByFlow(canvases[size_t(al.graph.reference)].view(), al.forward[i], threads));
        warped.push_back(warpByFlow(canvases[i].view(), al.backward[i], threads));
    }
    // The SSIM legend colour: 1 − SSIM through the report's false-colour map.
    Image badness(int(canvases.size()), 1, 1);
    for (size_t i = 0; i < canvases.size(); ++i) badness.at(int(i), 0, 0) = float(1.0 - al.ssim[i]);
    const Image colours = falseColor(badness.view(), 0.0, 1.0, 1);
    std::vector<SheetTile> tiles;
    for (size_t i = 0; i < canvases.size(); ++i) {
        const float* c = colours.pixel(int(i), 0);
        tiles.push_back({canvases[i].view(), std::nullopt});
        tiles.push_back({warped[2 * i].view(), std::nullopt});
        tiles.push_back({warped[2 * i + 1].view(), Rgb{c[0], c[1], c[2]}});
    }
    return contactSheet(tiles, 3 * groups);
}

}  // namespace appear::cli
