#include <appear/oiio/image_io.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <appear/color/convert_image.h>
#include <appear/color/srgb.h>
#include <appear/files/atomic_file.h>
#include <appear/files/storage_type.h>
#include <appear/util/error.h>
#include <appear/util/memory.h>

#include "checked_file_proxy.h"

namespace appear::oiio {

namespace fs = std::filesystem;
using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

ColorEncoding parseColorEncoding(const std::string& text, const std::string& what) {
    if (text == "auto") return ColorEncoding::Auto;
    if (text == "linear") return ColorEncoding::Linear;
    if (text == "srgb") return ColorEncoding::Srgb;
    throw InputError(what + ": unknown colour encoding '" + text +
                     "' (expected auto, linear or srgb)");
}

namespace {

bool isFloatType(TypeDesc t) {
    return t.basetype == TypeDesc::FLOAT || t.basetype == TypeDesc::HALF ||
           t.basetype == TypeDesc::DOUBLE;
}

std::string oiioError(const std::string& specific) {
    std::string e = specific.empty() ? OIIO::geterror() : specific;
    while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
    return e.empty() ? "unknown OpenImageIO error" : e;
}

}  // namespace

LoadedImage readImage(const std::string& path, const ReadOptions& options) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, not an image");
    if (::access(path.c_str(), R_OK) != 0)
        throw InputError(path + ": not readable (permission denied)");

    ImageSpec config;
    // Straight colours: OIIO would otherwise premultiply PNG/TIFF alpha on read.
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = ImageInput::open(path, &config);
    if (!in) throw InputError(path + ": cannot read as an image: " + oiioError(""));
    const ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw InputError(path + ": the image is empty (" + std::to_string(spec.width) + "x" +
                         std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) +
                         " channels)");
    const int w = spec.width, h = spec.height, nc = spec.nchannels;
    if (int64_t(w) * int64_t(h) > options.maxPixels || nc > 64)
        throw InputError(path + ": the header claims " + std::to_string(w) + "x" +
                         std::to_string(h) + " pixels of " + std::to_string(nc) +
                         " channels, beyond the limit of " + std::to_string(options.maxPixels) +
                         " pixels and 64 channels (corrupt header, or an image too large to "
                         "hold in memory)");
    LoadedImage out;
    out.format = in->format_name();
    out.storedType = spec.format.c_str();
    int alpha = spec.alpha_channel;
    if (alpha < 0 && (nc == 2 || nc == 4)) alpha = nc - 1;  // GA / RGBA without the tag
    out.hasAlpha = alpha >= 0;
    const int colourChannels = nc - (out.hasAlpha ? 1 : 0);
    bool srgb = options.encoding == ColorEncoding::Srgb;
    if (options.encoding == ColorEncoding::Auto) {
        const std::string cs = spec.get_string_attribute("oiio:ColorSpace");
        srgb = !isFloatType(spec.format) && cs != "Linear" && cs != "linear";
    }
    // Every value is written below (or the read fails and the image is dropped).
    Image img = Image::uninitialised(w, h, out.hasAlpha ? 4 : 3);
    // Some readers (JPEG) fill a truncated file with grey and only record an error message, so
    // has_error() is checked as well as the return value.
    auto readInto = [&](TypeDesc type, void* buffer) {
        if (!in->read_image(0, 0, 0, nc, type, buffer) || in->has_error())
            throw InputError(path + ": cannot read pixels (truncated or corrupt?): " +
                             oiioError(in->geterror()));
        in->close();
    };
    if (srgb && spec.format == TypeDesc::UINT8) {
        // 8-bit sRGB (most photographs): bytes straight to linear through a table, no float copy.
        std::vector<uint8_t, DefaultInitAllocator<uint8_t>> bytes(size_t(w) * size_t(h) *
                                                                  size_t(nc));
        readInto(TypeDesc::UINT8, bytes.data());
        srgb8ToLinearImage(bytes.data(), nc, alpha, img);
    } else {
        // RGB and RGBA with alpha last are read straight into the image; other layouts go
        // through a scratch buffer and are rearranged.
        const bool direct = (nc == 3 && !out.hasAlpha) || (nc == 4 && alpha == 3);
        std::vector<float, DefaultInitAllocator<float>> raw(
            direct ? 0 : size_t(w) * size_t(h) * size_t(nc));
        readInto(TypeDesc::FLOAT, direct ? img.data() : raw.data());
        if (!direct)
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const float* s = &raw[(size_t(y) * size_t(w) + size_t(x)) * size_t(nc)];
                    float* d = img.pixel(x, y);
                    for (int c = 0; c < 3; ++c) d[c] = s[colourChannels >= 3 ? c : 0];
                    if (out.hasAlpha) d[3] = s[alpha];
                }
        const std::ptrdiff_t bad = options.allowNonFinite ? 0 : countNonFinite(img);
        if (bad > 0)
            throw InputError(path + ": " + std::to_string(bad) +
                             " pixel values are NaN or infinite; appear refuses them in every "
                             "verb (repair first, e.g. oiiotool IN --fixnan black -o FIXED)");
        if (srgb) srgbDecodeImage(img, img);
    }
    out.decodedFromSrgb = srgb;
    out.image = std::move(img);
    return out;
}

