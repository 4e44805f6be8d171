// Core images in and out of ImageBufs, so that the verbs read and write through the file policies
// of image_io.cpp and run the filters in between.

#include <appear/oiio/image_io.h>

#include <appear/util/error.h>

namespace appear::oiio {

OIIO::ImageBuf toImageBuf(ConstImageView image, const std::string& name) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
    if (image.channels == 4) spec.alpha_channel = 3;
    OIIO::ImageBuf buf(name, spec);
    // A view may be strided (a region of a larger image): OIIO takes the strides in bytes.
    const auto bytes = [](std::ptrdiff_t floats) { return floats * std::ptrdiff_t(sizeof(float)); };
    if (!buf.set_pixels(OIIO::ROI(0, image.width, 0, image.height, 0, 1, 0, image.channels),
                        OIIO::TypeDesc::FLOAT, image.data, bytes(image.pixelStride),
                        bytes(image.rowStride)))
        throw InputError(name + ": cannot copy the pixels into an image buffer");
    return buf;
}

Image toImage(const OIIO::ImageBuf& image) {
    const std::string name = image.name().empty() ? "a filter's result" : image.name();
    if (image.has_error()) throw InputError(image.geterror());
    const int c = image.nchannels();
    if (!image.initialized() || c < 1 || c > 4)
        throw InputError(name + ": " + std::to_string(c) + " channels (1 to 4 are taken)");
    const OIIO::ROI roi = image.roi();
    // get_pixels writes every value: no zeroing pass first.
    Image pixels = Image::uninitialised(roi.width(), roi.height(), c);
    if (!image.get_pixels(roi, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw InputError(name + ": cannot read the pixels: " + image.geterror());
    return pixels;
}

void writeImage(const std::string& path, const OIIO::ImageBuf& image, const WriteOptions& options) {
    // The filters' results are float buffers in memory: written through a view of their pixels,
    // not a copy (a 12 Mpixel RGBA result is 190 MB).
    const OIIO::ImageSpec& spec = image.spec();
    if (!image.has_error() && image.initialized() && spec.format == OIIO::TypeDesc::FLOAT &&
        image.localpixels() && spec.nchannels >= 1 && spec.nchannels <= 4) {
        const auto* data = static_cast<const float*>(image.localpixels());
        writeImage(path, ConstImageView::packed(data, spec.width, spec.height, spec.nchannels),
                   options);
        return;
    }
    writeImage(path, toImage(image).view(), options);
}

}  // namespace appear::oiio
