#pragma once

#include <cstdint>
#include <vector>

#include <appear/image/image.h>
#include <appear/manifold/manifold.h>

namespace appear {

// Colour compression in manifold coordinates (thesis §7.4.2): CIELAB lightness is kept as it is
// and the chroma is sent as a position t (t1, t2) on the manifold plus a residual, each
// quantised to a few bits over the image's range (0 bits drops a coordinate). The chroma is
// taken relative to lightness, (a, b) / (L + 16), which pure shading leaves unchanged; t is the
// manifold sample whose relative chroma is nearest, and the residual is taken against the
// manifold at the quantised t (closed loop), so nothing the decoder cannot see is assumed.
// Uniform CIELAB and sRGB quantisation at the same bits are the baselines.
//
// Status (issue 5, in progress): correct and finite (tests/unit/manifold/compression_test.cpp),
// but not yet better than uniform CIELAB at equal bits on a synthetic class: at 4+3+3 bits the
// mean CIEDE2000 was 0.37 against 0.19 for CIELAB 5+5 (docs/balance.md has the next steps).

struct ChromaBits {
    int t[2] = {6, 0};       // t1 (and t2 for a patch); 0..16 bits each
    int residual[2] = {0, 0};  // the relative-chroma residual, delta a and delta b; 0..16 bits each
    void validate(int manifoldDim) const;  // throws InputError
    int chromaBits() const { return t[0] + t[1] + residual[0] + residual[1]; }
};

// Codes for one image: lightness as is, and one code per coordinate per pixel, each coordinate
// quantised uniformly over the image's own range of it (side information, like the CIELAB
// baseline's a and b ranges, not counted in the bits).
struct ChromaCodes {
    int width = 0, height = 0;
    ChromaBits bits;
    std::vector<float> lightness;                 // CIELAB L per pixel
    std::vector<std::vector<uint16_t>> codes;     // t1, t2, delta a, delta b (empty when 0 bits)
    double lo[4] = {0, 0, 0, 0}, hi[4] = {1, 1, 0, 0};  // each coordinate's range in this image
};

// Encodes a linear RGB image (first three channels). Parallel over rows.
ChromaCodes encodeChroma(ConstImageView linear, const Manifold& manifold, const ChromaBits& bits, int nthreads = 0);
// Decodes to linear RGB (3 channels).
Image decodeChroma(const ChromaCodes& codes, const Manifold& manifold, int nthreads = 0);

// Baselines at a bit budget: CIELAB with lightness kept and a, b quantised uniformly over the
// image's own range of each (the range is side information, not counted), and sRGB-encoded
// R, G, B quantised uniformly over [0, 1] with `bitsPerChannel` each.
Image quantizeLabChroma(ConstImageView linear, int bitsA, int bitsB, int nthreads = 0);
Image quantizeSrgb(ConstImageView linear, int bitsPerChannel, int nthreads = 0);

}  // namespace appear
