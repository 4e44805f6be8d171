#pragma once

// Laying images out on a canvas: contact sheets, swatches, palettes. The pixel loops hosts would
// otherwise write by hand.

#include <appear/image/image.h>

namespace appear {

// Sets every pixel of the rectangle [x, x + w) x [y, y + h), clipped to the image, to `values`
// (one value per channel of the image).
void fillRect(ImageView image, int x, int y, int w, int h, const float* values);

// Copies `src` into `dst` with its top-left corner at (x, y), clipped to dst. dst needs 4
// channels: src's first three channels are the colour (grey: its one channel thrice), its fourth
// the alpha (opaque without one).
void pasteRgba(ImageView dst, ConstImageView src, int x, int y);

// An RGBA image (straight alpha) composited over a solid `background` colour; the result's
// alpha is `alpha` everywhere (1: opaque).
Image flattenOver(ConstImageView rgba, const float background[3], float alpha = 1.0f);

}  // namespace appear
