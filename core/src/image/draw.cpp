#include <appear/image/draw.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <appear/util/error.h>

namespace appear {
namespace {

double segmentDistance(double px, double py, const Point2& a, const Point2& b) {
    const double ux = b.x - a.x, uy = b.y - a.y, len2 = ux * ux + uy * uy;
    // A zero-length segment is its end point (guarded division).
    const double t =
        len2 > 0 ? std::clamp(((px - a.x) * ux + (py - a.y) * uy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(px - (a.x + t * ux), py - (a.y + t * uy));
}

}  // namespace

void drawPolyline(ImageView img, std::span<const Point2> points, double width,
                  const float rgba[4]) {
    requireChannels(img, 4, "drawPolyline");
    if (!std::isfinite(width) || width <= 0)
        throw InputError("drawPolyline: the width must be positive and finite");
    for (int k = 0; k < 4; ++k)
        if (!std::isfinite(rgba[k])) throw InputError("drawPolyline: the colour is not finite");
    if (points.empty()) return;
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const Point2& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            throw InputError("drawPolyline: a point is not finite");
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
        y1 = std::max(y1, p.y);
    }
    const double reach = width / 2 + 1;
    const int ix0 = std::max(0, int(std::floor(x0 - reach))),
              iy0 = std::max(0, int(std::floor(y0 - reach)));
    const int ix1 = std::min(img.width - 1, int(std::ceil(x1 + reach))),
              iy1 = std::min(img.height - 1, int(std::ceil(y1 + reach)));
    const float alpha = std::clamp(rgba[3], 0.0f, 1.0f);
    for (int y = iy0; y <= iy1; ++y)
        for (int x = ix0; x <= ix1; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            double d = segmentDistance(px, py, points[0], points[0]);
            for (size_t i = 1; i < points.size(); ++i)
                d = std::min(d, segmentDistance(px, py, points[i - 1], points[i]));
            const float cover = float(std::clamp(width / 2 + 0.5 - d, 0.0, 1.0)) * alpha;
            if (cover <= 0) continue;
            float* q = img.pixel(x, y);
            const float below = q[3] * (1 - cover), out = cover + below;
            // Straight-alpha "over"; out > 0 here since cover > 0.
            for (int k = 0; k < 3; ++k) q[k] = (cover * rgba[k] + below * q[k]) / out;
            q[3] = out;
        }
}

Image paintStrokes(int width, int height, const std::vector<Stroke>& strokes) {
    Image out(width, height, 4, 0.0f);
    for (const Stroke& s : strokes) drawPolyline(out.view(), s.points, s.width, s.rgba);
    return out;
}

}  // namespace appear
