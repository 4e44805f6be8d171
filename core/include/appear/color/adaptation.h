#pragma once

#include <appear/color/types.h>

namespace appear {

// Chromatic adaptation transforms (von Kries-type): XYZ -> cone-like space (matrix M), scale by
// the ratio of destination to source white there, back to XYZ. A = M^-1 diag(M w_dst / M w_src) M.
enum class AdaptationMethod {
    XyzScaling,  // M = identity
    VonKries,    // M = Hunt-Pointer-Estevez cone fundamentals (normalised to equal-energy)
    Bradford,    // M = Lam's Bradford matrix (the sharpened one used by ICC profiles)
};

// The 3x3 XYZ -> XYZ matrix that maps colours seen under srcWhite to their corresponding colours
// under dstWhite. Throws InputError if a white has a non-positive cone response.
Mat3 adaptationMatrix(AdaptationMethod method, const Xyz& srcWhite, const Xyz& dstWhite);
Xyz adapt(const Xyz& c, AdaptationMethod method, const Xyz& srcWhite, const Xyz& dstWhite);

// Von Kries correction in a camera's or display's own RGB: each channel scaled by
// dst / src illuminant, so an object lit by `srcIlluminant` looks as under `dstIlluminant`
// (white balance). Throws InputError if srcIlluminant has a channel <= 0 or non-finite values.
Rgb vonKriesRgb(const Rgb& c, const Rgb& srcIlluminant, const Rgb& dstIlluminant = {1, 1, 1});

}  // namespace appear

#include <appear/image/image.h>

namespace appear {

// The batch form of vonKriesRgb over the first three channels (others copied); dst may be src.
void vonKriesRgbImage(ConstImageView src, ImageView dst, const Rgb& srcIlluminant,
                      const Rgb& dstIlluminant = {1, 1, 1}, int nthreads = 0);

}  // namespace appear
