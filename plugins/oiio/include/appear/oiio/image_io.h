#pragma once

#include <cstdint>
#include <string>

#include <OpenImageIO/imagebuf.h>

#include <appear/image/image.h>

namespace appear::oiio {

// How stored pixel values relate to light.
enum class ColorEncoding {
    Auto,    // integer formats (8/16-bit PNG, JPEG, TIFF...) are sRGB-encoded; float ones linear
    Linear,  // values are linear light
    Srgb,    // values are sRGB-encoded
};

// Parses "auto" | "linear" | "srgb"; throws InputError naming `what` otherwise.
ColorEncoding parseColorEncoding(const std::string& text, const std::string& what);

struct ReadOptions {
    ColorEncoding encoding = ColorEncoding::Auto;
    // Non-finite pixels are bad input unless this is set (then they are kept as they are).
    bool allowNonFinite = false;
    // Images whose header claims more pixels than this are refused before any allocation: a
    // corrupt or hostile header (99999x99999) would otherwise ask for tens of GiB. The default,
    // 2^28 = 268 Mpixel, is 4 GiB as 4-channel float, 20x a 12 Mpixel photograph.
    int64_t maxPixels = int64_t(1) << 28;
};

// An image read from a file: linear RGB or RGBA with straight (unassociated) alpha.
struct LoadedImage {
    Image image;  // 3 channels, or 4 when the file has alpha
    bool hasAlpha = false;
    bool decodedFromSrgb = false;
    std::string format;      // OIIO's format name, e.g. "png", "openexr"
    std::string storedType;  // per-channel storage, e.g. "uint8", "half"
};

// Reads any format OpenImageIO reads. Grey becomes RGB, grey+alpha RGBA. Throws InputError
// naming the file for a missing, unreadable, truncated, empty or unknown-format file, for a size
// beyond options.maxPixels, and for NaN/Inf pixels (unless allowed).
LoadedImage readImage(const std::string& path, const ReadOptions& options = {});

struct WriteOptions {
    ColorEncoding encoding = ColorEncoding::Auto;  // Auto: sRGB for integer storage
    // uint8, uint16, half or float (a --type option); "" keeps `keepType` where the format
    // stores it, else picks by format: half for EXR, float for HDR/PFM, uint16 for TIFF, uint8
    // otherwise.
    std::string dataType;
    // The input's storage (LoadedImage::storedType), kept as oiiotool keeps it: the same type
    // where the format stores it, uint16 for a deeper type into PNG (which stores 8 or 16 bits),
    // else the format's pick ("": the format's pick).
    std::string keepType;
};

// The options that write an image as `input` was stored, unless `dataType` (a --type) says.
WriteOptions writeLike(const LoadedImage& input, const std::string& dataType = "");

// Writes a linear image of 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA, straight alpha) channels
// to any format OpenImageIO writes, chosen by the extension. Atomic: the pixels go to a temporary
// file in the same folder that is renamed over `path` only once complete, so a failure (bad folder,
// full disk) leaves no partial file. Throws InputError naming the file; refuses non-finite pixels.
void writeImage(const std::string& path, ConstImageView image, const WriteOptions& options = {});

// The bridge between files read by the policies above and the filters (white_balance.h,
// manifold_filters.h, subspace_filters.h), which take ImageBufs as ImageBufAlgo does: a verb reads
// with readImage, hands toImageBuf(...) to a filter and writes the filter's dst with writeImage.
// toImageBuf copies a core image into a float ImageBuf of its size and channels (4: alpha is
// channel 3), named `name` for the filters' messages.
OIIO::ImageBuf toImageBuf(ConstImageView image, const std::string& name = "");
// A filter's result (1 to 4 channels) as a core image (a copy), e.g. to lay it out in a sheet.
Image toImage(const OIIO::ImageBuf& image);
// writeImage of a filter's result (1 to 4 channels, linear float); refuses other channel counts.
void writeImage(const std::string& path, const OIIO::ImageBuf& image,
                const WriteOptions& options = {});

// Whether OpenImageIO has a writer for this file name's extension.
bool canWriteFormat(const std::string& path);

}  // namespace appear::oiio
