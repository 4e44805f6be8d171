#pragma once

// Compression, recolouring and stylization in a manifold's coordinates as OpenImageIO filters,
// in ImageBufAlgo's style (see white_balance.h): `bool f(ImageBuf& dst, const ImageBuf& src, ...,
// ROI roi = {}, int nthreads = 0)` with the error on dst and false, plus the value-returning form.
// Pixels are linear RGB (the first three channels); alpha and further channels pass through. As
// in ImageBufAlgo, an uninitialised dst becomes the ROI, and an existing one is written only inside
// it. The science is core/manifold (compression.h, recolour.h).

#include <cstdint>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include <appear/manifold/compression.h>
#include <appear/manifold/recolour.h>

namespace appear::oiio {

// What the image looks like after compression at these bits: encode, then decode, in the ROI
// (the quantisers' ranges are the ROI's own, or a class's trained codebooks, fitted with these
// bits by fitChromaCodebooks).
bool chromaRoundTrip(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src,
                     const ChromaCoordinates& coords, const ChromaBits& bits, OIIO::ROI roi = {},
                     int nthreads = 0, const ConditionalCodebooks* trained = nullptr);
OIIO::ImageBuf chromaRoundTrip(const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                               const ChromaBits& bits, OIIO::ROI roi = {}, int nthreads = 0,
                               const ConditionalCodebooks* trained = nullptr);

// A region (weights from the first channel of `weight`, same size as src, in [0, 1]; null = the
// whole ROI) moved to manifold position `target`, keeping lightness and texture.
bool recolourRegion(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                    double target, const OIIO::ImageBuf* weight = nullptr, OIIO::ROI roi = {},
                    int nthreads = 0);
OIIO::ImageBuf recolourRegion(const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                              double target, const OIIO::ImageBuf* weight = nullptr,
                              OIIO::ROI roi = {}, int nthreads = 0);

// Recolouring suggestions, as `appear suggest` makes them: the region recoloured to each of
// `targets` (one dst per target, each like recolourRegion's), analysed once. `region` (optional)
// gets where the region sat on the manifold and its size (its images are left empty). On
// failure dst is empty and the message is in `error`.
bool recolourSuggestions(std::vector<OIIO::ImageBuf>& dst, std::string& error,
                         const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                         const std::vector<double>& targets, const OIIO::ImageBuf* weight = nullptr,
                         Suggestions* region = nullptr, OIIO::ROI roi = {}, int nthreads = 0);

// Stylization: every segment to a new seeded manifold position. Segments are the distinct values
// of `labels`' first channel (0 = keep; null = automatic, `bins` position bins); pixels that
// src's alpha (a 4th channel) marks transparent are left as they are.
bool stylize(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
             uint64_t seed, const OIIO::ImageBuf* labels = nullptr, int bins = 1,
             OIIO::ROI roi = {}, int nthreads = 0);
OIIO::ImageBuf stylize(const OIIO::ImageBuf& src, const ChromaCoordinates& coords, uint64_t seed,
                       const OIIO::ImageBuf* labels = nullptr, int bins = 1, OIIO::ROI roi = {},
                       int nthreads = 0);

// Stylization variants, as `appear stylize` makes them: one dst per seed, the segmentation done
// once; `segments` (optional) gets the number of segments. On failure dst is empty and the
// message is in `error`.
bool stylizeVariants(std::vector<OIIO::ImageBuf>& dst, std::string& error,
                     const OIIO::ImageBuf& src, const ChromaCoordinates& coords,
                     const std::vector<uint64_t>& seeds, const OIIO::ImageBuf* labels = nullptr,
                     int bins = 1, int32_t* segments = nullptr, OIIO::ROI roi = {},
                     int nthreads = 0);

}  // namespace appear::oiio
