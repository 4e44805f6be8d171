#include "imagebuf_access.h"

#include <algorithm>

#include <OpenImageIO/imagebufalgo.h>

namespace appear::oiio::detail {

bool readRgb(const OIIO::ImageBuf& src, OIIO::ROI roi, Image& out, const char* what) {
    if (src.nchannels() < 3) {
        src.errorfmt("{}: {} has {} channel(s); RGB is needed", what, src.name(), src.nchannels());
        return false;
    }
    out = Image(roi.width(), roi.height(), 3);
    OIIO::ROI rgb = roi;
    rgb.chbegin = 0, rgb.chend = 3;
    if (!src.get_pixels(rgb, OIIO::TypeDesc::FLOAT, out.data())) {
        src.errorfmt("{}: cannot read the pixels of {}", what, src.name());
        return false;
    }
    return true;
}

bool readPixels(const OIIO::ImageBuf& src, OIIO::ROI roi, Image& out, const char* what) {
    if (src.nchannels() < 3) {
        src.errorfmt("{}: {} has {} channel(s); RGB or RGBA is needed", what, src.name(),
                     src.nchannels());
        return false;
    }
    const int c = std::min(src.nchannels(), 4);
    out = Image(roi.width(), roi.height(), c);
    OIIO::ROI r = roi;
    r.chbegin = 0, r.chend = c;
    if (!src.get_pixels(r, OIIO::TypeDesc::FLOAT, out.data())) {
        src.errorfmt("{}: cannot read the pixels of {}", what, src.name());
        return false;
    }
    return true;
}

bool writePixels(OIIO::ImageBuf& dst, OIIO::ROI roi, const Image& pixels, const char* what) {
    if (pixels.width() != roi.width() || pixels.height() != roi.height()) {
        dst.errorfmt("{}: the result does not match the region", what);
        return false;
    }
    if (!dst.initialized()) {
        OIIO::ImageSpec spec(roi.width(), roi.height(), pixels.channels(), OIIO::TypeDesc::FLOAT);
        spec.x = roi.xbegin, spec.y = roi.ybegin;
        spec.full_x = spec.x, spec.full_y = spec.y, spec.full_width = spec.width,
        spec.full_height = spec.height;
        if (pixels.channels() == 4) spec.alpha_channel = 3;
        dst.reset(spec);
    } else if (dst.nchannels() < pixels.channels()) {
        dst.errorfmt("{}: {} has {} channels, the result {}", what, dst.name(), dst.nchannels(),
                     pixels.channels());
        return false;
    }
    OIIO::ROI r = roi;
    r.chbegin = 0, r.chend = pixels.channels();
    if (!dst.set_pixels(r, OIIO::TypeDesc::FLOAT, pixels.data())) {
        dst.errorfmt("{}: cannot write the result", what);
        return false;
    }
    return true;
}

bool readChannel0(const OIIO::ImageBuf* buf, const OIIO::ImageBuf& src, OIIO::ROI roi,
                  std::vector<float>& out, const char* what) {
    out.clear();
    if (!buf) return true;
    if (buf->spec().width != src.spec().width || buf->spec().height != src.spec().height) {
        src.errorfmt("{}: {} is {}x{}, the image {}x{}", what, buf->name(), buf->spec().width,
                     buf->spec().height, src.spec().width, src.spec().height);
        return false;
    }
    out.resize(size_t(roi.width()) * size_t(roi.height()));
    OIIO::ROI one = roi;
    one.chbegin = 0, one.chend = 1;
    if (!buf->get_pixels(one, OIIO::TypeDesc::FLOAT, out.data())) {
        src.errorfmt("{}: cannot read {}", what, buf->name());
        return false;
    }
    return true;
}

bool readMask(const OIIO::ImageBuf* mask, const OIIO::ImageBuf& src, OIIO::ROI roi,
              std::vector<uint8_t>& out, const char* what) {
    std::vector<float> m;
    if (!readChannel0(mask, src, roi, m, what)) return false;
    out.resize(m.size());
    for (size_t i = 0; i < m.size(); ++i) out[i] = m[i] >= 0.5f ? 1 : 0;  // NaN is outside
    return true;
}

bool readAlphaMask(const OIIO::ImageBuf& src, OIIO::ROI roi, std::vector<uint8_t>& out,
                   const char* what) {
    std::vector<float> a(size_t(roi.width()) * size_t(roi.height()));
    OIIO::ROI alpha = roi;
    alpha.chbegin = 3, alpha.chend = 4;
    if (!src.get_pixels(alpha, OIIO::TypeDesc::FLOAT, a.data())) {
        src.errorfmt("{}: cannot read the alpha of {}", what, src.name());
        return false;
    }
    out.resize(a.size());
    for (size_t i = 0; i < a.size(); ++i) out[i] = a[i] >= 0.5f ? 1 : 0;  // NaN is transparent
    return true;
}

bool writeRgb(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, OIIO::ROI roi, const Image& rgb,
              const char* what) {
    // As ImageBufAlgo does: an uninitialised dst becomes the ROI; an existing one is written only
    // inside the ROI (all channels from src, then the colour).
    if (&dst != &src && !OIIO::ImageBufAlgo::copy(dst, src, OIIO::TypeUnknown, roi)) {
        if (!dst.has_error()) dst.errorfmt("{}: cannot copy {}", what, src.name());
        return false;
    }
    OIIO::ROI three = roi;
    three.chbegin = 0, three.chend = 3;
    if (!dst.set_pixels(three, OIIO::TypeDesc::FLOAT, rgb.data())) {
        dst.errorfmt("{}: cannot write the result", what);
        return false;
    }
    return true;
}

}  // namespace appear::oiio::detail
