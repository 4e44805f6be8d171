#include "class_mask.h"

#include <filesystem>

#include <appear/manifold/acquire.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

namespace appear::cli {

namespace fs = std::filesystem;

namespace {

// The mask file's first channel, or an empty image when the masks are "auto"/"all".
Image maskImage(const std::string& masks, const std::string& image, ConstImageView img) {
    if (masks == "all" || masks == "auto") return {};
    const fs::path stem = fs::path(image).stem();
    for (const char* ext : {".png", ".tif", ".tiff", ".exr", ".jpg"}) {
        const fs::path p = fs::path(masks) / (stem.string() + ext);
        std::error_code ec;
        if (!fs::exists(p, ec)) continue;
        oiio::ReadOptions ro;
        ro.encoding = oiio::ColorEncoding::Linear;  // a mask's values are weights, not colours
        const oiio::LoadedImage m = oiio::readImage(p.string(), ro);
        if (m.image.width() != img.width || m.image.height() != img.height)
            throw InputError(p.string() + ": the mask is " + std::to_string(m.image.width()) + "x" +
                             std::to_string(m.image.height()) + ", the image " +
                             std::to_string(img.width) + "x" + std::to_string(img.height));
        Image out(img.width, img.height, 1);
        for (int64_t i = 0; i < out.pixelCount(); ++i)
            out.data()[i] = m.image.data()[size_t(m.image.channels()) * size_t(i)];
        return out;
    }
    throw InputError(image + ": no mask named " + stem.string() + ".png (or .tif, .exr, .jpg) in " +
                     masks);
}

}  // namespace

std::vector<uint8_t> readClassMask(const std::string& masks, const std::string& image,
                                   ConstImageView img) {
    if (masks == "all") return {};
    if (masks == "auto") return img.channels < 4 ? std::vector<uint8_t>{} : alphaMask(img);
    const Image m = maskImage(masks, image, img);
    std::vector<uint8_t> out(size_t(m.pixelCount()));
    for (size_t i = 0; i < out.size(); ++i) out[i] = m.data()[i] >= 0.5f ? 1 : 0;
    return out;
}

std::vector<float> readRegionWeights(const std::string& masks, const std::string& image,
                                     ConstImageView img) {
    if (masks == "all") return {};
    if (masks == "auto") {
        if (img.channels < 4) return {};
        std::vector<float> w(size_t(img.width) * size_t(img.height));
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x)
                w[size_t(y) * size_t(img.width) + size_t(x)] = img.pixel(x, y)[3];
        return w;
    }
    const Image m = maskImage(masks, image, img);
    return {m.values().begin(), m.values().end()};
}

}  // namespace appear::cli
