#include <appear/oiio/manifold_filters.h>

#include <appear/util/error.h>

#include "imagebuf_access.h"

namespace appear::oiio {

using detail::guarded;
using detail::resolve;

bool chromaRoundTrip(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src,
                     const ChromaCoordinates& coords, const ChromaBits& bits, OIIO::ROI roi,
                     int nthreads, const ConditionalCodebooks* trained) {
    roi = resolve(src, roi);
    Image rgb;
    if (!detail::readRgb(src, roi, rgb, "chroma round trip")) {
        dst.errorfmt("{}", src.geterror());
        return false;
    }
    Image out;
    if (!guarded(dst, "chroma round trip", [&] {
            const ChromaCodes codes =
                trained ? encodeChromaTrained(rgb, coords, bits, *trained, nthreads)
                        : encodeChroma(rgb, coords, bits, {}, nthreads);
            out = decodeChroma(codes, coords, nthreads);
        }))
        return false;
    return detail::writeRgb(dst, src, roi, out, "chroma round trip");
}

OIIO::ImageBuf chromaRoundTrip(const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                               const ChromaBits& bits, OIIO::ROI roi, int nthreads,
                               const ConditionalCodebooks* trained) {
    OIIO::ImageBuf dst;
    chromaRoundTrip(dst, src, coords, bits, roi, nthreads, trained);
    return dst;
}

bool recolourRegion(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                    double target, const OIIO::ImageBuf* weight, OIIO::ROI roi, int nthreads) {
    roi = resolve(src, roi);
    Image rgb;
    std::vector<float> w;
    if (!detail::readRgb(src, roi, rgb, "recolour") ||
        !detail::readChannel0(weight, src, roi, w, "recolour: the weight")) {
        dst.errorfmt("{}", src.geterror());
        return false;
    }
    Image out;
    if (!guarded(dst, "recolour", [&] {
            out = std::move(suggestRecolourings(rgb, coords, w, {target}, nthreads).images[0]);
        }))
        return false;
    return detail::writeRgb(dst, src, roi, out, "recolour");
}

OIIO::ImageBuf recolourRegion(const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                              double target, const OIIO::ImageBuf* weight, OIIO::ROI roi,
                              int nthreads) {
    OIIO::ImageBuf dst;
    recolourRegion(dst, src, coords, target, weight, roi, nthreads);
    return dst;
}

bool stylize(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
             uint64_t seed, const OIIO::ImageBuf* labels, int bins, OIIO::ROI roi, int nthreads) {
    roi = resolve(src, roi);
    Image rgb;
    std::vector<float> lv;
    if (!detail::readRgb(src, roi, rgb, "stylize") ||
        !detail::readChannel0(labels, src, roi, lv, "stylize: the labels")) {
        dst.errorfmt("{}", src.geterror());
        return false;
    }
    Image out;
    if (!guarded(dst, "stylize", [&] {
            StylizeParams p;
            p.labelValues = lv;
            p.bins = bins;
            p.seeds = {seed};
            out = std::move(stylizeImage(rgb, coords, p, nthreads).images[0]);
        }))
        return false;
    return detail::writeRgb(dst, src, roi, out, "stylize");
}

OIIO::ImageBuf stylize(const OIIO::ImageBuf& src, const ChromaCoordinates& coords, uint64_t seed,
                       const OIIO::ImageBuf* labels, int bins, OIIO::ROI roi, int nthreads) {
    OIIO::ImageBuf dst;
    stylize(dst, src, coords, seed, labels, bins, roi, nthreads);
    return dst;
}

}  // namespace appear::oiio
