#pragma once

// A real class manifold for benchmarks: SOM 1D of the fruit photographs of the samples (alpha as
// mask), or of a synthetic helix when the samples are not fetched; and the class's pixels.

#include <string>
#include <vector>

#include <appear/color/types.h>
#include <appear/manifold/manifold.h>

namespace appear::bench {

struct FruitData {
    Manifold manifold;
    std::vector<Rgb> pixels;  // linear RGB of the photographs' opaque pixels (subsampled, seeded)
    std::string source;
};

FruitData fruitData(bool smoke, int maxPixels);

}  // namespace appear::bench
