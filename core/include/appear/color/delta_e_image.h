#pragma once

#include <cstdint>
#include <span>

#include <appear/image/image.h>

namespace appear {

// Per-pixel CIEDE2000 between two linear Rec.709 RGB images of the same size: a 1-channel map.
// (It lives in color rather than image because it is colour science; image sits below color.)
Image deltaE2000Map(ConstImageView a, ConstImageView b, int nthreads = 0);

// Summary of a difference map: mean, 95th percentile and maximum, over finite values.
struct DeltaEStats {
    double mean = 0, p95 = 0, max = 0;
};
// Over the pixels `mask` selects (one byte per pixel, non-zero = in; empty = all); non-finite
// values are skipped. All zero when nothing is selected.
DeltaEStats summarizeDeltaE(ConstImageView map, std::span<const uint8_t> mask = {});

}  // namespace appear
