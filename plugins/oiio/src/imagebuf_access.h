#pragma once

// Moving pixels between OIIO ImageBufs and core images for the filters: private to plugins/oiio.
// Errors go on the buffer named, as ImageBufAlgo does, and the functions return false.

#include <cstdint>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include <appear/image/image.h>
#include <appear/util/error.h>

namespace appear::oiio::detail {

inline OIIO::ROI resolve(const OIIO::ImageBuf& src, OIIO::ROI roi) {
    return roi.defined() ? roi : src.roi();
}

// The ROI's first three channels as a packed float core image.
bool readRgb(const OIIO::ImageBuf& src, OIIO::ROI roi, Image& out, const char* what);

// A one-channel buffer of src's size, read over the ROI as floats; empty when `buf` is null.
bool readChannel0(const OIIO::ImageBuf* buf, const OIIO::ImageBuf& src, OIIO::ROI roi,
                  std::vector<float>& out, const char* what);

// >= 0.5 is in (NaN is outside); empty when `mask` is null.
bool readMask(const OIIO::ImageBuf* mask, const OIIO::ImageBuf& src, OIIO::ROI roi,
              std::vector<uint8_t>& out, const char* what);

// src's 4th channel over the ROI as a mask (>= 0.5 is opaque, as every --mask alpha), for filters
// that leave transparent pixels as they are.
bool readAlphaMask(const OIIO::ImageBuf& src, OIIO::ROI roi, std::vector<uint8_t>& out,
                   const char* what);

// The ROI's pixels as RGB, or RGBA when src has a 4th channel (further channels are left out).
bool readPixels(const OIIO::ImageBuf& src, OIIO::ROI roi, Image& out, const char* what);

// dst over the ROI = `pixels` (all its channels). An uninitialised dst becomes a float buffer of
// the ROI with pixels' channels; an existing one must have at least as many channels.
bool writePixels(OIIO::ImageBuf& dst, OIIO::ROI roi, const Image& pixels, const char* what);

// dst over the ROI = src with its first three channels replaced by `rgb` (further channels pass
// through); an uninitialised dst becomes the ROI, as in ImageBufAlgo.
bool writeRgb(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, OIIO::ROI roi, const Image& rgb,
              const char* what);

// Runs a core step that may throw InputError: false, with "what: message" in `error`.
template <class F>
bool guarded(std::string& error, const char* what, const F& f) {
    try {
        f();
        return true;
    } catch (const InputError& e) {
        error = std::string(what) + ": " + e.what();
        return false;
    }
}
// The same with the message on `dst`, as ImageBufAlgo reports errors.
template <class F>
bool guarded(OIIO::ImageBuf& dst, const char* what, const F& f) {
    std::string error;
    if (guarded(error, what, f)) return true;
    dst.errorfmt("{}", error);
    return false;
}

}  // namespace appear::oiio::detail
