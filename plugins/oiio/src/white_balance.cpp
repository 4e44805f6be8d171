#include <appear/oiio/white_balance.h>

#include <OpenImageIO/imagebufalgo.h>

#include <appear/util/error.h>

#include "imagebuf_access.h"

namespace appear::oiio {
namespace {

using detail::resolve;

bool toImage(const OIIO::ImageBuf& src, OIIO::ROI roi, Image& out) {
    return detail::readRgb(src, roi, out, "white balance");
}
bool toMask(const OIIO::ImageBuf* mask, const OIIO::ImageBuf& src, OIIO::ROI roi,
            std::vector<uint8_t>& out) {
    return detail::readMask(mask, src, roi, out, "white balance: the mask");
}

}  // namespace

bool whiteBalance(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const Rgb& illuminant,
                  OIIO::ROI roi, int nthreads) {
    roi = resolve(src, roi);
    if (src.nchannels() < 3) {
        dst.errorfmt("white balance: {} has {} channel(s); RGB is needed", src.name(),
                     src.nchannels());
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

OIIO::ImageBuf whiteBalance(const OIIO::ImageBuf& src, const Rgb& illuminant, OIIO::ROI roi,
                            int nthreads) {
    OIIO::ImageBuf dst;
    whiteBalance(dst, src, illuminant, roi, nthreads);
    return dst;
}

bool estimateIlluminant(IlluminantEstimate& out, const OIIO::ImageBuf& src,
                        const OIIO::ImageBuf* mask, BaselineMethod method,
                        const BaselineParams& params, OIIO::ROI roi, int nthreads) {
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

namespace {

bool toClassPixels(const ManifoldClasses& classes, const OIIO::ImageBuf& src, OIIO::ROI roi,
                   std::vector<ClassPixels>& out) {
    for (const auto& [cls, mask] : classes) {
        ClassPixels c;
        c.manifold = cls;
        if (!toMask(mask, src, roi, c.mask)) return false;
        out.push_back(std::move(c));
    }
    return true;
}

}  // namespace

bool estimateIlluminantOnManifold(OnManifoldEstimate& out, const OIIO::ImageBuf& src,
                                  const ManifoldClasses& classes, OIIO::ROI roi, int nthreads,
                                  const IlluminantPrior& prior) {
    roi = resolve(src, roi);
    Image img;
    std::vector<ClassPixels> cp;
    if (!toImage(src, roi, img) || !toClassPixels(classes, src, roi, cp)) return false;
    try {
        out = estimateOnManifold(img, cp, nthreads, prior);
    } catch (const InputError& e) {
        src.errorfmt("{}", e.what());
        return false;
    }
    return true;
}

bool whiteBalance(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const ManifoldClasses& classes,
                  const WhiteBalanceParams& params, WhiteBalanceResult* result, OIIO::ROI roi,
                  int nthreads) {
    roi = resolve(src, roi);
    Image img;
    std::vector<ClassPixels> cp;
    if (!toImage(src, roi, img) || !toClassPixels(classes, src, roi, cp)) return false;
    WhiteBalanceResult r;
    if (!detail::guarded(dst, "white balance",
                         [&] { r = estimateWhiteBalance(img, cp, params, nthreads); }))
        return false;
    if (result) *result = r;
    return whiteBalance(dst, src, r.illuminant, roi, nthreads);
}

OIIO::ImageBuf whiteBalance(const OIIO::ImageBuf& src, const ManifoldClasses& classes,
                            const WhiteBalanceParams& params, WhiteBalanceResult* result,
                            OIIO::ROI roi, int nthreads) {
    OIIO::ImageBuf dst;
    whiteBalance(dst, src, classes, params, result, roi, nthreads);
    return dst;
}

}  // namespace appear::oiio
