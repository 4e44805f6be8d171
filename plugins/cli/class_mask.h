#pragma once

// Which pixels of an image belong to a class or region, as the image verbs take them on the
// command line, in the one vocabulary of every verb's --mask: "auto" (the alpha channel if the
// image has one, else every pixel), "alpha" (the alpha channel; an image without one is an
// error), "none" (no mask: every pixel), or a folder of masks named like the images (STEM.png,
// .tif, .tiff, .exr or .jpg, or STEM.mask.png as `manifold build --masks-out` writes them;
// >= 0.5 is in). The former "all" is refused with a hint.

#include <string>

#include <OpenImageIO/imagebuf.h>

#include <appear/image/image.h>

namespace appear::cli {

// The mask as a one-channel buffer of the image's size, as the filters take their masks and
// weights (a filter reads >= 0.5 as in, or the value as a weight: a soft mask from a folder keeps
// its grey levels; alpha is the alpha); an uninitialised buffer for every pixel. Throws InputError
// naming the mask when it is missing or its size differs from the image's.
OIIO::ImageBuf readMask(const std::string& masks, const std::string& image, ConstImageView img);

}  // namespace appear::cli
