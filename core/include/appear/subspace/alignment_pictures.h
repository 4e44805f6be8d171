#pragma once

// Pictures of a class's alignment, for `appear subspace build --sheet` and `subspace inspect`.
//
// The alignment contact sheet (like the thesis's Fig. 6.12): per image, the input, the reference
// in its shape (forward), and the input in the reference's shape (backward) over a strip coloured
// by SSIM (dark: close to the reference).
//
// The alignment graph: the shortest-path tree from the reference (top row) down, one row per hop,
// each image a thumbnail framed in its SSIM colour (as on the sheet; images left out are faded)
// and joined to the image it was aligned to by a line, thicker for a closer pair.

#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/collection_alignment.h>

namespace appear {

// `groups` image triples per row (1: one image per row, three tiles). One canvas per aligned
// image.
Image alignmentSheet(const std::vector<Image>& canvases, const CollectionAlignment& alignment,
                     int groups = 1, int threads = 0);

// RGBA; empty when there are no images or the canvases do not match the alignment.
Image alignmentGraphPicture(const std::vector<Image>& canvases,
                            const CollectionAlignment& alignment, int thumbnail = 96,
                            int threads = 0);

}  // namespace appear
