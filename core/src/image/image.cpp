#include <appear/image/image.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/memory.h>

namespace appear {

ImageView ImageView::packed(float* data, int w, int h, int c) {
    return {data, w, h, c, c, std::ptrdiff_t(w) * c};
}

ImageView ImageView::region(int x, int y, int w, int h) const {
    APPEAR_CHECK(x >= 0 && y >= 0 && w >= 0 && h >= 0 && x + w <= width && y + h <= height);
    return {pixel(x, y), w, h, channels, pixelStride, rowStride};
}

ConstImageView ConstImageView::packed(const float* data, int w, int h, int c) {
    ConstImageView v;
    v.data = data;
    v.width = w;
    v.height = h;
    v.channels = c;
    v.pixelStride = c;
    v.rowStride = std::ptrdiff_t(w) * c;
    return v;
}

ConstImageView ConstImageView::region(int x, int y, int w, int h) const {
    APPEAR_CHECK(x >= 0 && y >= 0 && w >= 0 && h >= 0 && x + w <= width && y + h <= height);
    ConstImageView v = *this;
    v.data = pixel(x, y);
    v.width = w;
    v.height = h;
    return v;
}

namespace {

void requireShape(int width, int height, int channels) {
    if (width < 0 || height < 0)
        throw InputError("image size must not be negative, got " + std::to_string(width) + "x" +
                         std::to_string(height));
    if (channels < 1 || channels > 64)
        throw InputError("image channel count must be in [1, 64], got " + std::to_string(channels));
}

}  // namespace

Image::Image(int width, int height, int channels, float fill)
    : m_width(width), m_height(height), m_channels(channels) {
    requireShape(width, height, channels);
    const size_t n = size_t(width) * size_t(height) * size_t(channels);
    m_data.reserve(n);
    adviseHugePages(m_data.data(), n * sizeof(float));
    m_data.assign(n, fill);
}

Image Image::uninitialised(int width, int height, int channels) {
    requireShape(width, height, channels);
    Image img;
    img.m_width = width, img.m_height = height, img.m_channels = channels;
    const size_t n = size_t(width) * size_t(height) * size_t(channels);
    img.m_data.reserve(n);
    adviseHugePages(img.m_data.data(), n * sizeof(float));
    img.m_data.resize(n);  // default-initialised: nothing written
    return img;
}

Image Image::copyOf(ConstImageView v) {
    Image img(v.width, v.height, v.channels);
    for (int y = 0; y < v.height; ++y)
        for (int x = 0; x < v.width; ++x)
            for (int c = 0; c < v.channels; ++c) img.at(x, y, c) = v.at(x, y, c);
    return img;
}

ImageView Image::view() {
    return ImageView::packed(m_data.data(), m_width, m_height, m_channels);
}

ConstImageView Image::view() const {
    return ConstImageView::packed(m_data.data(), m_width, m_height, m_channels);
}

void requireSameSize(ConstImageView a, ConstImageView b, const char* what) {
    if (a.width != b.width || a.height != b.height)
        throw InputError(std::string(what) + ": image sizes differ (" + std::to_string(a.width) +
                         "x" + std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                         std::to_string(b.height) + ")");
}

Image asRgba(ConstImageView v) {
    requireChannels(v, 3, "asRgba");
    Image out(v.width, v.height, 4);
    for (int y = 0; y < v.height; ++y)
        for (int x = 0; x < v.width; ++x) {
            const float* p = v.pixel(x, y);
            float* o = out.pixel(x, y);
            for (int c = 0; c < 3; ++c) o[c] = p[c];
            o[3] = v.channels >= 4 ? p[3] : 1.0f;
        }
    return out;
}

Image withColourOf(ConstImageView base, ConstImageView rgb) {
    requireSameSize(base, rgb, "withColourOf");
    requireChannels(base, 3, "withColourOf");
    requireChannels(rgb, 3, "withColourOf");
    Image out = Image::copyOf(base);
    for (int y = 0; y < base.height; ++y)
        for (int x = 0; x < base.width; ++x) {
            const float* s = rgb.pixel(x, y);
            float* d = out.pixel(x, y);
            d[0] = s[0], d[1] = s[1], d[2] = s[2];
        }
    return out;
}

void requireChannels(ConstImageView v, int minChannels, const char* what) {
    if (v.empty()) throw InputError(std::string(what) + ": the image is empty (0 pixels)");
    if (v.channels < minChannels)
        throw InputError(std::string(what) + ": needs at least " + std::to_string(minChannels) +
                         " channels, the image has " + std::to_string(v.channels));
}

std::ptrdiff_t countNonFinite(ConstImageView v) {
    // A float is NaN or infinite when its exponent bits are all ones: an integer test, so the
    // loop over a packed row vectorises (a writer checks every image it writes).
    auto nonFinite = [](float f) {
        return int64_t((std::bit_cast<uint32_t>(f) & 0x7f800000u) == 0x7f800000u);
    };
    std::ptrdiff_t n = 0;
    for (int y = 0; y < v.height; ++y) {
        const float* row = v.pixel(0, y);
        if (v.pixelStride == v.channels) {
            const std::ptrdiff_t count = std::ptrdiff_t(v.width) * v.channels;
            int64_t rowCount = 0;
            for (std::ptrdiff_t i = 0; i < count; ++i) rowCount += nonFinite(row[i]);
            n += std::ptrdiff_t(rowCount);
        } else {
            for (int x = 0; x < v.width; ++x)
                for (int c = 0; c < v.channels; ++c) n += nonFinite(v.at(x, y, c));
        }
    }
    return n;
}

}  // namespace appear
