#pragma once

// What `appear subspace edit` and `subspace suggest` share: where the edit goes (the whole image,
// or an instance marked by a mask in a larger photograph, in place or cloned), manual
// correspondences, and the names of what they write and report.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <appear/files/subspace_file.h>
#include <appear/image/image.h>
#include <appear/subspace/instance.h>

namespace appear::cli {

struct PlacementOptions {
    std::string mask, clone;
    double margin = 0.1;
    std::vector<std::string> correspond;  // "QX,QY:RX,RY"
};

struct Placement {
    std::vector<float> mask;  // empty: the image is the instance
    PasteMode mode = PasteMode::InPlace;
    int dx = 0, dy = 0;
    double margin = 0.1;
};

void addPlacementOptions(CLI::App* cmd, PlacementOptions& o);

// "AX,AY:BX,BY" as a PointMove (from A to B); `option` names the flag in the message.
PointMove parsePointPair(const std::string& text, const std::string& option,
                         const std::string& example);
std::vector<PointMove> parseCorrespondences(const PlacementOptions& o);

// The mask is read as stored values (not sRGB-decoded): 0 outside, 1 on the instance; an empty
// path gives an empty image.
Image readMask(const std::string& path);

// The placement for an image of this size; throws InputError naming a mask of another size.
Placement placementFor(const PlacementOptions& o, const Image& mask, int width, int height);

// NAME.png -> NAME-what.png, next to the output.
std::string sidecar(const std::string& out, const std::string& what);

// The alignment path's images by name.
std::vector<std::string> pathNames(const files::SubspaceFile& file, const std::vector<int>& path);

}  // namespace appear::cli
