#include "class_mask.h"

#include <filesystem>
#include <utility>
#include <vector>

#include <appear/image/mask.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

namespace appear::cli {

namespace fs = std::filesystem;

namespace {

// "auto", "alpha", "none" or a folder; the former spelling "all" gets a hint.
void requireKnownSpelling(const std::string& masks, const std::string& image, ConstImageView img) {
    if (masks == "all")
        throw InputError(
            "mask 'all': say 'none' (no mask, every pixel counts); masks are auto, "
            "alpha, none or a folder of masks");
    if (masks == "alpha" && img.channels < 4)
        throw InputError(image + ": mask alpha, but the image has no alpha");
}

// The mask file named like the image in the folder `masks`; its first channel is the mask.
Image maskFile(const std::string& masks, const std::string& image, ConstImageView img) {
    const fs::path stem = fs::path(image).stem();
    // STEM.EXT, or STEM.mask.png as `manifold build --masks-out` writes them.
    std::vector<fs::path> names;
    for (const char* ext : {".png", ".tif", ".tiff", ".exr", ".jpg"})
        names.push_back(fs::path(masks) / (stem.string() + ext));
    names.push_back(fs::path(masks) / (stem.string() + ".mask.png"));
    for (const fs::path& p : names) {
        std::error_code ec;
        if (!fs::exists(p, ec)) continue;
        oiio::ReadOptions ro;
        ro.encoding = oiio::ColorEncoding::Linear;  // a mask's values are weights, not colours
        oiio::LoadedImage m = oiio::readImage(p.string(), ro);
        if (m.image.width() != img.width || m.image.height() != img.height)
            throw InputError(p.string() + ": the mask is " + std::to_string(m.image.width()) + "x" +
                             std::to_string(m.image.height()) + ", the image " +
                             std::to_string(img.width) + "x" + std::to_string(img.height));
        return std::move(m.image);
    }
    throw InputError(image + ": no mask named " + stem.string() + ".png (or .tif, .exr, .jpg, " +
                     ".mask.png) in " + masks);
}

}  // namespace

OIIO::ImageBuf readMask(const std::string& masks, const std::string& image, ConstImageView img) {
    requireKnownSpelling(masks, image, img);
    if (masks == "none" || ((masks == "auto" || masks == "alpha") && img.channels < 4)) return {};
    if (masks == "auto" || masks == "alpha")
        return oiio::toImageBuf(channelView(img, 3), image + " (alpha)");
    return oiio::toImageBuf(channelView(maskFile(masks, image, img), 0), masks);
}

}  // namespace appear::cli
