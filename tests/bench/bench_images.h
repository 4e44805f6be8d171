#pragma once

#include <string>
#include <vector>

#include <appear/image/image.h>

namespace appear::bench {

// The fetched samples' folder: $APPEAR_SAMPLES, else ~/.cache/appear/samples ("" without HOME).
std::string samplesRoot();
// The first file called `name` under it, or "".
std::string findSample(const std::string& name);

// A real photograph for benchmarks, linear RGB, resized to size x size: OpenCV's baboon.jpg from
// the fetched samples ($APPEAR_SAMPLES or ~/.cache/appear/samples) when present, otherwise a
// deterministic synthetic texture (edges, gradients, noise). `source` says which was used.
Image benchPhoto(int size, std::string* source = nullptr);

// benchPhoto(1000) tiled 4 x 3 to 4000 x 3000 (12 MPixel, the issue budgets' size), each
// channel multiplied by `gains` (a cast), 3 channels.
Image benchPhoto12(const double gains[3]);

// The images (RGBA, straight alpha) of one folder of the fetched samples whose path ends in
// `folderSuffix` (e.g. "stamps/food/fruit"), sorted by name, at most `max`; empty if the samples
// are not fetched or OIIO is not built.
std::vector<Image> benchSampleImages(const std::string& folderSuffix, int max,
                                     std::string* source = nullptr);

}  // namespace appear::bench
