#pragma once

// Masks and single channels of images: the helpers hosts would otherwise write as pixel loops.

#include <cstdint>
#include <vector>

#include <appear/image/image.h>

namespace appear {

// A selection of an image's pixels: one byte per pixel, row-major, non-zero = selected; an empty
// mask selects every pixel. Core's one mask type (class pixels, background removal, regions).
using Mask = std::vector<uint8_t>;

// Channel `channel` of every pixel, row-major (a mask file's weights, an alpha channel). Throws
// InputError for a channel the image does not have.
std::vector<float> channelValues(ConstImageView image, int channel);

// Channel `channel` as a one-channel view of the same pixels (no copy): a mask or weight map
// seen where it is stored, e.g. the alpha of an RGBA image. Throws InputError for a channel the
// image does not have.
ConstImageView channelView(ConstImageView image, int channel);

// Channel `channel` of every pixel as 8 bits: clamped to [0, 1] and rounded, NaN as 0 (an alpha
// channel kept at a format's 8 bits). Throws InputError for a channel the image does not have.
std::vector<uint8_t> channelBytes(ConstImageView image, int channel);

// The first three channels of `rgb` with `alpha` (8 bits per pixel, row-major) as a fourth.
// One alpha byte per pixel (a broken contract otherwise).
Image withAlphaBytes(ConstImageView rgb, const std::vector<uint8_t>& alpha);

// The pixels whose channel `channel` is >= threshold (NaN is never selected).
Mask maskFromChannel(ConstImageView image, int channel, float threshold = 0.5f);

// The pixels both select; an empty mask selects every pixel, so the other one is returned.
// Throws InputError for two non-empty masks of different sizes.
Mask intersectMasks(const Mask& a, const Mask& b);

// The mask as a one-channel image of 0 and 1 (to look at or write out); empty: all ones.
Image maskImage(const Mask& mask, int width, int height);

}  // namespace appear
