#pragma once

#include <string>
#include <vector>

#include <appear/image/image.h>

namespace appear::bench {

// A real photograph for benchmarks, linear RGB, resized to size x size: OpenCV's baboon.jpg from
// the fetched samples ($APPEAR_SAMPLES or ~/.cache/appear/samples) when present, otherwise a
// deterministic synthetic texture (edges, gradients, noise). `source` says which was used.
Image benchPhoto(int size, std::string* source = nullptr);

// The images (RGBA, straight alpha) of one folder of the fetched samples whose path ends in
// `folderSuffix` (e.g. "stamps/food/fruit"), sorted by name, at most `max`; empty if the samples
// are not fetched or OIIO is not built.
std::vector<Image> benchSampleImages(const std::string& folderSuffix, int max, std::string* source = nullptr);

}  // namespace appear::bench
