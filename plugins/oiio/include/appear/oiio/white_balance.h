#pragma once

// White balance as OpenImageIO filters, in ImageBufAlgo's style: `bool f(ImageBuf& dst, const
// ImageBuf& src, ..., ROI roi = {}, int nthreads = 0)` with errors on dst (or src for the
// estimators, which write nothing) and false, plus the value-returning form. Pixels are taken as
// linear RGB (the first three channels); further channels pass through. The science is
// core/balance.

#include <utility>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include <appear/balance/baselines.h>
#include <appear/balance/on_manifold.h>
#include <appear/balance/white_balance.h>

namespace appear::oiio {

// dst = src / illuminant (von Kries, the illuminant normalised to unit luminance), in `roi`.
bool whiteBalance(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const Rgb& illuminant,
                  OIIO::ROI roi = {}, int nthreads = 0);
OIIO::ImageBuf whiteBalance(const OIIO::ImageBuf& src, const Rgb& illuminant, OIIO::ROI roi = {},
                            int nthreads = 0);

// A classic estimate over `roi`, of the pixels where `mask` (one channel, same size; null = all)
// is >= 0.5.
bool estimateIlluminant(IlluminantEstimate& out, const OIIO::ImageBuf& src,
                        const OIIO::ImageBuf* mask, BaselineMethod method,
                        const BaselineParams& params = {}, OIIO::ROI roi = {}, int nthreads = 0);

// Classes for the on-manifold estimate: each manifold's table with its mask (one channel, same
// size as src, >= 0.5 = the class; null = the whole image).
using ManifoldClasses = std::vector<std::pair<const OnManifoldClass*, const OIIO::ImageBuf*>>;

// The on-manifold estimate from one or more classes, with an optional prior on the illuminant
// (e.g. lightLocusRec709 for sRGB images).
bool estimateIlluminantOnManifold(OnManifoldEstimate& out, const OIIO::ImageBuf& src,
                                  const ManifoldClasses& classes, OIIO::ROI roi = {},
                                  int nthreads = 0, const IlluminantPrior& prior = {});

// The whole white balance, as `appear wb` runs it (core's whiteBalance): the on-manifold estimate
// with its fallback to a classic method, or the classic method alone, then dst = src /
// illuminant in `roi`. `result` (optional) gets the illuminant and which method answered.
bool whiteBalance(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const ManifoldClasses& classes,
                  const WhiteBalanceParams& params, WhiteBalanceResult* result = nullptr,
                  OIIO::ROI roi = {}, int nthreads = 0);
OIIO::ImageBuf whiteBalance(const OIIO::ImageBuf& src, const ManifoldClasses& classes,
                            const WhiteBalanceParams& params, WhiteBalanceResult* result = nullptr,
                            OIIO::ROI roi = {}, int nthreads = 0);

}  // namespace appear::oiio
