#pragma once

// Where a batch verb writes each input: -o for one input, or --out-dir/STEM SUFFIX EXT, with
// --keep-folders the input's folder below the inputs' common folder in between. Worked out for
// the whole input list before any image is read, so that two inputs that would write one file
// (orange16.png and orange16.tif; c1/x.png and c2/x.png) are refused instead of one silently
// overwriting the other, also across the shards of an array job.

#include <string>
#include <vector>

namespace appear::cli {

struct OutputNaming {
    std::string out, outDir, suffix;
    std::string extension;  // empty: each input's own
    bool keepFolders = false;
};

// One output path per input, in the inputs' order. Throws UsageError naming the first two inputs
// that would write the same file, with the ways to keep them apart.
std::vector<std::string> outputPaths(const std::vector<std::string>& inputs,
                                     const OutputNaming& naming);

}  // namespace appear::cli
