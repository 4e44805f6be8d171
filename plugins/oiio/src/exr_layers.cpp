#include <appear/oiio/exr_layers.h>

#include <cmath>
#include <set>

#include <OpenImageIO/imageio.h>

#include <appear/util/error.h>

#include "checked_file_proxy.h"

namespace appear::oiio {

using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

void writeExrLayers(const std::string& path, std::span<const ExrLayer> layers) {
    if (layers.empty()) throw InputError(path + ": no layers to write");
    const int w = layers[0].image.width, h = layers[0].image.height;
    if (w <= 0 || h <= 0) throw InputError(path + ": refusing to write an empty image");
    std::vector<std::string> names;
    std::vector<TypeDesc> formats;
    std::set<std::string> seen;
    for (const ExrLayer& l : layers) {
        // Half overflows to infinity past 65504 (a bright emitter, a firefly): such a layer is
        // stored as float instead, never clipped.
        bool fitsHalf = !l.exact;
        for (int y = 0; y < l.image.height && fitsHalf; ++y)
            for (int x = 0; x < l.image.width && fitsHalf; ++x)
                for (int c = 0; c < l.image.channels; ++c)
                    if (std::abs(l.image.at(x, y, c)) > 65504.0f) fitsHalf = false;
        const std::string label = l.name.empty() ? "the main layer" : "layer '" + l.name + "'";
        if (l.image.width != w || l.image.height != h)
            throw InputError(path + ": " + label + " is " + std::to_string(l.image.width) + "x" +
                             std::to_string(l.image.height) + ", the others " + std::to_string(w) +
                             "x" + std::to_string(h));
        if (int(l.channels.size()) != l.image.channels)
            throw InputError(path + ": " + label + " has " + std::to_string(l.image.channels) +
                             " channels but " + std::to_string(l.channels.size()) + " names");
        for (const std::string& c : l.channels) {
            const std::string name = l.name.empty() ? c : l.name + "." + c;
            if (!seen.insert(name).second)
                throw InputError(path + ": channel '" + name + "' given twice");
            names.push_back(name);
            formats.push_back(fitsHalf ? TypeDesc::HALF : TypeDesc::FLOAT);
        }
    }
    // Interleaved as the file stores a scanline: every layer's channels of a pixel together.
    const size_t nc = names.size();
    std::vector<float> pixels(size_t(w) * size_t(h) * nc);
    size_t offset = 0;
    for (const ExrLayer& l : layers) {
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < l.image.channels; ++c) {
                    const float v = l.image.at(x, y, c);
                    if (!std::isfinite(v))
                        throw InputError(path + ": refusing to write NaN or infinite values (" +
                                         names[offset + size_t(c)] + " at " + std::to_string(x) +
                                         ", " + std::to_string(y) + ")");
                    pixels[(size_t(y) * size_t(w) + size_t(x)) * nc + offset + size_t(c)] = v;
                }
        offset += size_t(l.image.channels);
    }
    auto out = ImageOutput::create(path);
    if (!out || std::string(out->format_name()) != "openexr")
        throw InputError(path + ": layered images are written as OpenEXR: give a .exr name");
    ImageSpec spec(w, h, int(nc), TypeDesc::HALF);
    spec.channelnames = names;
    spec.channelformats = formats;
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute("compression", "zip");
    spec.attribute("Software", "appear");
    // Through the checked proxy into a temporary sibling, then fsync and rename (image_io.cpp).
    detail::CheckedFileProxy file(path);
    if (!out->set_ioproxy(&file) || !out->open(path, spec) ||
        !out->write_image(TypeDesc::FLOAT, pixels.data()) || !out->close()) {
        const std::string e = out->geterror();
        out.reset();
        if (file.failed()) file.commit();
        throw InputError(path + ": cannot encode: " + e);
    }
    file.commit();
}

}  // namespace appear::oiio
