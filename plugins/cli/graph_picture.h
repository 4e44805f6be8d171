#pragma once

// The alignment graph of a class as a picture (`appear subspace inspect`): the
// shortest-path tree from the reference (top row) down, one row per hop, each image a thumbnail
// framed in its SSIM colour (as on the alignment sheet: dark is close to the reference; images
// left out are faded) and joined to the image it was aligned to by a line, thicker for a closer
// pair. Layout only: thumbnails and lines are core's.

#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/collection_alignment.h>

namespace appear::cli {

Image alignmentGraphPicture(const std::vector<Image>& canvases,
                            const CollectionAlignment& alignment, int thumbnail = 96,
                            int threads = 0);

}  // namespace appear::cli
