#pragma once

// The alignment contact sheet of a class (like the thesis's Fig. 6.12), used by
// `appear subspace build --sheet`: per image, the input, the reference in its shape
// (forward), and the input in the reference's shape (backward) over a strip coloured by SSIM
// (dark: close to the reference). Layout only: the warps are core's.

#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/collection_alignment.h>

namespace appear::cli {

// `groups` image triples per row (1: one image per row, three tiles).
Image alignmentSheet(const std::vector<Image>& canvases, const CollectionAlignment& alignment,
                     int groups = 1, int threads = 0);

}  // namespace appear::cli