WriteOptions writeLike(const LoadedImage& input, const std::string& dataType) {
    WriteOptions o;
    o.dataType = dataType;
    o.keepType = input.storedType;
    return o;
}

bool canWriteFormat(const std::string& path) {
    auto out = ImageOutput::create(path);
    OIIO::geterror();  // clear the message of a failed lookup
    return out != nullptr;
}

namespace {

TypeDesc requestedType(const std::string& requested, const std::string& path) {
    if (requested == "uint8") return TypeDesc::UINT8;
    if (requested == "uint16") return TypeDesc::UINT16;
    if (requested == "half") return TypeDesc::HALF;
    if (requested == "float") return TypeDesc::FLOAT;
    throw InputError(path + ": unknown data type '" + requested +
                     "' (expected uint8, uint16, half or float)");
}

// The storage types each writer keeps as they are (others it converts).
bool formatStores(const std::string& formatName, TypeDesc t) {
    const auto b = TypeDesc::BASETYPE(t.basetype);
    if (formatName == "openexr") return b == TypeDesc::HALF || b == TypeDesc::FLOAT;
    if (formatName == "hdr" || formatName == "pfm") return b == TypeDesc::FLOAT;
    if (formatName == "tiff")
        return b == TypeDesc::UINT8 || b == TypeDesc::UINT16 || b == TypeDesc::HALF ||
               b == TypeDesc::FLOAT;
    if (formatName == "png" || formatName == "pnm")
        return b == TypeDesc::UINT8 || b == TypeDesc::UINT16;
    return b == TypeDesc::UINT8;
}

TypeDesc formatDefaultType(const std::string& formatName) {
    if (formatName == "openexr") return TypeDesc::HALF;
    if (formatName == "hdr" || formatName == "pfm") return TypeDesc::FLOAT;
    if (formatName == "tiff") return TypeDesc::UINT16;
    return TypeDesc::UINT8;
}

TypeDesc chooseDataType(const std::string& formatName, const WriteOptions& options,
                        const std::string& path) {
    if (!options.dataType.empty()) return requestedType(options.dataType, path);
    const std::string kept = files::writtenStorage(options.keepType);
    if (kept.empty()) return formatDefaultType(formatName);
    const TypeDesc keep = requestedType(kept, path);
    if (formatStores(formatName, keep)) return keep;
    // Deeper than 8 bits into a format of 8 or 16: 16, not the format's usual 8.
    if (keep != TypeDesc::UINT8 && formatStores(formatName, TypeDesc::UINT16))
        return TypeDesc::UINT16;
    return formatDefaultType(formatName);
}

}  // namespace

