#pragma once

#include <string>
#include <vector>

#include <appear/manifold/histogram.h>

namespace appear::files {

// A histogram shard on disk (JSON, format "appear-histogram", version 1; docs/cmf.md): the
// lattice, the out-of-range weight, every non-empty bin's weight and coordinate sums (doubles
// printed round-trip exact), and the inputs it was made from. Shards of one collection made
// with the same settings merge by adding (`appear manifold merge`).
struct HistogramFile {
    Histogram3 histogram{SourceSpace::Lab, 16};
    std::vector<std::string> inputs;  // what was sampled (paths), in order
    int64_t images = 0;               // how many inputs contributed
    std::string settings;             // acquisition settings; merge requires them equal
};

std::string encodeHistogram(const HistogramFile& file);
HistogramFile decodeHistogram(const std::string& text, const std::string& what = "histogram");
void writeHistogram(const std::string& path, const HistogramFile& file);
HistogramFile readHistogram(const std::string& path);

// Reads a whole small file; throws InputError naming it if missing, a folder, unreadable or
// larger than maxBytes.
std::string readSmallFile(const std::string& path, size_t maxBytes);

}  // namespace appear::files
