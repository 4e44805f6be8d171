#pragma once

#include <appear/image/image.h>

namespace appear {

// The working canvas of a class (thesis §6.2: instances centred on a constant background): an
// image (linear RGB, with alpha as a 4th channel or opaque) scaled to fit size x size with its
// aspect ratio kept (area-averaged, alpha premultiplied so colours do not bleed), centred.
// Returns 4 channels: the straight colour (the background colour where alpha is 0) and alpha
// (0 outside the image). Throws InputError for an empty image or size < 8.
struct CanvasParams {
    int size = 256;
    float background[3] = {1.0f, 1.0f, 1.0f};  // linear RGB behind the alpha
};
Image toCanvas(ConstImageView image, const CanvasParams& params = {}, int nthreads = 0);

// Where toCanvas puts a width x height image on a canvas of `size`: the rectangle it covers.
struct CanvasRegion {
    int x = 0, y = 0, width = 0, height = 0;
};
CanvasRegion canvasRegion(int width, int height, int size);

// The canvas as the alignment sees it: colour composited over the background, in CIELAB
// (3 channels).
Image canvasLab(ConstImageView canvas, const CanvasParams& params = {}, int nthreads = 0);

}  // namespace appear
