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

namespace {

// The colour filters' common frame: the ROI's colour (and one channel of `aux`, e.g. weights or
// labels) read from src, `run` makes one RGB image per output, and output k (out(k)) becomes src
// with its colour replaced, written as ImageBufAlgo writes (only inside the ROI of an existing
// buffer).
template <class Out, class Run>
bool colourOutputs(const Out& out, std::string& error, const OIIO::ImageBuf& src,
                   const OIIO::ImageBuf* aux, OIIO::ROI roi, const char* what, const Run& run) {
    roi = resolve(src, roi);
    Image rgb;
    std::vector<float> channel;
    if (!detail::readRgb(src, roi, rgb, what) ||
        !detail::readChannel0(aux, src, roi, channel, what))
        return error = src.geterror(), false;
    std::vector<uint8_t> opaque;  // src's alpha as a mask: transparent pixels are not content
    if (src.nchannels() >= 4 && !detail::readAlphaMask(src, roi, opaque, what))
        return error = src.geterror(), false;
    std::vector<Image> images;
    if (!guarded(error, what, [&] { images = run(rgb, channel, opaque); })) return false;
    for (size_t k = 0; k < images.size(); ++k)
        if (!detail::writeRgb(out(k), src, roi, images[k], what))
            return error = out(k).geterror(), false;
    return true;
}

// The multi-output form: one buffer per output, none on failure.
template <class Run>
bool manyOutputs(std::vector<OIIO::ImageBuf>& dst, size_t count, std::string& error,
                 const OIIO::ImageBuf& src, const OIIO::ImageBuf* aux, OIIO::ROI roi,
                 const char* what, const Run& run) {
    dst.assign(count, OIIO::ImageBuf());
    const bool ok = colourOutputs([&](size_t k) -> OIIO::ImageBuf& { return dst[k]; }, error, src,
                                  aux, roi, what, run);
    if (!ok) dst.clear();
    return ok;
}

// The single-output form: into dst, the error on dst as ImageBufAlgo reports it.
template <class Run>
bool oneOutput(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const OIIO::ImageBuf* aux,
               OIIO::ROI roi, const char* what, const Run& run) {
    std::string error;
    if (colourOutputs([&](size_t) -> OIIO::ImageBuf& { return dst; }, error, src, aux, roi, what,
                      run))
        return true;
    if (!dst.has_error()) dst.errorfmt("{}", error);
    return false;
}

// The recolourings of a region to `targets`; `region` (optional) gets its position and size.
auto suggestionsRun(const ChromaCoordinates& coords, const std::vector<double>& targets,
                    Suggestions* region, int nthreads) {
    return [&coords, &targets, region, nthreads](const Image& rgb, const std::vector<float>& w,
                                                 const std::vector<uint8_t>&) {
        Suggestions sg = suggestRecolourings(rgb, coords, w, targets, nthreads);
        std::vector<Image> images = std::move(sg.images);
        if (region) *region = std::move(sg), region->images.clear();
        return images;
    };
}

// The stylizations for `seeds`; `segments` (optional) gets the segment count.
auto stylizeRun(const ChromaCoordinates& coords, const std::vector<uint64_t>& seeds, int bins,
                int32_t* segments, int nthreads) {
    return [&coords, &seeds, bins, segments, nthreads](const Image& rgb,
                                                       const std::vector<float>& labels,
                                                       const std::vector<uint8_t>& opaque) {
        StylizeParams p;
        p.labelValues = labels, p.mask = opaque, p.bins = bins, p.seeds = seeds;
        Stylized st = stylizeImage(rgb, coords, p, nthreads);
        if (segments) *segments = st.segments;
        return std::move(st.images);
    };
}

}  // namespace

bool recolourSuggestions(std::vector<OIIO::ImageBuf>& dst, std::string& error,
                         const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                         const std::vector<double>& targets, const OIIO::ImageBuf* weight,
                         Suggestions* region, OIIO::ROI roi, int nthreads) {
    return manyOutputs(dst, targets.size(), error, src, weight, roi, "recolour",
                       suggestionsRun(coords, targets, region, nthreads));
}

bool recolourRegion(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                    double target, const OIIO::ImageBuf* weight, OIIO::ROI roi, int nthreads) {
    const std::vector<double> targets{target};
    return oneOutput(dst, src, weight, roi, "recolour",
                     suggestionsRun(coords, targets, nullptr, nthreads));
}

OIIO::ImageBuf recolourRegion(const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                              double target, const OIIO::ImageBuf* weight, OIIO::ROI roi,
                              int nthreads) {
    OIIO::ImageBuf dst;
    recolourRegion(dst, src, coords, target, weight, roi, nthreads);
    return dst;
}

bool stylizeVariants(std::vector<OIIO::ImageBuf>& dst, std::string& error,
                     const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                     const std::vector<uint64_t>& seeds, const OIIO::ImageBuf* labels, int bins,
                     int32_t* segments, OIIO::ROI roi, int nthreads) {
    return manyOutputs(dst, seeds.size(), error, src, labels, roi, "stylize",
                       stylizeRun(coords, seeds, bins, segments, nthreads));
}

bool stylize(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
             uint64_t seed, const OIIO::ImageBuf* labels, int bins, OIIO::ROI roi, int nthreads) {
    const std::vector<uint64_t> seeds{seed};
    return oneOutput(dst, src, labels, roi, "stylize",
                     stylizeRun(coords, seeds, bins, nullptr, nthreads));
}

OIIO::ImageBuf stylize(const OIIO::ImageBuf& src, const ChromaCoordinates& coords, uint64_t seed,
                       const OIIO::ImageBuf* labels, int bins, OIIO::ROI roi, int nthreads) {
    OIIO::ImageBuf dst;
    stylize(dst, src, coords, seed, labels, bins, roi, nthreads);
    return dst;
}

}  // namespace appear::oiio
