#pragma once

#include <string>

#include <appear/image/image.h>

namespace appear::bench {

// A real photograph for benchmarks, linear RGB, resized to size x size: OpenCV's baboon.jpg from
// the fetched samples ($APPEAR_SAMPLES or ~/.cache/appear/samples) when present, otherwise a
// deterministic synthetic texture (edges, gradients, noise). `source` says which was used.
Image benchPhoto(int size, std::string* source = nullptr);

}  // namespace appear::bench
