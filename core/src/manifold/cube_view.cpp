#include <appear/manifold/cube_view.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <appear/color/srgb.h>
#include <appear/util/error.h>

namespace appear {

void CubeViewParams::validate() const {
    if (size < 64 || size > 4096) throw InputError("cube view: size must be in [64, 4096]");
    if (!(maxDiscRadius > 0 && maxDiscRadius < 100))
        throw InputError("cube view: disc radius must be in (0, 100)");
}

namespace {

struct Projector {
    double ca, sa, ce, se, scale, offset;
    Projector(const CubeViewParams& p) {
        const double a = p.azimuth * std::numbers::pi / 180,
                     e = p.elevation * std::numbers::pi / 180;
        ca = std::cos(a), sa = std::sin(a), ce = std::cos(e), se = std::sin(e);
        scale = p.size / 1.9, offset = p.size / 2.0;
    }
    // Cube coordinates in [0, 1]^3 (centred), to pixel x, y and depth (larger is nearer).
    void operator()(const Rgb& c, double& x, double& y, double& depth) const {
        const double u = c.r - 0.5, v = c.g - 0.5, w = c.b - 0.5;
        const double xr = ca * u - sa * v, yr = sa * u + ca * v;
        const double yv = ce * w - se * yr;
        depth = se * w + ce * yr;
        x = offset + scale * xr;
        y = offset - scale * yv;
    }
};

void disc(Image& img, double cx, double cy, double r, const Rgb& colour, const Rgb& rim) {
    const int x0 = std::max(0, int(cx - r - 1)), x1 = std::min(img.width() - 1, int(cx + r + 1));
    const int y0 = std::max(0, int(cy - r - 1)), y1 = std::min(img.height() - 1, int(cy + r + 1));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double d = std::hypot(x - cx, y - cy);
            if (d > r) continue;
            const Rgb& c = d > r - 1.2 ? rim : colour;
            img.at(x, y, 0) = float(c.r), img.at(x, y, 1) = float(c.g),
                         img.at(x, y, 2) = float(c.b);
        }
}

void line(Image& img, double x0, double y0, double x1, double y1, double width, const Rgb& c) {
    const double len = std::hypot(x1 - x0, y1 - y0);
    const int steps = std::max(1, int(len * 2));
    for (int i = 0; i <= steps; ++i) {
        const double t = double(i) / steps;
        disc(img, x0 + t * (x1 - x0), y0 + t * (y1 - y0), width, c, c);
    }
}

}  // namespace

Image renderCubeView(const CompactColors* colours, const Manifold* manifold,
                     const CubeViewParams& p) {
    p.validate();
    Image img(p.size, p.size, 3, 1.0f);
    const Projector proj(p);
    const Rgb grey{0.35, 0.35, 0.35}, dark{0.02, 0.02, 0.02};
    // Cube edges.
    for (int a = 0; a < 8; ++a)
        for (int axis = 0; axis < 3; ++axis) {
            if (a & (1 << axis)) continue;
            const int b = a | (1 << axis);
            const Rgb ca{double(a & 1), double((a >> 1) & 1), double((a >> 2) & 1)};
            const Rgb cb{double(b & 1), double((b >> 1) & 1), double((b >> 2) & 1)};
            double x0, y0, x1, y1, d;
            proj(ca, x0, y0, d);
            proj(cb, x1, y1, d);
            line(img, x0, y0, x1, y1, 0.6, grey);
        }
    struct Item {
        double depth, x, y, r;
        Rgb colour;
    };
    std::vector<Item> items;
    if (colours) {
        double maxD = 0;
        for (double d : colours->density) maxD = std::max(maxD, d);
        for (size_t i = 0; i < colours->points.size(); ++i) {
            const Rgb lin = fromSourceSpace(colours->space, colours->points[i]);
            const Rgb enc = srgbEncode(Rgb{std::clamp(lin.r, 0.0, 1.0), std::clamp(lin.g, 0.0, 1.0),
                                           std::clamp(lin.b, 0.0, 1.0)});
            Item it;
            proj(enc, it.x, it.y, it.depth);
            it.r = p.maxDiscRadius * std::sqrt(maxD > 0 ? colours->density[i] / maxD : 1.0);
            it.r = std::max(2.0, it.r);
            it.colour = lin;
            items.push_back(it);
        }
    }
    std::sort(items.begin(), items.end(),
              [](const Item& a, const Item& b) { return a.depth < b.depth; });
    for (const Item& it : items) disc(img, it.x, it.y, it.r, it.colour, Rgb{0.5, 0.5, 0.5});
    if (manifold && !manifold->empty()) {
        // Curves: 256 samples; patches: 9 lines along each parameter.
        // The outline of every path first, then the colours on top, so outlines never cut a path.
        auto drawPath = [&](auto at, int samples, bool outline) {
            double px = 0, py = 0, d;
            for (int i = 0; i <= samples; ++i) {
                const Rgb lin = at(double(i) / samples);
                const Rgb enc =
                    srgbEncode(Rgb{std::clamp(lin.r, 0.0, 1.0), std::clamp(lin.g, 0.0, 1.0),
                                   std::clamp(lin.b, 0.0, 1.0)});
                double x, y;
                proj(enc, x, y, d);
                if (i > 0) line(img, px, py, x, y, outline ? 3.0 : 1.8, outline ? dark : lin);
                px = x, py = y;
            }
        };
        for (bool outline : {true, false}) {
            if (manifold->dim() == 1) {
                drawPath([&](double t) { return manifold->evaluateLinear(t); }, 256, outline);
            } else {
                for (int k = 0; k <= 8; ++k) {
                    const double s = k / 8.0;
                    drawPath([&](double t) { return manifold->evaluateLinear(t, s); }, 96, outline);
                    drawPath([&](double t) { return manifold->evaluateLinear(s, t); }, 96, outline);
                }
            }
        }
    }
    return img;
}

}  // namespace appear
