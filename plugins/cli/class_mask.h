#pragma once

// Which pixels of an image belong to a class or region, as the image verbs take them on the
// command line, in the one vocabulary of every verb's --mask: "auto" (the alpha channel if the
// image has one, else every pixel), "alpha" (the alpha channel; an image without one is an
// error), "none" (no mask: every pixel), or a folder of masks named like the images (STEM.png,
// .tif, .tiff, .exr or .jpg; >= 0.5 is in). The former "all" is refused with a hint.

#include <cstdint>
#include <string>
#include <vector>

#include <appear/image/image.h>

namespace appear::cli {

// One byte per pixel (1 = in), or empty for every pixel. Throws InputError naming the mask
// when it is missing or its size differs from the image's.
std::vector<uint8_t> readClassMask(const std::string& masks, const std::string& image,
                                   ConstImageView img);

// The mask as weights in [0, 1] (a soft mask from a folder keeps its grey levels; alpha is the
// alpha); empty for every pixel.
std::vector<float> readRegionWeights(const std::string& masks, const std::string& image,
                                     ConstImageView img);

}  // namespace appear::cli