void writeImage(const std::string& path, ConstImageView image, const WriteOptions& options) {
    if (image.empty()) throw InputError(path + ": refusing to write an empty image");
    if (image.channels > 4)
        throw InputError(path + ": writer takes 1 to 4 channels (Y, YA, RGB, RGBA)");
    const std::ptrdiff_t bad = countNonFinite(image);
    if (bad > 0)
        throw InputError(path + ": refusing to write " + std::to_string(bad) +
                         " NaN or infinite pixel values");

    auto out = ImageOutput::create(path);
    if (!out)
        throw InputError(path + ": no image writer for this file extension: " + oiioError(""));
    const std::string formatName = out->format_name();
    const TypeDesc type = chooseDataType(formatName, options, path);
    // Radiance HDR stores RGB only: grey is written as three equal channels there.
    const int colour = image.channels >= 3 || formatName == "hdr" ? 3 : 1;
    const bool keepAlpha = (image.channels == 4 || image.channels == 2) && out->supports("alpha");
    const int nc = colour + (keepAlpha ? 1 : 0);

    bool srgb = options.encoding == ColorEncoding::Srgb;
    if (options.encoding == ColorEncoding::Auto) srgb = !isFloatType(type);
    // The stored channels are the view's first ones, in order (RGB of RGBA, Y of YA, alpha
    // last), so linear output is written straight from the view through its strides: no copy
    // of a large image. sRGB encoding, and grey written as RGB, go through a packed copy.
    const bool direct = !srgb && !(colour == 3 && image.channels < 3);
    Image pixels;
    if (!direct) {
        pixels = Image(image.width, image.height, nc);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                for (int c = 0; c < nc; ++c) {
                    const int from =
                        c < colour ? (image.channels >= 3 ? c : 0) : image.channels - 1;
                    pixels.at(x, y, c) = image.at(x, y, from);
                }
        if (srgb) {
            if (colour == 3) {
                srgbEncodeImage(pixels, pixels);
            } else {
                for (int y = 0; y < pixels.height(); ++y)
                    for (int x = 0; x < pixels.width(); ++x)
                        pixels.at(x, y, 0) = srgbEncodeF(pixels.at(x, y, 0));
            }
        }
    }
    const ConstImageView source = direct ? image : pixels.view();
    const auto xstride = OIIO::stride_t(source.pixelStride * OIIO::stride_t(sizeof(float)));
    const auto ystride = OIIO::stride_t(source.rowStride * OIIO::stride_t(sizeof(float)));
    // In strips of rows: OIIO converts what one call hands it to the file's type in a buffer of
    // that size, so one write_image call of a 12 Mpixel float image would first zero and fill a
    // 72 MB half copy. 256 rows is a multiple of every EXR compression's block height, so the
    // encoder's threads still get whole blocks.
    constexpr int kStripRows = 256;
    auto writePixels = [&] {
        for (int y = 0; y < source.height; y += kStripRows) {
            const int end = std::min(source.height, y + kStripRows);
            if (!out->write_scanlines(y, end, 0, TypeDesc::FLOAT, source.pixel(0, y), xstride,
                                      ystride))
                return false;
        }
        return true;
    };

    ImageSpec spec(image.width, image.height, nc, type);
    if (keepAlpha) spec.alpha_channel = colour;
    spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("oiio:ColorSpace", srgb ? "sRGB" : "Linear");
    spec.attribute("Software", "appear");

    // Formats whose writer through a proxy was verified here; TIFF's claims support but writes
    // files without required tags through a proxy (OIIO 2.4), so it takes the file path below.
    const bool checkedEncoder =
        out->supports("ioproxy") && (formatName == "png" || formatName == "jpeg" ||
                                     formatName == "openexr" || formatName == "hdr");
    if (checkedEncoder) {
        // The encoder writes through our proxy into a temporary sibling, every write checked
        // (OIIO's writers do not all report a full disk: PNG silently truncates), then fsync
        // and rename.
        detail::CheckedFileProxy file(path);
        if (!out->set_ioproxy(&file) || !out->open(path, spec) || !writePixels() || !out->close()) {
            const std::string e = oiioError(out->geterror());
            out.reset();  // before the proxy it writes to goes (its destructor would close)
            if (file.failed()) file.commit();  // throws the write's own reason (a full disk)
            throw InputError(path + ": cannot encode: " + e);
        }
        file.commit();
        return;
    }
    // Formats that only write to files: a temporary sibling, read back in full before the
    // rename, so a truncated file is never put in place.
    files::requireOutputFolder(path);
    std::error_code ec;
    const std::string tmp = files::temporarySibling(path);
    auto fail = [&](const std::string& what) {
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot write: " + what);
    };
    if (!out->open(tmp, spec)) fail(oiioError(out->geterror()));
    if (!writePixels()) {
        const std::string e = oiioError(out->geterror());
        out->close();
        fail(e);
    }
    if (!out->close()) fail(oiioError(out->geterror()));
    {
        auto check = ImageInput::open(tmp);
        std::vector<float> back(size_t(image.pixelCount()) * size_t(nc));
        if (!check || !check->read_image(0, 0, 0, nc, TypeDesc::FLOAT, back.data()))
            fail("the written file does not read back (disk full?)");
    }
    fs::rename(tmp, path, ec);
    if (ec) fail("cannot move the finished file into place: " + ec.message());
}

}  // namespace appear::oiio
