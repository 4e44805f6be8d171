#pragma once

// What `appear subspace edit` and `subspace suggest` share: where the edit goes (the whole image,
// or an instance marked by a mask in a larger photograph, in place or cloned), manual
// correspondences, and the names of what they write and report.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <OpenImageIO/imagebuf.h>

#include <appear/files/subspace_file.h>
#include <appear/oiio/subspace_filters.h>

namespace appear::cli {

struct PlacementOptions {
    std::string mask, clone;
    double margin = 0.1;
    std::vector<std::string> correspond;  // "QX,QY:RX,RY"
};

void addPlacementOptions(CLI::App* cmd, PlacementOptions& o);

// "AX,AY:BX,BY" as a PointMove (from A to B); `option` names the flag in the message.
PointMove parsePointPair(const std::string& text, const std::string& option,
                         const std::string& example);

// The instance mask's first channel, read as stored values (not sRGB-decoded): 0 outside, 1 on
// the instance; an empty path gives an uninitialised buffer (the image is the instance).
OIIO::ImageBuf readInstanceMask(const std::string& path);

// The filters' placement for an image of this size (the mask, the clone's offset, the margin and
// the manual correspondences); `mask` must outlive it. Throws InputError naming a mask of
// another size or a malformed --clone / --correspond.
oiio::InstancePlacement placementFor(const PlacementOptions& o, const OIIO::ImageBuf& mask,
                                     int width, int height);

// NAME.png -> NAME-what.png, next to the output.
std::string sidecar(const std::string& out, const std::string& what);

// The alignment path's images by name.
std::vector<std::string> pathNames(const files::SubspaceFile& file, const std::vector<int>& path);

}  // namespace appear::cli
