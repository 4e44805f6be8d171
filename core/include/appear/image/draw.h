#pragma once

// Painting vector strokes into images: the JSON stroke polylines of `appear subspace edit` and
// the edges of the alignment-graph picture.

#include <span>
#include <vector>

#include <appear/image/image.h>

namespace appear {

struct Point2 {
    double x = 0, y = 0;
};

// A round-capped, round-joined polyline of `width` pixels, anti-aliased, painted "over" into a
// straight-alpha RGBA image with `rgba` (straight colour, alpha the opacity). A pixel's coverage
// is clamp(width / 2 + 0.5 − distance from its centre to the polyline, 0, 1), taken once per
// polyline (the minimum distance over its segments), so joints are not painted twice. One point
// paints a dot. Points are in pixels, (0, 0) the top-left corner; points outside the image paint
// what falls inside. Non-finite points or width are refused with InputError.
void drawPolyline(ImageView image, std::span<const Point2> points, double width,
                  const float rgba[4]);

// A stroke as a painting tool records it: a polyline, its width in pixels and its colour (linear
// RGB, alpha the opacity).
struct Stroke {
    std::vector<Point2> points;
    double width = 1;
    float rgba[4] = {0, 0, 0, 1};
};

// The strokes painted in order on a transparent width x height RGBA image.
Image paintStrokes(int width, int height, const std::vector<Stroke>& strokes);

}  // namespace appear
