#pragma once

#include <cstddef>
#include <vector>

#include <appear/util/memory.h>

namespace appear {

// Non-owning view of interleaved float pixels: `channels` values per pixel (RGB, RGBA, a single
// channel...). Strides are in floats, so a view can address a region of a larger buffer or a
// host's memory without copying. Colour is linear unless a function says otherwise.
struct ImageView {
    float* data = nullptr;
    int width = 0;
    int height = 0;
    int channels = 0;
    std::ptrdiff_t pixelStride = 0;  // floats between horizontally adjacent pixels
    std::ptrdiff_t rowStride = 0;    // floats between vertically adjacent pixels

    // A tightly packed view over w*h*c floats.
    static ImageView packed(float* data, int w, int h, int c);
    float* pixel(int x, int y) const { return data + y * rowStride + x * pixelStride; }
    float& at(int x, int y, int c) const { return pixel(x, y)[c]; }
    std::ptrdiff_t pixelCount() const { return std::ptrdiff_t(width) * height; }
    bool empty() const { return width <= 0 || height <= 0; }
    // The sub-rectangle [x, x+w) x [y, y+h); must lie inside this view.
    ImageView region(int x, int y, int w, int h) const;
};

// Read-only counterpart of ImageView; an ImageView converts to it implicitly.
struct ConstImageView {
    const float* data = nullptr;
    int width = 0;
    int height = 0;
    int channels = 0;
    std::ptrdiff_t pixelStride = 0;
    std::ptrdiff_t rowStride = 0;

    ConstImageView() = default;
    ConstImageView(const ImageView& v)  // NOLINT: implicit by design, like const T* from T*
        : data(v.data),
          width(v.width),
          height(v.height),
          channels(v.channels),
          pixelStride(v.pixelStride),
          rowStride(v.rowStride) {}
    static ConstImageView packed(const float* data, int w, int h, int c);
    const float* pixel(int x, int y) const { return data + y * rowStride + x * pixelStride; }
    float at(int x, int y, int c) const { return pixel(x, y)[c]; }
    std::ptrdiff_t pixelCount() const { return std::ptrdiff_t(width) * height; }
    bool empty() const { return width <= 0 || height <= 0; }
    ConstImageView region(int x, int y, int w, int h) const;
};

// Owning, tightly packed float image (interleaved channels, linear colour by convention).
class Image {
  public:
    Image() = default;
    // A w x h image of c channels, every value set to fill. Throws InputError on negative sizes
    // or c outside [1, 64].
    Image(int width, int height, int channels, float fill = 0.0f);
    // A packed copy of any view.
    static Image copyOf(ConstImageView view);
    // A w x h image of c channels whose values are not set: for a reader about to write every
    // one of them (a decoder), which would otherwise pay for a zeroing pass first.
    static Image uninitialised(int width, int height, int channels);

    int width() const { return m_width; }
    int height() const { return m_height; }
    int channels() const { return m_channels; }
    bool empty() const { return m_width == 0 || m_height == 0; }
    std::ptrdiff_t pixelCount() const { return std::ptrdiff_t(m_width) * m_height; }

    float* data() { return m_data.data(); }
    const float* data() const { return m_data.data(); }
    using Values = std::vector<float, DefaultInitAllocator<float>>;
    Values& values() { return m_data; }
    const Values& values() const { return m_data; }

    float* pixel(int x, int y) {
        return m_data.data() + (std::ptrdiff_t(y) * m_width + x) * m_channels;
    }
    const float* pixel(int x, int y) const {
        return m_data.data() + (std::ptrdiff_t(y) * m_width + x) * m_channels;
    }
    float& at(int x, int y, int c) { return pixel(x, y)[c]; }
    float at(int x, int y, int c) const { return pixel(x, y)[c]; }

    ImageView view();
    ConstImageView view() const;
    ConstImageView constView() const { return view(); }
    operator ImageView() { return view(); }  // NOLINT: pass an Image where a view is taken
    operator ConstImageView() const { return view(); }  // NOLINT

  private:
    int m_width = 0;
    int m_height = 0;
    int m_channels = 0;
    Values m_data;
};

// Throws InputError (naming `what`) unless the two views have the same width and height.
void requireSameSize(ConstImageView a, ConstImageView b, const char* what);
// Throws InputError (naming `what`) unless the view has at least `minChannels` channels and is
// not empty.
void requireChannels(ConstImageView v, int minChannels, const char* what);
// A copy of `base` (any channels >= 3) with its first three channels taken from `rgb` (same size):
// a filter's colour result put back with the input's alpha and further channels.
Image withColourOf(ConstImageView base, ConstImageView rgb);
// The view as RGBA: its own alpha when it has a fourth channel, opaque otherwise.
Image asRgba(ConstImageView v);

// The number of non-finite (NaN or infinite) values in the view.
std::ptrdiff_t countNonFinite(ConstImageView v);

}  // namespace appear
