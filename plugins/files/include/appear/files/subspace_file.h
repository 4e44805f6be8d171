#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <appear/subspace/query_alignment.h>
#include <appear/subspace/subspace.h>

namespace appear::files {

// The .subspace format, version 2 (specified in docs/subspace.md): a class's shape and colour
// subspace with everything needed to use it on its own: the settings, the reference canvas, the
// mean, basis and eigenvalues, the training images' coordinates, and a record of how it was
// built (image names, which were kept, their alignment SSIM, the alignment settings). Version 2
// may also keep the training set (the images' canvases in 8-bit sRGB, the graph's distances, and
// each image's flows to and from the reference at flow_size², bicubic back to the canvas on
// reading), so that queries are aligned through the graph and the alignment can be inspected.
// A JSON header (readable with any JSON tool) and a deflated little-endian payload; a CRC-32
// covers the file. Version 1 files (no training set) are still read.
constexpr int kSubspaceVersion = 2;
constexpr int kTrainingFlowSize = 64;  // the stored flows' grid (docs/subspace.md: what it costs)

struct SubspaceRecord {
    std::vector<std::string> images;  // as given to the build, in order
    std::vector<bool> kept;
    std::vector<double> ssim;
    int reference = 0;      // index into images
    std::string alignment;  // CollectionParams::toString()
};

struct SubspaceFile {
    Subspace subspace;
    SubspaceRecord record;
    TrainingSet training;  // empty: not kept (version 1, or built without it)
};

std::string encodeSubspaceFile(const SubspaceFile& file);
// Throws InputError naming `what` (usually the path) and the problem: bad signature,
// unsupported version, truncation, a header that is not the documented JSON, sizes that
// disagree, non-finite values, a checksum mismatch.
SubspaceFile decodeSubspaceFile(std::string_view bytes, const std::string& what = "subspace");

void writeSubspaceFile(const std::string& path, const SubspaceFile& file);  // atomic
SubspaceFile readSubspaceFile(const std::string& path);

}  // namespace appear::files
