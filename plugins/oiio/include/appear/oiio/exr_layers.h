#pragma once

// Several images of one size as the layers of one OpenEXR file (a renderer's beauty and its AOVs),
// named as compositors expect: the main layer's channels bare (R, G, B), the others as
// layer.channel (direct.R, normal.X, object.id), so Nuke, Blender, oiiotool and exrheader all list
// them.

#include <span>
#include <string>
#include <vector>

#include <appear/image/image.h>

namespace appear::oiio {

struct ExrLayer {
    std::string name;                   // "" for the main layer
    std::vector<std::string> channels;  // one name per channel of `image`
    ConstImageView image;
    // Stored as 32-bit float (ids, depths: exact to 2^24) rather than half (colours, normals); a
    // layer with a value beyond half's range (65504) is stored as float too.
    bool exact = false;
};

// Writes the layers (all one size, at least one) to an .exr file, atomically (nothing partial
// is ever left at `path`). Throws InputError naming the file for a bad path, layers of different
// sizes, a channel-name count that does not match, a duplicate channel, and NaN/Inf values.
void writeExrLayers(const std::string& path, std::span<const ExrLayer> layers);

}  // namespace appear::oiio
