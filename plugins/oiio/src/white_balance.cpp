#include <appear/oiio/white_balance.h>

#include <OpenImageIO/imagebufalgo.h>

#include <appear/util/error.h>

namespace appear::oiio {
namespace {

// The ROI's first three channels as a packed float core image.
bool toImage(const OIIO::ImageBuf& src, OIIO::ROI roi, Image& out) {
    if (src.nchannels() < 3) {
        src.errorfmt("white balance: {} has {} channel(s); RGB is needed", src.name(), src.nchannels());
        return false;
    }
    out = Image(roi.width(), roi.height(), 3);
    OIIO::ROI rgb = roi;
    rgb.chbegin = 0, rgb.chend = 3;
    if (!src.get_pixels(rgb, OIIO::TypeDesc::FLOAT, out.data())) {
        src.errorfmt("white balance: cannot read the pixels of {}", src.name());
        return false;
    }
    return true;
}

bool toMask(const OIIO::ImageBuf* mask, const OIIO::ImageBuf& src, OIIO::ROI roi, std::vector<uint8_t>& out) {
    out.clear();
    if (!mask) return true;
    if (mask->spec().width != src.spec().width || mask->spec().height != src.spec().height) {
        src.errorfmt("white balance: the mask {} is {}x{}, the image {}x{}", mask->name(), mask->spec().width,
                     mask->spec().height, src.spec().width, src.spec().height);
        return false;
    }
    std::vector<float> m(size_t(roi.width()) * size_t(roi.height()));
    OIIO::ROI one = roi;
    one.chbegin = 0, one.chend = 1;
    if (!mask->get_pixels(one, OIIO::TypeDesc::FLOAT, m.data())) {
        src.errorfmt("white balance: cannot read the mask {}", mask->name());
        return false;
    }
    out.resize(m.size());
    for (size_t i = 0; i < m.size(); ++i) out[i] = m[i] >= 0.5f ? 1 : 0;  // NaN is outside
    return true;
}

OIIO::ROI resolve(const OIIO::ImageBuf& src, OIIO::ROI roi) { return roi.defined() ? roi : src.roi(); }

}  // namespace

bool whiteBalance(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const Rgb& illuminant, OIIO::ROI roi, int nthreads) {
    roi = resolve(src, roi);
    if (src.nchannels() < 3) {
        dst.errorfmt("white balance: {} has {} channel(s); RGB is needed", src.name(), src.nchannels());
        return false;
    }
    const Rgb g = correctionGains(illuminant);
    // Per-channel gains through ImageBufAlgo::mul (the host's own loop, its ROI and threads).
    std::vector<float> gains(size_t(src.nchannels()), 1.0f);
    gains[0] = float(g.r), gains[1] = float(g.g), gains[2] = float(g.b);
    if (!OIIO::ImageBufAlgo::mul(dst, src, gains, roi, nthreads)) {
        if (!dst.has_error()) dst.errorfmt("white balance: the correction failed");
        return false;
    }
    return true;
}

OIIO::ImageBuf whiteBalance(const OIIO::ImageBuf& src, const Rgb& illuminant, OIIO::ROI roi, int nthreads) {
    OIIO::ImageBuf dst;
    whiteBalance(dst, src, illuminant, roi, nthreads);
    return dst;
}

bool estimateIlluminant(IlluminantEstimate& out, const OIIO::ImageBuf& src, const OIIO::ImageBuf* mask,
                        BaselineMethod method, const BaselineParams& params, OIIO::ROI roi, int nthreads) {
    roi = resolve(src, roi);
    Image img;
    std::vector<uint8_t> m;
    if (!toImage(src, roi, img) || !toMask(mask, src, roi, m)) return false;
    try {
        out = estimateBaseline(img, m, method, params, nthreads);
    } catch (const InputError& e) {
        src.errorfmt("{}", e.what());
        return false;
    }
    return true;
}

bool estimateIlluminantOnManifold(OnManifoldEstimate& out, const OIIO::ImageBuf& src,
                                  const std::vector<std::pair<const OnManifoldClass*, const OIIO::ImageBuf*>>& classes,
                                  OIIO::ROI roi, int nthreads) {
    roi = resolve(src, roi);
    Image img;
    if (!toImage(src, roi, img)) return false;
    std::vector<ClassPixels> cp;
    for (const auto& [cls, mask] : classes) {
        ClassPixels c;
        c.manifold = cls;
        if (!toMask(mask, src, roi, c.mask)) return false;
        cp.push_back(std::move(c));
    }
    try {
        out = estimateOnManifold(img, cp, nthreads);
    } catch (const InputError& e) {
        src.errorfmt("{}", e.what());
        return false;
    }
    return true;
}

}  // namespace appear::oiio
